// cohbench continuum — population balance of agglomerate sizes (Eqs. 8-16), homogeneous form.
//
// Model card
//   Model: number densities n_i of agglomerates of i primary particles, i = 1..S, changed by
//          binary aggregation (i-j + j -> i) and by binary breakage collisions whose fragments
//          are all singlets (Eq. 14: b_{j,k->1} = j + k).  Spatially homogeneous (fully
//          periodic, no gradients): Eq. (8) reduces to dn_i/dt = B_a,i - D_a,i + B_b,i - D_b,i.
//   References: [Kellogg2023, Eqs. (8)-(16)] with the ERRATA correction of Eq. (10): the upper
//          limit of the death sum is S - i (printed 5 - j); aggregations that would create a body
//          larger than S are not counted (those collisions rebound).
//   Kernels: beta_ij, alpha_ij [m^3/s] are the RATE CONSTANTS of Eqs. (15)-(16), i.e.
//          beta_ij n_i n_j is the number of distinct successful i-j events per m^3 per s. With
//          the like-pair convention of docs/conventions.md (omega counts distinct events, so an
//          i-i kernel carries 1/(1 + delta_ii) = 1/2 inside it), Eqs. (9)-(12) as printed conserve
//          sum_i i n_i exactly (tests/continuum_population_balance_test.cpp).
//   Indexing: C++ index k = i - 1 (element 0 is the singlet). Kernel matrices are symmetric S x S.
//   Units: n [1/m^3], beta, alpha [m^3/s], rates [1/(m^3 s)].
#pragma once
#include <Eigen/Dense>

namespace cohbench::continuum {

/// The four source terms of Eq. (8) per size [1/(m^3 s)] and their sum.
struct PbeSources {
  Eigen::VectorXd birth_aggregation;   ///< B_a,i, Eq. (9)
  Eigen::VectorXd death_aggregation;   ///< D_a,i, Eq. (10) corrected
  Eigen::VectorXd birth_breakage;      ///< B_b,i, Eq. (11) with Eq. (14)
  Eigen::VectorXd death_breakage;      ///< D_b,i, Eq. (12)
  Eigen::VectorXd dndt;                ///< B_a - D_a + B_b - D_b
};

/// Eqs. (9)-(12) literally (with Eq. 10 corrected and the daughter distribution of Eq. 14).
/// n [1/m^3] (size S), beta and alpha [m^3/s] symmetric S x S. Negative n are used as given
/// (the caller decides about clipping).  [Kellogg2023, Eqs. (8)-(14)]
PbeSources pbe_sources(const Eigen::VectorXd& n, const Eigen::MatrixXd& beta, const Eigen::MatrixXd& alpha);

/// Event rates per UNORDERED pair j <= k (0-based; entries with j > k are zero) [1/(m^3 s)]:
///   aggregation(j,k) = beta_jk n_j n_k if (j+1)+(k+1) <= S, else 0;
///   breakage(j,k)    = alpha_jk n_j n_k.
/// The riser model uses these to move momentum and energy with the bodies born and lost; the
/// number balance they imply equals pbe_sources() (tested).  [Kellogg2023, Eqs. (9)-(12), (15)-(16)]
struct PairEvents {
  Eigen::MatrixXd aggregation;
  Eigen::MatrixXd breakage;
};
PairEvents pair_event_rates(const Eigen::VectorXd& n, const Eigen::MatrixXd& beta, const Eigen::MatrixXd& alpha);

/// dn_i/dt from event rates (each aggregation {j,k} removes one j and one k and adds one j+k;
/// each breakage removes j and k and adds j + k singlets). Equals pbe_sources().dndt.
/// [Kellogg2023, Eqs. (8)-(14)]
Eigen::VectorXd dndt_from_events(const PairEvents& ev);

/// sum_i i n_i [1/m^3]: primary particles per volume (conserved by Eqs. 8-14).
double primary_number_density(const Eigen::VectorXd& n);

/// Smoluchowski constant-kernel aggregation from a monodisperse start n_1(0) = N0 (no breakage,
/// no truncation): n_k(t) = N0 (tau/2)^(k-1) / (1 + tau/2)^(k+1), tau = K N0 t. K [m^3/s] is the
/// classical kernel (events K n_i n_j for i != j, K n_i^2/2 for i = i), i.e. beta_ij =
/// K/(1 + delta_ij) in the convention above.  [Smoluchowski1917]; [Kellogg2023, Eq. (9)]
double smoluchowski_constant_kernel(int size, double n0, double kernel_m3_s, double t_s);

/// Pure breakage by singlet collisions (alpha_1j = alpha for j >= 2, every other alpha = 0, no
/// aggregation): n_1 obeys the logistic law dn_1/dt = alpha n_1 (M - n_1), M = sum_i i n_i, so
///   n_1(t) = M / (1 + (M/n_1(0) - 1) e^{-alpha M t}),
///   n_i(t) = n_i(0) M / (n_1(0) e^{alpha M t} + M - n_1(0))   (i >= 2).
/// Returns the vector n(t). Requires n_1(0) > 0.  [Kellogg2023, Eqs. (11)-(12), (14)] (derived
/// in docs/theory-riser.md)
Eigen::VectorXd singlet_breakage_exact(const Eigen::VectorXd& n0, double alpha_m3_s, double t_s);

}  // namespace cohbench::continuum
