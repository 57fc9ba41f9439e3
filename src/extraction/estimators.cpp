// cohbench extraction — the small statistics of the extraction: one-sided zero-count bounds, the
// Clopper–Pearson interval, the type-7 quantile and the maximum-likelihood threshold of binomial
// counts (Eqs. 18-19 form). Declared in continuum_inputs.h ("building blocks").
#include "extraction/continuum_inputs.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::extraction {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double zero_count_binomial_upper(double trials, double level) {
  require_in_range("trials", trials, Range::positive());
  require_in_range("level", level, Range::open(0.0, 1.0));
  return -std::expm1(std::log1p(-level) / trials);  // 1 - (1-level)^(1/n), exact for k = 0
}

double zero_count_poisson_upper(double level) {
  require_in_range("level", level, Range::open(0.0, 1.0));
  return -std::log1p(-level);  // P(0 | mu) = exp(-mu) = 1 - level
}

std::pair<double, double> clopper_pearson(double k, double n, double level) {
  require_in_range("n", n, Range::positive());
  require_in_range("k", k, Range::closed(0.0, n));
  require_in_range("level", level, Range::open(0.0, 1.0));
  const double a = 0.5 * (1.0 - level);
  // Beta quantiles by GSL Brent on the (robust) Beta CDF: gsl_cdf_beta_Pinv's own Newton
  // iteration fails to converge for large, lopsided counts (e.g. 9900 of 10000).
  auto beta_quantile = [](double prob, double pa, double pb) {
    struct Ctx {
      double prob, pa, pb;
    } ctx{prob, pa, pb};
    auto f = [](double x, void* v) -> double {
      const auto* c = static_cast<const Ctx*>(v);
      return gsl_cdf_beta_P(x, c->pa, c->pb) - c->prob;
    };
    gsl_function F{+f, &ctx};
    gsl_error_handler_t* old = gsl_set_error_handler_off();
    std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
        gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
    gsl_root_fsolver_set(solver.get(), &F, 0.0, 1.0);
    int status = GSL_CONTINUE;
    double root = 0.5;
    for (int it = 0; it < 300 && status == GSL_CONTINUE; ++it) {
      gsl_root_fsolver_iterate(solver.get());
      root = gsl_root_fsolver_root(solver.get());
      status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver.get()), gsl_root_fsolver_x_upper(solver.get()),
                                      1e-15, 1e-12);
    }
    gsl_set_error_handler(old);
    if (status != GSL_SUCCESS) throw NumericalFailure("clopper_pearson: Beta quantile did not converge");
    return root;
  };
  const double lo = k == 0 ? 0.0 : beta_quantile(a, k, n - k + 1);
  const double hi = k == n ? 1.0 : beta_quantile(1.0 - a, k + 1, n - k);
  return {lo, hi};
}

double quantile_sorted(const std::vector<double>& s, double q) {
  if (s.empty()) return kNaN;
  const double h = (static_cast<double>(s.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, s.size() - 1);
  const double w = h - static_cast<double>(lo);
  if (w == 0.0 || s[lo] == s[hi]) return s[lo];
  if (std::isinf(s[hi])) return s[hi];
  return s[lo] + w * (s[hi] - s[lo]);
}

double threshold_mle(const std::vector<double>& sigma2, const std::vector<double>& succ,
                     const std::vector<double>& fail) {
  // Log-likelihood in x = v^2 with a_k = 1/(2 sigma2_k):
  //   L(x) = sum succ_k ln(1 - e^{-a_k x}) - fail_k a_k x,
  //   L'(x) = sum succ_k a_k / expm1(a_k x) - sum fail_k a_k   (strictly decreasing: L concave).
  // [Kellogg2023, Eqs. (18)-(19)] success probability 1 - exp(-v^2/(2 sigma2)).
  double s_tot = 0, f_tot = 0, fa = 0;
  for (std::size_t k = 0; k < sigma2.size(); ++k) {
    s_tot += succ[k];
    f_tot += fail[k];
    fa += fail[k] / (2.0 * sigma2[k]);
  }
  if (s_tot == 0) return 0.0;
  if (f_tot == 0) return kInf;
  struct Ctx {
    const std::vector<double>* s2;
    const std::vector<double>* succ;
    double fa;
  } ctx{&sigma2, &succ, fa};
  // Solve in u = ln x for scale-free bracketing.
  auto dl = [](double u, void* p) -> double {
    const auto* c = static_cast<const Ctx*>(p);
    const double x = std::exp(u);
    double g = 0;
    for (std::size_t k = 0; k < c->s2->size(); ++k) {
      const double a = 1.0 / (2.0 * (*c->s2)[k]);
      if ((*c->succ)[k] > 0) g += (*c->succ)[k] * a / std::expm1(a * x);
    }
    return g / c->fa - 1.0;  // normalised: the root of L'(x) = 0
  };
  // Start from the pooled estimate with the mean sigma2.
  double s2m = 0;
  for (double s : sigma2) s2m += s;
  s2m /= static_cast<double>(sigma2.size());
  const double x0 = -2.0 * s2m * std::log1p(-s_tot / (s_tot + f_tot));
  double lo = std::log(std::max(x0, 1e-300)) - 1.0, hi = lo + 2.0;
  int guard = 0;
  while (dl(lo, &ctx) < 0 && guard++ < 400) lo -= 2.0;
  guard = 0;
  while (dl(hi, &ctx) > 0 && guard++ < 400) hi += 2.0;
  if (!(dl(lo, &ctx) >= 0 && dl(hi, &ctx) <= 0))
    throw NumericalFailure("threshold_mle: could not bracket the likelihood maximum (successes " + format_number(s_tot) +
                           ", failures " + format_number(f_tot) + ")");
  gsl_function F{+dl, &ctx};
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  gsl_root_fsolver_set(solver.get(), &F, lo, hi);
  int status = GSL_CONTINUE;
  double root = 0.5 * (lo + hi);
  for (int it = 0; it < 200 && status == GSL_CONTINUE; ++it) {
    gsl_root_fsolver_iterate(solver.get());
    root = gsl_root_fsolver_root(solver.get());
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver.get()), gsl_root_fsolver_x_upper(solver.get()),
                                    1e-14, 1e-13);
  }
  gsl_set_error_handler(old);
  if (status != GSL_SUCCESS) throw NumericalFailure("threshold_mle: Brent iteration did not converge");
  return std::sqrt(std::exp(root));
}

}  // namespace cohbench::extraction
