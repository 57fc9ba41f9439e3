// cohbench kinetic — polydisperse kinetic theory of Iddir & Arastoopour (App. B).
//
// Model card
//   Model: collisional closures between sizes i and j of a mixture of inelastic hard spheres,
//          each size with its own Maxwellian at temperature T_i [IddirArastoopour2005], as
//          summarised in [Kellogg2023, App. B]: A_ij, B_ij, D_ij, the R0..R10 series, Lebowitz
//          g_ij, P_c,ij, P_k,i, F_D,ij, N_ij, q_c,ij. Full forms take the gradients as arguments;
//          ia_homogeneous() is the gradient-free reduction the riser uses.
//   Temperatures: T_i in ENERGY units (J), T_i = m_i <C^2>/3 (ERRATA; docs/conventions.md).
//   Signs: F_D,ij is the force per volume on size i from collisions with size j; its homogeneous
//          part is C_ij (v_j - v_i) with C_ij = C_ji >= 0 (so F_D,ij = -F_D,ji). N_ij is the rate of
//          change of size i's fluctuation energy per volume from collisions with j (< 0 for
//          dissipation); with e = 1, N_ij + N_ji = 0.
//   R-series: as printed, truncated after the B^4 term (mode Printed, default, as in MFiX). Every
//          printed series is the start of R = c/(A^a D^b) sum_n k_n x^n, x = B^2/(A D) in [0, 1),
//          k_n = 4^n (a)_n (b)_n/(2n)! (even series R0-R3, R8-R10) or /(2n+1)! (odd series R4-R7,
//          which multiply B), i.e. c/(A^a D^b) 2F1(a, b; 1/2 or 3/2; x). 21 of the 22 printed
//          non-leading coefficients follow this rule; the exception is R1's B^4 coefficient,
//          printed 30/2 where the rule gives 30 (mode Printed keeps 30/2; PrintedR1Rule uses 30).
//          Mode Terms(n) sums n terms of the rule, mode Exact the 2F1 (GSL). docs/errata.md.
//   Errata applied (docs/errata.md "Kinetic closures"): P_c,ij carries d_ij^3 (the printed d_ij^2
//          is not a pressure; d^3 reproduces Lun et al. 1984); g_ij uses eps_g = 1 - sum_k eps_k;
//          gradient index typos B_ip, d_ip -> B_ij, d_ij; ln(T_i/T_j) in q_c takes its gradient.
//   Known limitation: the IA solid–solid drag is 3/4 of the exact two-Maxwellian value at equal
//          temperatures (ERRATA); the exact two-Maxwellian variant is maxwellian_exchange.h.
//   Units: SI. d [m], m [kg], n [1/m^3], T [J], v [m/s], forces per volume [N/m^3],
//          N [W/m^3], P [Pa], q [W/m^2].
#pragma once
#include <Eigen/Dense>
#include <array>
#include <vector>

