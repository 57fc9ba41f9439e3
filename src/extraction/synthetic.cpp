// cohbench extraction — synthetic replicate statistics (see synthetic.h).
#include "extraction/synthetic.h"

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/validate.h"
#include "kinetic/collision_frequency.h"

namespace cohbench::extraction {

void validate(const SyntheticTruth& t) {
  require_in_range("SyntheticTruth.sizes", t.sizes, Range::closed(1, 64));
  const auto P = static_cast<std::size_t>(pair_count(t.sizes));
  const auto S = static_cast<std::size_t>(t.sizes);
  if (t.v_a_crit_m_s.size() != P || t.v_b_crit_m_s.size() != P || t.d_coll_m.size() != P || t.g0.size() != P)
    throw InvalidParameter("SyntheticTruth: v_a_crit_m_s, v_b_crit_m_s, d_coll_m and g0 must have S(S+1)/2 = " +
                           std::to_string(P) + " elements");
  if (t.intervals.empty()) throw InvalidParameter("SyntheticTruth.intervals: must not be empty");
  for (const auto& iv : t.intervals) {
    if (iv.theta_m2_s2.size() != S || iv.number_density_m3.size() != S)
      throw InvalidParameter("SyntheticTruth.intervals: theta_m2_s2 and number_density_m3 must have S elements");
    require_in_range("SyntheticInterval.sampled_time_s", iv.sampled_time_s, Range::positive(), "s");
    for (double th : iv.theta_m2_s2) require_in_range("SyntheticInterval.theta_m2_s2", th, Range::positive(), "m^2/s^2");
    for (double n : iv.number_density_m3) require_in_range("SyntheticInterval.number_density_m3", n, Range::non_negative(), "1/m^3");
  }
  for (std::size_t q = 0; q < P; ++q) {
    require_in_range("SyntheticTruth.v_a_crit_m_s", t.v_a_crit_m_s[q], Range::non_negative(), "m/s");
    require_in_range("SyntheticTruth.v_b_crit_m_s", t.v_b_crit_m_s[q], Range::at_least(t.v_a_crit_m_s[q]), "m/s");
    require_in_range("SyntheticTruth.d_coll_m", t.d_coll_m[q], Range::positive(), "m");
    require_in_range("SyntheticTruth.g0", t.g0[q], Range::positive());
  }
  require_in_range("SyntheticTruth.singlet_only_probability", t.singlet_only_probability, Range::closed(0.0, 1.0));
}

double synthetic_sigma2(const SyntheticTruth& t, int k, int i, int j) {
  const auto& th = t.intervals[static_cast<std::size_t>(k)].theta_m2_s2;
  return kinetic::relative_velocity_variance(th[i - 1], kinetic::dof_for_size(i), th[j - 1], kinetic::dof_for_size(j));
}

ReplicateStats synthetic_replicate(const SyntheticTruth& t, Rng& rng, int replicate, std::uint64_t seed) {
  validate(t);
  ReplicateStats r;
  r.source = "synthetic replicate " + std::to_string(replicate);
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
    IntervalStats s;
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
    s.pairs.assign(static_cast<std::size_t>(pair_count(t.sizes)), PairCounts{});
    for (int i = 1; i <= t.sizes; ++i)
      for (int j = i; j <= t.sizes; ++j) {
        const int q = pair_index(i, j, t.sizes);
        const double s2 = synthetic_sigma2(t, static_cast<int>(k), i, j);
        const double omega = kinetic::collision_frequency(tv.number_density_m3[i - 1], tv.number_density_m3[j - 1],
                                                          t.d_coll_m[q], t.g0[q], s2, i == j);  // [Eq. (17)]
        const double mean = omega * s.exposure_m3_s;
        const auto n = mean > 0 ? std::poisson_distribution<long long>(mean)(rng) : 0LL;
        PairCounts& c = s.pairs[static_cast<std::size_t>(q)];
        c.collisions = static_cast<double>(n);
        const double sigma = std::sqrt(s2);
        for (long long e = 0; e < n; ++e) {
          const double v = sigma * std::sqrt(-2.0 * std::log1p(-unif(rng)));  // Rayleigh draw, [Eq. (26)]
          if (v < t.v_a_crit_m_s[q]) c.agglomerations += 1;            // [Eq. (18)]
          else if (v > t.v_b_crit_m_s[q]) c.breakages += 1;            // [Eq. (19)]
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

Json to_stats_json(const ReplicateStats& r) {
  auto ll = [](double c) { return static_cast<long long>(c); };  // counts are integers by contract
  Json j{{"format", kShearStatsFormat}, {"commit", r.commit}, {"date", r.date}, {"seed", r.seed},
         {"replicate", r.replicate}, {"scene", r.scene.is_null() ? Json::object() : r.scene},
         {"particles", r.particles}, {"box_volume_m3", r.box_volume_m3}, {"particle_mass_kg", r.particle_mass_kg},
         {"particle_diameter_m", r.particle_diameter_m}, {"sizes", r.sizes}};
  Json ivs = Json::array();
  for (const auto& iv : r.intervals) {
    Json th = Json::array();
    for (double v : iv.theta_by_size_m2_s2) th.push_back(std::isfinite(v) ? Json(v) : Json(nullptr));
    Json pairs = Json::array();
    for (int i = 1; i <= r.sizes; ++i)
      for (int jj = i; jj <= r.sizes; ++jj) {
        const auto& c = iv.pairs[static_cast<std::size_t>(pair_index(i, jj, r.sizes))];
        pairs.push_back(Json{{"i", i}, {"j", jj}, {"collisions", ll(c.collisions)},
                             {"agglomerations", ll(c.agglomerations)}, {"breakages", ll(c.breakages)},
                             {"rebounds", ll(c.rebounds)}, {"interrupted", ll(c.interrupted)}});
      }
    ivs.push_back(Json{{"index", iv.index}, {"shear_rate_s", iv.shear_rate_s}, {"t_start_s", iv.t_start_s},
                       {"t_end_s", iv.t_end_s}, {"sampled_time_s", iv.sampled_time_s},
                       {"exposure_m3_s", iv.exposure_m3_s}, {"theta_particle_m2_s2", iv.theta_particle_m2_s2},
                       {"theta_by_size_m2_s2", th}, {"mean_number_density_m3", iv.number_density_m3},
                       {"pairs", pairs}});
  }
  j["intervals"] = ivs;
  j["daughters"] = Json{{"breakages", ll(r.daughters.breakages)}, {"singlet_only", ll(r.daughters.singlet_only)}};
  j["fraction_particles_above_S"] = r.fraction_particles_above_S;
  return j;
}

}  // namespace cohbench::extraction
