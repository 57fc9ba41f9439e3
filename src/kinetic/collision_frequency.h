// cohbench kinetic — collision frequency between agglomerate sizes (Eq. 17, square root restored).
//
// Model card
//   Model: rate of distinct i–j collisions per unit volume for Maxwellian (translational)
//          velocity distributions of two sizes, Chapman–Enskog hard-sphere collision frequency.
//   References: [Kellogg2023, Eq. (17)] with the ERRATA reading (the printed form lost a square
//          root and is not a rate per volume); [Chapman1970] hard-sphere collision frequency.
//   Formula: omega_ij = n_i n_j d_ij^2 g0_ij sqrt(8 pi sigma2_ij) / (1 + delta_ij),
//          sigma2_ij = 3 T_i/(m_i dof_i) + 3 T_j/(m_j dof_j) = 3 theta_i/dof_i + 3 theta_j/dof_j,
//          the per-component variance of the relative velocity (consistent with Eq. 26).
//   Like-pair convention (docs/conventions.md "Collision frequency and the like-pair convention"):
//          omega_ij counts DISTINCT collision events, so an i–i pair carries 1/(1 + delta_ij) = 1/2.
//   Assumptions: dilute-to-moderate Enskog gas, molecular chaos corrected by g0; dof_i = 3, 5, 6 for
//          singlets, doublets and larger agglomerates [Kellogg2023, text after Eq. (19)].
//   Units: SI. n [1/m^3], d [m], theta [m^2/s^2] (theta = T/m), T [J], m [kg], omega [1/(m^3 s)].
#pragma once
#include <functional>

namespace cohbench::kinetic {

/// Degrees of freedom dof_i of agglomerate size i (1-based): 3 (singlet), 5 (doublet), 6 (i >= 3).
/// Throws InvalidParameter for i < 1.  [Kellogg2023, text after Eq. (19)]
int dof_for_size(int size_index);

/// theta = T/m [m^2/s^2] from a granular temperature T [J] and a mass m [kg].
/// [Kellogg2023, Sec. 2.2 (T_i/m_i)]
double theta_from_temperature(double temperature_J, double mass_kg);

/// sigma^2_ij [m^2/s^2] = 3 theta_i/dof_i + 3 theta_j/dof_j, with theta in m^2/s^2 (= T_i/m_i).
/// Throws InvalidParameter if a theta is negative or not finite, a dof is not positive, or the
/// result is not positive.  [Kellogg2023, Eqs. (17)-(19), (26)]
double relative_velocity_variance(double theta_i_m2_s2, double dof_i, double theta_j_m2_s2, double dof_j);

/// omega_ij [1/(m^3 s)] = n_i n_j d_ij^2 g0 sqrt(8 pi sigma2) / (1 + delta_ij).
/// n [1/m^3] >= 0, d_ij [m] >= 0, g0 [-] > 0, sigma2 [m^2/s^2] >= 0; like_pair = (i == j).
/// [Kellogg2023, Eq. (17)] (square root restored, ERRATA)
double collision_frequency(double n_i, double n_j, double d_ij_m, double g0, double sigma2_m2_s2,
                           bool like_pair);

/// omega_ij/(n_i n_j) [m^3/s]: the collision kernel, finite for empty sizes (n = 0).
/// [Kellogg2023, Eqs. (15)-(17)]
double collision_kernel(double d_ij_m, double g0, double sigma2_m2_s2, bool like_pair);

/// Inverts Eq. (17) for d_ij [m] at a fixed g0: d = sqrt(omega (1+delta) / (n_i n_j g0 sqrt(8 pi sigma2))).
/// [Kellogg2023, Eq. (17)] rearranged
double collision_diameter_from_omega(double omega, double n_i, double n_j, double g0,
                                     double sigma2_m2_s2, bool like_pair);

/// Inverts Eq. (17) for d_ij [m] when g0 depends on d_ij (g0_of_d(d) > 0, e.g. Carnahan–Starling
/// at the volume fraction n pi d^3/6): solves d^2 g0(d) = omega (1+delta)/(n_i n_j sqrt(8 pi sigma2))
/// for d in (0, d_max) by GSL Brent bracketing. d^2 g0(d) must increase with d (true for every
/// g0 that does not decrease with d). Throws InvalidParameter if the target is not reachable
/// below d_max, NumericalFailure if the root finder fails.  [Kellogg2023, Eq. (17)] rearranged
double collision_diameter_from_omega(double omega, double n_i, double n_j, double sigma2_m2_s2,
                                     bool like_pair, const std::function<double(double)>& g0_of_d,
                                     double d_max_m);

/// Monodisperse like-pair inversion with g0 = Carnahan–Starling at phi = n pi d^3/6 (an elastic
/// gas of one size with number density n): d from omega_11. d_max is the diameter at phi -> 1
/// (the CS pole).  [Kellogg2023, Eq. (17)]; [CarnahanStarling1969]
double collision_diameter_from_omega_cs(double omega, double n, double sigma2_m2_s2);

}  // namespace cohbench::kinetic