namespace cohbench::kinetic {

/// One size's state for the IA closures.
struct IaSpecies {
  double d = 0;  ///< d_i [m] > 0 (equivalent-volume diameter)
  double m = 0;  ///< m_i [kg] > 0
  double n = 0;  ///< n_i [1/m^3] >= 0
  double T = 0;  ///< T_i [J] > 0 (energy units)
};
void validate(const IaSpecies& s, int index);

/// Pair parameters of App. B.
struct IaPairParams {
  double m0 = 0;    ///< m_i + m_j [kg]
  double d_ij = 0;  ///< (d_i + d_j)/2 [m]
  double A = 0;     ///< A_ij = (m_i T_j + m_j T_i)/(2 T_i T_j) [kg/J]
  double B = 0;     ///< B_ij = m_i m_j (T_j - T_i)/(2 m0 T_i T_j) [kg/J]; B_ji = -B_ij
  double D = 0;     ///< D_ij = m_i m_j (m_j T_j + m_i T_i)/(2 m0^2 T_i T_j) [kg/J]
  double x = 0;     ///< B^2/(A D) in [0, 1): the expansion parameter of the R-series
};
/// [Kellogg2023, App. B] A_ij, B_ij, D_ij, m0, d_ij.
IaPairParams ia_pair_params(const IaSpecies& i, const IaSpecies& j);

/// How the R-series are evaluated (see the model card).
enum class RSeriesMode { Printed, PrintedR1Rule, Terms, Exact };
struct RSeriesOptions {
  RSeriesMode mode = RSeriesMode::Printed;
  int terms = 3;  ///< number of terms for mode Terms (>= 1)
};

/// R0..R10 at (A, B, D) in the chosen mode.  [Kellogg2023, App. B]
std::array<double, 11> r_series(double A, double B, double D, const RSeriesOptions& opt = {});
/// The first omitted term (n = 3, the B^6 term) of each series, by the coefficient rule.
/// [Kellogg2023, App. B] (rule inferred from the printed terms)
std::array<double, 11> r_series_next_term(double A, double B, double D);

/// Common prefactor (m_i m_j/(T_i T_j))^{3/2} (m_i m_j/m0) n_i n_j g_ij [kg s^6 m^-12].
/// [Kellogg2023, App. B]
double ia_prefactor(const IaSpecies& i, const IaSpecies& j, double g_ij);

/// Kinetic pressure P_k,i = rho_i eps_i T_i/m_i = n_i T_i [Pa] (times I).  [Kellogg2023, App. B]
double ia_kinetic_pressure(const IaSpecies& i);

/// Homogeneous collisional pressure P_c,ij = (d^3/48) pi R0 (1 + e) prefactor [Pa] (times I).
/// [Kellogg2023, App. B] (d^3: erratum)
double ia_collisional_pressure(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                               const RSeriesOptions& opt = {});

/// Coefficient C_ij [kg/(m^3 s)] of (v_j - v_i) in F_D,ij: (d^2/4) (1 + e) sqrt(pi) R2 prefactor.
/// [Kellogg2023, App. B]
double ia_drag_coefficient(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                           const RSeriesOptions& opt = {});

/// Homogeneous N_ij [W/m^3] = (3/4) d^2 (1 + e) prefactor {B sqrt(pi) R5 + (e - 1)(m_j/m0)(sqrt(pi)/6) R1}.
/// [Kellogg2023, App. B]
double ia_energy_exchange(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                          const RSeriesOptions& opt = {});

/// Gradients at a point for the full forms (all SI; grad_v(a, b) = d v_b / d x_a).
struct IaGradients {
  Eigen::Vector3d v_i = Eigen::Vector3d::Zero(), v_j = Eigen::Vector3d::Zero();       ///< mean velocities [m/s]
  Eigen::Vector3d grad_n_i = Eigen::Vector3d::Zero(), grad_n_j = Eigen::Vector3d::Zero();  ///< [1/m^4]
  Eigen::Vector3d grad_T_i = Eigen::Vector3d::Zero(), grad_T_j = Eigen::Vector3d::Zero();  ///< [J/m]
  Eigen::Matrix3d grad_v_i = Eigen::Matrix3d::Zero(), grad_v_j = Eigen::Matrix3d::Zero();  ///< [1/s]
};

/// Full P_c,ij tensor [Pa].  [Kellogg2023, App. B] (d^3 erratum)
Eigen::Matrix3d ia_collisional_pressure_tensor(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                                               const IaGradients& gr, const RSeriesOptions& opt = {});
/// Full F_D,ij [N/m^3] (force on i from j).  [Kellogg2023, App. B]
Eigen::Vector3d ia_drag_force(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                              const IaGradients& gr, const RSeriesOptions& opt = {});
/// Full N_ij [W/m^3] (index typos corrected).  [Kellogg2023, App. B]
double ia_energy_exchange_full(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                               const IaGradients& gr, const RSeriesOptions& opt = {});
/// Full q_c,ij [W/m^2] (index typos and the missing gradient of ln(T_i/T_j) corrected).
/// [Kellogg2023, App. B]
Eigen::Vector3d ia_collisional_heat_flux(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                                         const IaGradients& gr, const RSeriesOptions& opt = {});

/// Homogeneous closures for all pairs of S sizes: what the riser needs.
struct IaHomogeneous {
  std::vector<std::vector<double>> g0;                ///< Lebowitz g_ij [-]
  std::vector<std::vector<double>> drag_coefficient;  ///< C_ij [kg/(m^3 s)], F_D,ij = C_ij (v_j - v_i)
  std::vector<std::vector<double>> N;                 ///< N_ij [W/m^3]
  std::vector<std::vector<double>> collisional_pressure;  ///< P_c,ij [Pa]
  std::vector<double> kinetic_pressure;               ///< P_k,i [Pa]
  std::vector<std::vector<double>> truncation_x;      ///< B^2/(A D) per pair [-]
};
/// g_ij from the Lebowitz form with eps_k = n_k pi d_k^3/6; e_ij given per pair (S x S).
/// [Kellogg2023, App. B]
IaHomogeneous ia_homogeneous(const std::vector<IaSpecies>& sizes, const std::vector<std::vector<double>>& e_ij,
                             const RSeriesOptions& opt = {});

}  // namespace cohbench::kinetic
