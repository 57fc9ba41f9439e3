#include "kinetic/success_factors.h"

#include <cmath>

#include "core/validate.h"
#include "kinetic/collision_frequency.h"

namespace cohbench::kinetic {

namespace {
/// x = v^2/(2 sigma2), the exponent of Eqs. (18)-(19).
double exponent(double v, double sigma2) {
  require_in_range("v_crit", v, Range::non_negative(), "m/s");
  require_in_range("sigma2", sigma2, Range::positive(), "m^2/s^2");
  return v * v / (2.0 * sigma2);
}
}  // namespace

double psi_agglomeration(double v, double sigma2) {
  return -std::expm1(-exponent(v, sigma2));  // [Kellogg2023, Eq. (18)]
}

double psi_breakage(double v, double sigma2) {
  return std::exp(-exponent(v, sigma2));  // [Kellogg2023, Eq. (19)]
}

double log_psi_breakage(double v, double sigma2) {
  return -exponent(v, sigma2);  // [Kellogg2023, Eq. (19)], log space
}

double v_crit_from_psi_agglomeration(double psi_a, double sigma2) {
  require_in_range("psi_a", psi_a, Range::closed_open(0.0, 1.0));
  require_in_range("sigma2", sigma2, Range::positive(), "m^2/s^2");
  return std::sqrt(-2.0 * sigma2 * std::log1p(-psi_a));  // [Kellogg2023, Eq. (18)] inverted
}

double v_crit_from_log_psi_breakage(double log_psi_b, double sigma2) {
  require_in_range("ln psi_b", log_psi_b, {-Range::inf, 0.0, false, true});
  require_in_range("sigma2", sigma2, Range::positive(), "m^2/s^2");
  return std::sqrt(-2.0 * sigma2 * log_psi_b);  // [Kellogg2023, Eq. (19)] inverted
}

double v_crit_from_psi_breakage(double psi_b, double sigma2) {
  require_in_range("psi_b", psi_b, Range::open_closed(0.0, 1.0));
  return v_crit_from_log_psi_breakage(std::log(psi_b), sigma2);
}

double aggregation_kernel(double psi_a, double d_ij, double g0, double sigma2, bool like_pair) {
  require_in_range("psi_a", psi_a, Range::closed(0.0, 1.0));
  return psi_a * collision_kernel(d_ij, g0, sigma2, like_pair);  // [Kellogg2023, Eq. (15)]
}

double breakage_kernel(double psi_b, double d_ij, double g0, double sigma2, bool like_pair) {
  require_in_range("psi_b", psi_b, Range::closed(0.0, 1.0));
  return psi_b * collision_kernel(d_ij, g0, sigma2, like_pair);  // [Kellogg2023, Eq. (16)]
}

}  // namespace cohbench::kinetic
