#include "kinetic/collision_frequency.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"
#include "kinetic/radial_distribution.h"

namespace cohbench::kinetic {

namespace {
constexpr int kDofSinglet = 3;  // [Kellogg2023, text after Eq. (19)]
constexpr int kDofDoublet = 5;
constexpr int kDofLarger = 6;
constexpr double kRootRelTol = 1e-14;
constexpr int kRootMaxIter = 200;

double like_factor(bool like_pair) { return like_pair ? 0.5 : 1.0; }  // 1/(1 + delta_ij)
}  // namespace

int dof_for_size(int size_index) {
  require_in_range("size index i", size_index, Range::at_least(1));
  if (size_index == 1) return kDofSinglet;
  if (size_index == 2) return kDofDoublet;
  return kDofLarger;
}

double theta_from_temperature(double temperature_J, double mass_kg) {
  require_in_range("T", temperature_J, Range::non_negative(), "J");
  require_in_range("m", mass_kg, Range::positive(), "kg");
  return temperature_J / mass_kg;
}

double relative_velocity_variance(double theta_i, double dof_i, double theta_j, double dof_j) {
  require_in_range("theta_i", theta_i, Range::non_negative(), "m^2/s^2");
  require_in_range("theta_j", theta_j, Range::non_negative(), "m^2/s^2");
  require_in_range("dof_i", dof_i, Range::positive());
  require_in_range("dof_j", dof_j, Range::positive());
  const double s2 = 3.0 * theta_i / dof_i + 3.0 * theta_j / dof_j;  // [Kellogg2023, Eq. (17)-(19)]
  require_in_range("sigma2 = 3 theta_i/dof_i + 3 theta_j/dof_j", s2, Range::positive(), "m^2/s^2");
  return s2;
}

double collision_kernel(double d_ij, double g0, double sigma2, bool like_pair) {
  require_in_range("d_ij", d_ij, Range::non_negative(), "m");
  require_in_range("g0", g0, Range::positive());
  require_in_range("sigma2", sigma2, Range::non_negative(), "m^2/s^2");
  // [Kellogg2023, Eq. (17)], square root restored (ERRATA); like pairs counted once.
  return d_ij * d_ij * g0 * std::sqrt(8.0 * constants::kPi * sigma2) * like_factor(like_pair);
}

double collision_frequency(double n_i, double n_j, double d_ij, double g0, double sigma2, bool like_pair) {
  require_in_range("n_i", n_i, Range::non_negative(), "1/m^3");
  require_in_range("n_j", n_j, Range::non_negative(), "1/m^3");
  return n_i * n_j * collision_kernel(d_ij, g0, sigma2, like_pair);  // [Kellogg2023, Eq. (17)]
}

namespace {
/// Right-hand side d^2 g0(d) of the inverted Eq. (17).
double inversion_target(double omega, double n_i, double n_j, double sigma2, bool like_pair) {
  require_in_range("omega", omega, Range::non_negative(), "1/(m^3 s)");
  require_in_range("n_i", n_i, Range::positive(), "1/m^3");
  require_in_range("n_j", n_j, Range::positive(), "1/m^3");
  require_in_range("sigma2", sigma2, Range::positive(), "m^2/s^2");
  // [Kellogg2023, Eq. (17)] rearranged: d^2 g0 = omega (1 + delta) / (n_i n_j sqrt(8 pi sigma2))
  return omega / (n_i * n_j * std::sqrt(8.0 * constants::kPi * sigma2) * like_factor(like_pair));
}
}  // namespace

double collision_diameter_from_omega(double omega, double n_i, double n_j, double g0, double sigma2,
                                     bool like_pair) {
  require_in_range("g0", g0, Range::positive());
  return std::sqrt(inversion_target(omega, n_i, n_j, sigma2, like_pair) / g0);
}

double collision_diameter_from_omega(double omega, double n_i, double n_j, double sigma2, bool like_pair,
                                     const std::function<double(double)>& g0_of_d, double d_max) {
  require_in_range("d_max", d_max, Range::positive(), "m");
  const double target = inversion_target(omega, n_i, n_j, sigma2, like_pair);
  if (target == 0.0) return 0.0;
  struct Ctx {
    const std::function<double(double)>* g;
    double target;
  } ctx{&g0_of_d, target};
  auto h = [](double d, void* p) -> double {
    auto* c = static_cast<Ctx*>(p);
    return d * d * (*c->g)(d) - c->target;
  };
  // Bracket: h(0+) = -target < 0; find the largest admissible d (just below d_max) with h > 0.
  const double hi = d_max * (1.0 - 1e-12);
  const double h_hi = h(hi, &ctx);
  if (!(h_hi > 0.0))
    throw InvalidParameter("omega = " + format_number(omega) + ": collision diameter would exceed d_max = " +
                           format_number(d_max) + " m (d^2 g0(d) at d_max = " + format_number(h_hi + target) +
                           " < required " + format_number(target) + " m^2)");
  gsl_function F{+h, &ctx};
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> s(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  // Lower end: the fixed-g0 estimate with g0 at d -> 0 is an upper bound of the root for
  // non-decreasing g0; a bracket (0, hi] is always valid.
  gsl_root_fsolver_set(s.get(), &F, 0.0, hi);
  double root = 0.5 * hi;
  int status = GSL_CONTINUE;
  for (int it = 0; it < kRootMaxIter && status == GSL_CONTINUE; ++it) {
    if (gsl_root_fsolver_iterate(s.get()) != GSL_SUCCESS) break;
    root = gsl_root_fsolver_root(s.get());
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s.get()), gsl_root_fsolver_x_upper(s.get()), 0.0,
                                    kRootRelTol);
  }
  gsl_set_error_handler(old);
  if (status != GSL_SUCCESS)
    throw NumericalFailure("collision_diameter_from_omega: Brent root of d^2 g0(d) = " + format_number(target) +
                           " did not converge");
  return root;
}

double collision_diameter_from_omega_cs(double omega, double n, double sigma2) {
  require_in_range("n", n, Range::positive(), "1/m^3");
  // phi = n pi d^3/6 < 1  =>  d < (6/(pi n))^(1/3)
  const double d_max = std::cbrt(6.0 / (constants::kPi * n));
  auto g0 = [n](double d) { return carnahan_starling_g0(n * constants::kPi * d * d * d / 6.0); };
  return collision_diameter_from_omega(omega, n, n, sigma2, true, g0, d_max);
}

}  // namespace cohbench::kinetic
