// cohbench kinetic — success factors of agglomeration and breakage, kernels (Eqs. 15-16, 18-19).
//
// Model card
//   Model: fraction of collisions whose normal impact speed v_n is below v_a,crit (agglomeration
//          success, Eq. 18) or above v_b,crit (breakage success, Eq. 19) for the impact-speed
//          density f(v_n) = (v_n/sigma2) exp(-v_n^2/(2 sigma2)) of Eq. (26):
//            psi_a = 1 - exp(-v_a^2/(2 sigma2)),  psi_b = exp(-v_b^2/(2 sigma2)).
//          beta_ij = psi_a omega_ij/(n_i n_j), alpha_ij = psi_b omega_ij/(n_i n_j) (Eqs. 15-16).
//   References: [Kellogg2023, Eqs. (15)-(19), (26)].
//   Numerics: psi_a through -expm1(-x) (exact to 1 ulp for tiny x); psi_b also as log psi_b = -x
//          (never underflows); inversions via log1p.
//   Units: v_crit [m/s], sigma2 [m^2/s^2] (see collision_frequency.h), kernels [m^3/s].
#pragma once

namespace cohbench::kinetic {

/// psi_a = 1 - exp(-v^2/(2 sigma2)) in [0, 1]; v_crit [m/s] >= 0, sigma2 [m^2/s^2] > 0.
/// [Kellogg2023, Eq. (18)]
double psi_agglomeration(double v_crit_m_s, double sigma2_m2_s2);

/// psi_b = exp(-v^2/(2 sigma2)) in [0, 1]; may underflow to 0 (use log_psi_breakage).
/// [Kellogg2023, Eq. (19)]
double psi_breakage(double v_crit_m_s, double sigma2_m2_s2);

/// ln psi_b = -v^2/(2 sigma2) (finite wherever sigma2 > 0).  [Kellogg2023, Eq. (19)]
double log_psi_breakage(double v_crit_m_s, double sigma2_m2_s2);

/// v_a,crit [m/s] from a measured psi_a in [0, 1): v = sqrt(-2 sigma2 log1p(-psi_a)).
/// [Kellogg2023, Eq. (18)] inverted
double v_crit_from_psi_agglomeration(double psi_a, double sigma2_m2_s2);

/// v_b,crit [m/s] from a measured psi_b in (0, 1]: v = sqrt(-2 sigma2 ln psi_b).
/// [Kellogg2023, Eq. (19)] inverted
double v_crit_from_psi_breakage(double psi_b, double sigma2_m2_s2);

/// v_b,crit [m/s] from ln psi_b <= 0 (for success factors too small for a double).
/// [Kellogg2023, Eq. (19)] inverted
double v_crit_from_log_psi_breakage(double log_psi_b, double sigma2_m2_s2);

/// Aggregation kernel beta_ij [m^3/s] = psi_a * omega_ij/(n_i n_j).  [Kellogg2023, Eq. (15)]
double aggregation_kernel(double psi_a, double d_ij_m, double g0, double sigma2_m2_s2, bool like_pair);

/// Breakage kernel alpha_ij [m^3/s] = psi_b * omega_ij/(n_i n_j).  [Kellogg2023, Eq. (16)]
double breakage_kernel(double psi_b, double d_ij_m, double g0, double sigma2_m2_s2, bool like_pair);

}  // namespace cohbench::kinetic
