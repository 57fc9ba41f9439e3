// cohbench extraction — synthetic replicate statistics with known thresholds (Monte Carlo of Eq. 26).
//
// Model card
//   What: a generator of per-replicate statistics (replicate_stats.h) whose truth is known, for the
//         round-trip verification of the extraction (V-EXT-001, V-EXT-004) and the unit tests. In
//         each shear interval k and pair i <= j the number of collisions is Poisson with mean
//         ω_ij,k E_k, ω from Eq. (17) (square root restored) at the true d_ij, g0 and σ²_ij,k; each
//         collision draws a normal impact speed from f(v) = (v/σ²) exp(-v²/(2σ²)) (Eq. (26), a
//         Rayleigh law: v = σ sqrt(-2 ln U)) and ends stuck if v < v_a,crit,ij, broken if
//         v > v_b,crit,ij, and as a rebound otherwise — exactly the model Eqs. (18)-(19) describe.
//         Number densities and temperatures are set, not simulated (no noise in n and θ).
//   References: [Kellogg2023, Eqs. (17)-(19), (26)].
//   Units: SI (see replicate_stats.h).
#pragma once
#include <vector>

#include "core/rng.h"
#include "extraction/replicate_stats.h"

namespace cohbench::extraction {

/// One shear interval of the synthetic truth.
struct SyntheticInterval {
  double sampled_time_s = 1.0;             ///< [s]
  double shear_rate_s = 0.0;               ///< label only [1/s]
  std::vector<double> theta_m2_s2;         ///< θ_i per size [m^2/s^2] (also written as particle θ = θ_1)
  std::vector<double> number_density_m3;   ///< n_i [1/m^3]
};

/// The known truth.
struct SyntheticTruth {
  int sizes = 1;
  double particle_diameter_m = 64e-6;
  double particle_mass_kg = 3.43e-10;
  double box_volume_m3 = 6.46e-10;
  std::vector<SyntheticInterval> intervals;   ///< one replicate's protocol
  std::vector<double> v_a_crit_m_s;           ///< per pair (pair_index), [m/s]
  std::vector<double> v_b_crit_m_s;           ///< per pair, [m/s] (>= v_a)
  std::vector<double> d_coll_m;               ///< per pair, [m]
  std::vector<double> g0;                     ///< per pair, the g0 used in Eq. (17) [-]
  double singlet_only_probability = 1.0;      ///< chance a breakage ends in singlets only [-]
};

/// Throws InvalidParameter for inconsistent vector lengths or out-of-range values.
void validate(const SyntheticTruth& t);

/// σ²_ij of the truth in interval k, with dof from kinetic::dof_for_size.  [Kellogg2023, Eq. (18)]
double synthetic_sigma2(const SyntheticTruth& t, int k, int i, int j);

/// One synthetic replicate drawn with `rng`.  [Kellogg2023, Eqs. (17), (26)]
ReplicateStats synthetic_replicate(const SyntheticTruth& t, Rng& rng, int replicate, std::uint64_t seed);

/// The stats.json document (format cohbench-shear-stats/1) of a replicate (inverse of
/// parse_replicate_stats for the keys it reads).
Json to_stats_json(const ReplicateStats& r);

}  // namespace cohbench::extraction
