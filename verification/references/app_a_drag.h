// An independent coding of the gas-solid drag of Kellogg et al. (2023), App. A (the
// Benyahia-Syamlal-O'Brien extension of Hill-Koch-Ladd), with the corrections of the errata
// (docs/errata.md): Re radius-based with the superficial slip, F1 = sqrt(2/phi)/40 for
// 0.01 < phi <= 0.1, F2's numerator coefficient 17.89 (F0 keeps 17.14), K_g,i = 18 mu (1 - phi)^2
// eps_i F / d_i^2 (volumetric, Eq. 20) and 3 pi mu d (1 - phi)^2 F (per particle), phi the total
// solids fraction. Written from the paper, line by line like docs/examples/drag_bso.py, and
// sharing no code with src/kinetic/drag_bso.cpp: the drag-based verification cases compare the
// product against it, so an error in the product's drag does not cancel.
#pragma once
#include <cmath>

namespace cohbench::verify::reference {

/// Radius-based Reynolds number Re = rho_g (1 - phi) |slip| d / (2 mu_g).  [Kellogg2023, App. A] (ERRATA)
inline double app_a_reynolds(double rho_g, double mu_g, double phi, double slip, double d) {
  return rho_g * (1.0 - phi) * std::fabs(slip) * d / (2.0 * mu_g);
}

/// Dimensionless drag F(phi, Re) (Stokes = 1).  [Kellogg2023, App. A] (ERRATA)
inline double app_a_F(double phi, double re) {
  const double dense = 10.0 * phi / ((1.0 - phi) * (1.0 - phi) * (1.0 - phi));
  const double w = phi > 0.0 ? std::exp(-10.0 * (0.4 - phi) / phi) : 0.0;
  const double plp = phi > 0.0 ? phi * std::log(phi) : 0.0;
  auto blend = [&](double lin, double a1, double a2, double a3) {
    if (phi >= 0.4) return dense;
    const double num = 1.0 + 3.0 * std::sqrt(phi / 2.0) + 135.0 / 64.0 * plp + lin * phi;
    return (1.0 - w) * num / (1.0 + a1 * phi + a2 * phi * phi + a3 * phi * phi * phi) + w * dense;
  };
  const double f2 = blend(17.89, 0.681, -11.03, 15.41);
  const double f3 = phi < 0.0953 ? 0.9351 * phi + 0.03667
                                 : 0.0673 + 0.212 * phi + 0.0232 / std::pow(1.0 - phi, 5.0);
  if (phi <= 0.01) {
    const double re_t1 = (f2 - 1.0) / (3.0 / 8.0 - f3);
    return re <= re_t1 ? 1.0 + 3.0 / 8.0 * re : f2 + f3 * re;
  }
  const double f0 = blend(17.14, 0.681, -8.48, 8.16);
  const double f1 = phi <= 0.1 ? std::sqrt(2.0 / phi) / 40.0 : 0.11 + 0.00051 * std::exp(11.6 * phi);
  const double re_t2 = (f3 + std::sqrt(f3 * f3 - 4.0 * f1 * (f0 - f2))) / (2.0 * f1);
  return re <= re_t2 ? f0 + f1 * re * re : f2 + f3 * re;
}

/// Volumetric coefficient K_g,i [kg/(m^3 s)] of Eq. 20.  [Kellogg2023, App. A] (ERRATA)
inline double app_a_volumetric(double mu_g, double phi, double eps_i, double d, double F) {
  return 18.0 * mu_g * (1.0 - phi) * (1.0 - phi) * eps_i * F / (d * d);
}

/// Per-particle coefficient [kg/s]: force = coefficient * slip.  [Kellogg2023, App. A] (ERRATA)
inline double app_a_particle(double mu_g, double phi, double d, double F) {
  return 3.0 * M_PI * mu_g * d * (1.0 - phi) * (1.0 - phi) * F;
}

}  // namespace cohbench::verify::reference
