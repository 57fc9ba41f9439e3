// cohbench kinetic — effective restitution of cohesive impacts and its impact-weighted mean
// (Eqs. 22-26).
//
// Model card
//   Model: square-well cohesion [Kellogg2023, Eqs. (23)-(25)], [WeberHrenya2006]:
//            e_eff(v) = H(v - v_c) (e_int^2 + (e_int^2 - 1) D_well/(2 m_eff v^2))^(1/2),
//            D_well = 2 m_eff v_c^2 e_int^2/(1 - e_int^2);
//          with Eq. (25) substituted, e_eff(v) = e_int sqrt(1 - v_c^2/v^2) for v > v_c (the mass
//          drops out and the form stays finite at e_int = 1 where D_well diverges; ERRATA).
//          Impact-speed density f(v) = (v/sigma2) exp(-v^2/(2 sigma2)) [Eq. (26)].
//          Mean [Eq. (22)]: <e_eff> = int_L^inf e_eff f dv / int_L^inf f dv.
//   Lower limit L of Eq. (22) (scene key closures.eeff_lower_limit):
//          "pair"    L = v_a,crit,i,j (the same threshold as the Heaviside of Eq. 23): closed form
//                    <e_eff> = e_int z e^z [K1(z) - K0(z)], z = v_c^2/(4 sigma2);
//          "singlet" L = v_a,crit,1,1 as printed: for L <= v_c the closed form times
//                    exp(-(v_c^2 - L^2)/(2 sigma2)); for L > v_c GSL quadrature (no closed form).
//   Numerics: exponentially scaled Bessel functions (gsl_sf_bessel_K0/K1_scaled) for
//          z < kAsymptoticZ; above it the large-z asymptotic series (K1 - K0 cancels to 1/(2z)
//          relative), so the result is finite and accurate for z from 0 to 1e300.
//          Independent check: GSL QAGIU adaptive quadrature after v^2 = a^2 + 2 sigma2 s^2
//          (a = max(L, v_c)), which removes the Gaussian underflow and the sqrt singularity.
//   Validity: e_int in [0, 1], v_c >= 0, sigma2 > 0.
//   Units: speeds [m/s], sigma2 [m^2/s^2], e [-].
#pragma once
#include <string_view>

namespace cohbench::kinetic {

/// Which lower limit Eq. (22) uses.
enum class EeffLowerLimit { Pair, Singlet };
/// Parses the scene key closures.eeff_lower_limit ("pair" | "singlet"); throws InvalidParameter.
EeffLowerLimit parse_eeff_lower_limit(std::string_view text);

/// Square-well depth D_well [J] = 2 m_eff v_c^2 e^2/(1 - e^2); e_int in [0, 1).
/// [Kellogg2023, Eq. (25)]
double well_depth(double m_eff_kg, double v_crit_m_s, double e_int);

/// e_eff(v) from a well depth as printed: H(v - v_c)(e^2 + (e^2 - 1) D_well/(2 m_eff v^2))^(1/2);
/// the bracket is clamped at 0 (it is negative only for v < v_c where H = 0 anyway).
/// [Kellogg2023, Eqs. (23)-(24)]
double e_eff_square_well(double v_m_s, double v_crit_m_s, double e_int, double d_well_J, double m_eff_kg);

/// e_eff(v) = e_int sqrt(1 - v_c^2/v^2) for v > v_c, else 0 (Eqs. 23 and 25 combined; finite at
/// e_int = 1).  [Kellogg2023, Eqs. (23)-(25)]
double e_eff(double v_m_s, double v_crit_m_s, double e_int);

/// z = v_c^2/(4 sigma2) [-].  [Kellogg2023, Eqs. (22), (26)]
double eeff_z(double v_crit_m_s, double sigma2_m2_s2);

/// The shape function G(z) = z e^z [K1(z) - K0(z)], so <e_eff> = e_int G(z) (pair limit);
/// G(0) = 1, G(z) ~ sqrt(pi/(8 z)) (1 + ...) as z -> inf.  [Kellogg2023, Eq. (22)] closed form
double eeff_shape(double z);

/// z above which eeff_shape uses the asymptotic series instead of scaled Bessel functions.
inline constexpr double kEeffAsymptoticZ = 40.0;

/// <e_eff> by the closed form (pair limit: L = v_c).  [Kellogg2023, Eq. (22)]
double mean_e_eff(double v_crit_m_s, double sigma2_m2_s2, double e_int);

/// <e_eff> for an arbitrary lower limit L >= 0 of Eq. (22) and pair threshold v_c (Eq. 23):
/// closed form when L <= v_c, quadrature otherwise.  [Kellogg2023, Eqs. (22)-(26)]
double mean_e_eff(double v_crit_m_s, double sigma2_m2_s2, double e_int, double lower_limit_m_s);

/// <e_eff> by GSL adaptive quadrature (QAGIU), for any L >= 0: the independent check of the
/// closed form. abs_err (if given) receives QAGIU's error estimate.  [Kellogg2023, Eqs. (22)-(26)]
double mean_e_eff_quadrature(double v_crit_m_s, double sigma2_m2_s2, double e_int, double lower_limit_m_s,
                             double* abs_err = nullptr);

}  // namespace cohbench::kinetic
