// cohbench kinetic — gas–solid drag: Benyahia–Syamlal–O'Brien extension of Hill–Koch–Ladd (App. A).
//
// Model card
//   Model: dimensionless drag F(phi, Re) of [Benyahia2006] (BSO) fitted to the lattice-Boltzmann
//          data of [Hill2001a, Hill2001b] (HKL), as summarised in [Kellogg2023, App. A], with the
//          ERRATA corrections (also in MFiX 21.3 drag_gs.f DRAG_KOCH_HILL):
//            Re = rho_g (1 - phi) |u_g - u_i| d_i / (2 mu_g)   (radius based, superficial slip);
//            F1 = sqrt(2/phi)/40 for 0.01 < phi <= 0.1;  F2 numerator coefficient 17.89;
//            K_g,i = 18 mu_g (1 - phi)^2 eps_i F / d_i^2  [kg/(m^3 s)], volumetric (Eq. 20);
//            per particle: f = 3 pi mu_g d_i (1 - phi)^2 F (u_g - u_i)  [N]  (= K_g,i/n_i).
//   phi is the TOTAL solids fraction in F0..F3, w and Re; eps_i multiplies only K_g,i; d_i is the
//   equivalent-volume diameter d_1 i^(1/3).
//   Branches: phi <= 0.01 uses 1 + 3Re/8 below Re_t1 = (F2 - 1)/(3/8 - F3), F2 + F3 Re above;
//   phi > 0.01 uses F0 + F1 Re^2 below Re_t2 = (F3 + sqrt(F3^2 - 4 F1 (F0 - F2)))/(2 F1),
//   F2 + F3 Re above. F is continuous in Re at both transitions by construction and (to the
//   printed coefficient precision) at phi = 0.0953, 0.1, 0.4; it jumps at phi = 0.01 by design.
//   Stokes limit: F -> 1 as phi, Re -> 0.
//   Units: SI. rho_g [kg/m^3], mu_g [Pa s], d [m], slip [m/s].
#pragma once

namespace cohbench::kinetic {

/// App. A's branch switch: phi <= this is the dilute branch, phi > this the dense one [-].
inline constexpr double kBsoDiluteLimit = 0.01;

/// Which formula produced F.
enum class BsoBranch { DiluteLow, DiluteHigh, DenseLow, DenseHigh };
const char* to_string(BsoBranch b);

/// The pieces of the BSO drag law at (phi, Re). F0 and F1 are used only for phi > 0.01 and
/// are reported there (has_f0_f1 = false, values NaN otherwise).
struct BsoDrag {
  double F = 0;              ///< dimensionless drag (Stokes = 1)
  double F0 = 0, F1 = 0, F2 = 0, F3 = 0;
  double w = 0;              ///< exp(-10 (0.4 - phi)/phi), the formula value; it blends F0, F2 only for phi < 0.4
  double re_transition = 0;  ///< Re_t1 (phi <= 0.01) or Re_t2 (phi > 0.01)
  bool has_f0_f1 = false;
  BsoBranch branch = BsoBranch::DiluteLow;
};

/// Radius-based particle Reynolds number Re = rho_g (1 - phi) |slip| d / (2 mu_g).
/// [Kellogg2023, App. A] (ERRATA: printed u_g - u_g)
double bso_reynolds(double rho_g, double mu_g, double phi_total, double slip_m_s, double d_m);

/// F and its pieces at total solids fraction phi in [0, 1) and Re >= 0.
/// Throws InvalidParameter outside; NumericalFailure if the transition Reynolds number is complex.
/// [Kellogg2023, App. A]; [Benyahia2006]
BsoDrag bso_drag(double phi_total, double re);

/// Volumetric gas–solid coefficient K_g,i = 18 mu_g (1 - phi)^2 eps_i F / d_i^2 [kg/(m^3 s)].
/// [Kellogg2023, App. A] (ERRATA form)
double bso_volumetric_coefficient(double mu_g, double phi_total, double eps_i, double d_m, double F);

/// Per-particle drag coefficient 3 pi mu_g d (1 - phi)^2 F [kg/s]: force = coeff * (u_g - u_i).
/// [Kellogg2023, App. A] (ERRATA form)
double bso_particle_drag_coefficient(double mu_g, double phi_total, double d_m, double F);

}  // namespace cohbench::kinetic
