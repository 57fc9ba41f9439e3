// Synthetic replicate statistics for the extraction's round-trip cases, generated independently of
// the functions the extraction inverts: Eq. 17 (square root restored, errata) and the relative-
// velocity variance sigma^2 of Eqs. 17-19 and 26 are written out here from the paper, not taken
// from src/kinetic (as src/extraction/synthetic.cpp does). The draws are those of
// extraction::synthetic_replicate, in the same order: per interval and pair a Poisson count of
// collisions with mean omega V t, each impact speed a Rayleigh draw of scale sigma (Eq. 26),
// agglomeration below v_a,crit (Eq. 18), breakage above v_b,crit (Eq. 19), and a binomial count of
// singlet-only breakages.
#pragma once
#include <cmath>
#include <random>

#include "core/rng.h"
#include "extraction/synthetic.h"

namespace cohbench::verify::reference {

/// Degrees of freedom of size i (text after Eq. 19): 3 singlets, 5 doublets, 6 larger.
inline double paper_dof(int i) { return i == 1 ? 3.0 : i == 2 ? 5.0 : 6.0; }

/// sigma^2 = 3 T_i/(m_i dof_i) + 3 T_j/(m_j dof_j), theta = T/m [m^2/s^2].  [Kellogg2023, Eqs. (17)-(19), (26)]
inline double paper_sigma2(double theta_i, int i, double theta_j, int j) {
  return 3.0 * theta_i / paper_dof(i) + 3.0 * theta_j / paper_dof(j);
}

/// omega_ij = n_i n_j d^2 g0 sqrt(8 pi sigma^2) / (1 + delta_ij) [1/(m^3 s)].  [Kellogg2023, Eq. (17)] (errata)
inline double paper_omega(double n_i, double n_j, double d, double g0, double sigma2, bool like) {
  return n_i * n_j * d * d * g0 * std::sqrt(8.0 * M_PI * sigma2) / (like ? 2.0 : 1.0);
}

/// psi_a = 1 - exp(-v_a^2 / (2 sigma^2)), psi_b = exp(-v_b^2 / (2 sigma^2)).  [Kellogg2023, Eqs. (18), (19)]
inline double paper_psi_a(double v, double sigma2) { return -std::expm1(-v * v / (2.0 * sigma2)); }
inline double paper_psi_b(double v, double sigma2) { return std::exp(-v * v / (2.0 * sigma2)); }

inline extraction::ReplicateStats independent_synthetic_replicate(const extraction::SyntheticTruth& t, Rng& rng,
                                                                  int replicate, std::uint64_t seed) {
  extraction::validate(t);
  extraction::ReplicateStats r;
  r.source = "synthetic replicate " + std::to_string(replicate) + " (independent generator)";
  r.seed = seed;
  r.replicate = replicate;
  r.sizes = t.sizes;
  r.particles = 0;
  r.box_volume_m3 = t.box_volume_m3;
  r.particle_mass_kg = t.particle_mass_kg;
  r.particle_diameter_m = t.particle_diameter_m;
  std::uniform_real_distribution<double> unif(0.0, 1.0);
  double t0 = 0;
  for (std::size_t k = 0; k < t.intervals.size(); ++k) {
    const auto& tv = t.intervals[k];
    extraction::IntervalStats s;
    s.index = static_cast<int>(k);
    s.shear_rate_s = tv.shear_rate_s;
    s.t_start_s = t0;
    s.t_end_s = t0 + tv.sampled_time_s;
    t0 = s.t_end_s;
    s.sampled_time_s = tv.sampled_time_s;
    s.exposure_m3_s = tv.sampled_time_s * t.box_volume_m3;
    s.theta_particle_m2_s2 = tv.theta_m2_s2[0];
    s.theta_by_size_m2_s2 = tv.theta_m2_s2;
    s.number_density_m3 = tv.number_density_m3;
    s.pairs.assign(static_cast<std::size_t>(extraction::pair_count(t.sizes)), extraction::PairCounts{});
    for (int i = 1; i <= t.sizes; ++i)
      for (int j = i; j <= t.sizes; ++j) {
        const int q = extraction::pair_index(i, j, t.sizes);
        const double s2 = paper_sigma2(tv.theta_m2_s2[i - 1], i, tv.theta_m2_s2[j - 1], j);
        const double omega =
            paper_omega(tv.number_density_m3[i - 1], tv.number_density_m3[j - 1], t.d_coll_m[q], t.g0[q], s2, i == j);
        const double mean = omega * s.exposure_m3_s;
        const auto n = mean > 0 ? std::poisson_distribution<long long>(mean)(rng) : 0LL;
        auto& c = s.pairs[static_cast<std::size_t>(q)];
        c.collisions = static_cast<double>(n);
        const double sigma = std::sqrt(s2);
        for (long long e = 0; e < n; ++e) {
          const double v = sigma * std::sqrt(-2.0 * std::log1p(-unif(rng)));  // Rayleigh, [Eq. (26)]
          if (v < t.v_a_crit_m_s[q]) c.agglomerations += 1;                  // [Eq. (18)]
          else if (v > t.v_b_crit_m_s[q]) c.breakages += 1;                  // [Eq. (19)]
          else c.rebounds += 1;
        }
        r.daughters.breakages += c.breakages;
      }
    r.intervals.push_back(std::move(s));
  }
  std::binomial_distribution<long long> singlets(static_cast<long long>(r.daughters.breakages), t.singlet_only_probability);
  r.daughters.singlet_only = static_cast<double>(singlets(rng));
  r.fraction_particles_above_S = 0.0;
  return r;
}

}  // namespace cohbench::verify::reference
