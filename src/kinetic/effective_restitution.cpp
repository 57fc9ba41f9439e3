#include "kinetic/effective_restitution.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"

namespace cohbench::kinetic {

namespace {
constexpr double kQuadEpsAbs = 0.0;
constexpr double kQuadEpsRel = 1e-12;       // QAGIU relative target (the integrand is smooth)
constexpr std::size_t kQuadWorkspace = 1000;
constexpr int kMaxAsymptoticTerms = 60;

void check_common(double v_crit, double sigma2, double e_int) {
  require_in_range("v_crit", v_crit, Range::non_negative(), "m/s");
  require_in_range("sigma2", sigma2, Range::positive(), "m^2/s^2");
  require_in_range("e_int", e_int, Range::closed(0.0, 1.0));
}
}  // namespace

EeffLowerLimit parse_eeff_lower_limit(std::string_view text) {
  if (text == "pair") return EeffLowerLimit::Pair;
  if (text == "singlet") return EeffLowerLimit::Singlet;
  throw InvalidParameter("closures.eeff_lower_limit = '" + std::string(text) + "': must be one of pair, singlet");
}

double well_depth(double m_eff, double v_crit, double e_int) {
  require_in_range("m_eff", m_eff, Range::positive(), "kg");
  require_in_range("v_crit", v_crit, Range::non_negative(), "m/s");
  require_in_range("e_int", e_int, Range::closed_open(0.0, 1.0));
  return 2.0 * m_eff * v_crit * v_crit * e_int * e_int / (1.0 - e_int * e_int);  // [Kellogg2023, Eq. (25)]
}

double e_eff_square_well(double v, double v_crit, double e_int, double d_well, double m_eff) {
  require_in_range("v", v, Range::non_negative(), "m/s");
  require_in_range("v_crit", v_crit, Range::non_negative(), "m/s");
  require_in_range("e_int", e_int, Range::closed(0.0, 1.0));
  require_in_range("D_well", d_well, Range::non_negative(), "J");
  require_in_range("m_eff", m_eff, Range::positive(), "kg");
  if (!(v > v_crit)) return 0.0;  // [Kellogg2023, Eq. (24)] H(x) = 0 for x <= 0
  const double bracket = e_int * e_int + (e_int * e_int - 1.0) * d_well / (2.0 * m_eff * v * v);  // Eq. (23)
  return std::sqrt(std::max(0.0, bracket));  // clamp: rounding at v -> v_c+ only
}

double e_eff(double v, double v_crit, double e_int) {
  require_in_range("v", v, Range::non_negative(), "m/s");
  require_in_range("v_crit", v_crit, Range::non_negative(), "m/s");
  require_in_range("e_int", e_int, Range::closed(0.0, 1.0));
  if (!(v > v_crit)) return 0.0;  // [Kellogg2023, Eq. (24)]
  // [Kellogg2023, Eqs. (23), (25)]: e^2 - e^2 v_c^2/v^2, as (v - v_c)(v + v_c)/v^2 (no cancellation)
  return e_int * std::sqrt((v - v_crit) * (v + v_crit)) / v;
}

double eeff_z(double v_crit, double sigma2) {
  require_in_range("v_crit", v_crit, Range::non_negative(), "m/s");
  require_in_range("sigma2", sigma2, Range::positive(), "m^2/s^2");
  return v_crit * v_crit / (4.0 * sigma2);
}

double eeff_shape(double z) {
  require_in_range("z", z, Range::non_negative());
  if (z == 0.0) return 1.0;  // z K1(z) -> 1, z K0(z) -> 0
  if (z < kEeffAsymptoticZ) {
    // z e^z [K1(z) - K0(z)] with exponentially scaled Bessel functions (no overflow/underflow)
    return z * (gsl_sf_bessel_K1_scaled(z) - gsl_sf_bessel_K0_scaled(z));
  }
  // Large z: e^z K_nu(z) = sqrt(pi/(2z)) sum_k a_k(nu)/z^k,
  // a_k(nu) = prod_{m=1..k} (4 nu^2 - (2m - 1)^2) / (k! 8^k)  [Abramowitz-Stegun 9.7.2].
  // G(z) = z sqrt(pi/(2z)) sum_k (a_k(1) - a_k(0))/z^k; a_0(1) - a_0(0) = 0. Stop at the smallest term.
  double a1 = 1.0, a0 = 1.0, sum = 0.0, last = HUGE_VAL, zk = 1.0;
  for (int k = 1; k <= kMaxAsymptoticTerms; ++k) {
    const double odd = (2.0 * k - 1.0) * (2.0 * k - 1.0);
    a1 *= (4.0 - odd) / (8.0 * k);
    a0 *= (0.0 - odd) / (8.0 * k);
    zk *= z;
    const double term = (a1 - a0) / zk;
    if (std::abs(term) >= last) break;  // asymptotic series: optimal truncation
    sum += term;
    last = std::abs(term);
    if (last < 1e-18 * std::abs(sum)) break;
  }
  return z * std::sqrt(constants::kPi / (2.0 * z)) * sum;
}

double mean_e_eff(double v_crit, double sigma2, double e_int) {
  check_common(v_crit, sigma2, e_int);
  return e_int * eeff_shape(eeff_z(v_crit, sigma2));  // [Kellogg2023, Eq. (22)] closed form (ERRATA)
}

double mean_e_eff(double v_crit, double sigma2, double e_int, double lower) {
  check_common(v_crit, sigma2, e_int);
  require_in_range("lower limit of Eq. (22)", lower, Range::non_negative(), "m/s");
  if (lower <= v_crit) {
    // numerator as in the pair case, denominator exp(-L^2/(2 sigma2)) instead of exp(-v_c^2/(2 sigma2))
    const double shift = (v_crit - lower) * (v_crit + lower) / (2.0 * sigma2);
    return mean_e_eff(v_crit, sigma2, e_int) * std::exp(-shift);
  }
  return mean_e_eff_quadrature(v_crit, sigma2, e_int, lower);
}

double mean_e_eff_quadrature(double v_crit, double sigma2, double e_int, double lower, double* abs_err) {
  check_common(v_crit, sigma2, e_int);
  require_in_range("lower limit of Eq. (22)", lower, Range::non_negative(), "m/s");
  // Substitution v^2 = a^2 + 2 sigma2 s^2, a = max(L, v_c):
  //   int_a^inf e_eff f dv = exp(-a^2/(2 sigma2)) int_0^inf e_eff(v(s)) 2 s exp(-s^2) ds,
  //   int_L^inf f dv = exp(-L^2/(2 sigma2)).
  const double a = std::max(lower, v_crit);
  struct Ctx {
    double a, vc, s2, e;
  } ctx{a, v_crit, sigma2, e_int};
  auto integrand = [](double s, void* p) -> double {
    const auto* c = static_cast<const Ctx*>(p);
    const double v2 = c->a * c->a + 2.0 * c->s2 * s * s;
    // 1 - v_c^2/v^2 = ((a - v_c)(a + v_c) + 2 sigma2 s^2)/v^2, without cancellation at a = v_c
    const double one_minus = ((c->a - c->vc) * (c->a + c->vc) + 2.0 * c->s2 * s * s) / v2;
    return c->e * std::sqrt(one_minus) * 2.0 * s * std::exp(-s * s);
  };
  gsl_function F{+integrand, &ctx};
  std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> w(
      gsl_integration_workspace_alloc(kQuadWorkspace), &gsl_integration_workspace_free);
  double result = 0, err = 0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  const int status = gsl_integration_qagiu(&F, 0.0, kQuadEpsAbs, kQuadEpsRel, kQuadWorkspace, w.get(), &result, &err);
  gsl_set_error_handler(old);
  if (status != GSL_SUCCESS && status != GSL_EROUND)
    throw NumericalFailure("mean_e_eff_quadrature: QAGIU failed (" + std::string(gsl_strerror(status)) +
                           ") at v_crit = " + format_number(v_crit) + " m/s, sigma2 = " + format_number(sigma2));
  if (abs_err) *abs_err = err;
  const double shift = (a - lower) * (a + lower) / (2.0 * sigma2);
  return result * std::exp(-shift);
}

}  // namespace cohbench::kinetic
