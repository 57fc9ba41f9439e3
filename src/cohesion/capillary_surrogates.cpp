// Capillary force surrogates — see capillary_surrogates.h for the model card.
#include "cohesion/capillary_surrogates.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"
#include "scene/scene.h"

namespace cohbench::cohesion {

namespace {
constexpr int kMinOrder = 2;
constexpr int kMaxOrder = 64;
constexpr double kEnergyRelTol = 1e-10;
constexpr std::size_t kQagWorkspace = 256;
}  // namespace

SurrogateKind parse_surrogate_kind(std::string_view name) {
  if (name == "exact") return SurrogateKind::Exact;
  if (name == "polynomial5") return SurrogateKind::Polynomial5;
  if (name == "sqrt-chebyshev") return SurrogateKind::SqrtChebyshev;
  throw InvalidParameter("cohesion.surrogate = " + std::string(name) +
                         ": must be one of exact, polynomial5, sqrt-chebyshev");
}

const char* surrogate_kind_name(SurrogateKind k) {
  switch (k) {
    case SurrogateKind::Exact: return "exact";
    case SurrogateKind::Polynomial5: return "polynomial5";
    case SurrogateKind::SqrtChebyshev: return "sqrt-chebyshev";
    default: throw InvalidParameter("SurrogateKind: unknown enum value");
  }
}

CapillaryForceTable CapillaryForceTable::build(std::shared_ptr<const CapillaryBridge> exact, SurrogateKind kind,
                                               int order) {
  if (!exact) throw InvalidParameter("CapillaryForceTable::build: exact model is null");
  CapillaryForceTable t;
  t.kind_ = kind;
  t.exact_ = exact;
  t.d_min_ = exact->min_separation();
  if (!exact->cohesive()) return t;  // disabled: the bridge ruptures below D_min
  t.enabled_ = true;
  t.d_rup_ = exact->rupture_distance();
  const double width = t.d_rup_ - t.d_min_;
  switch (kind) {
    case SurrogateKind::Exact:
      t.coef_ = {0.0};
      break;
    case SurrogateKind::Polynomial5: {
      // Least squares in t = (D - mid)/half on equally spaced samples.  [Kellogg2023, Sec. 2.1.2]
      t.mid_ = 0.5 * (t.d_min_ + t.d_rup_);
      t.inv_half_ = 2.0 / width;
      const int n = kPolynomialFitSamples, m = kPaperPolynomialDegree + 1;
      Eigen::MatrixXd a(n, m);
      Eigen::VectorXd b(n);
      for (int i = 0; i < n; ++i) {
        const double d = (i == n - 1) ? t.d_rup_ : t.d_min_ + width * i / (n - 1);
        const double x = (d - t.mid_) * t.inv_half_;
        double p = 1;
        for (int k = 0; k < m; ++k, p *= x) a(i, k) = p;
        b(i) = exact->force(d);
      }
      const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
      t.coef_.assign(c.data(), c.data() + m);
      break;
    }
    case SurrogateKind::SqrtChebyshev: {
      require_in_range("cohesion.surrogate_order", order, Range::closed(kMinOrder, kMaxOrder), "-");
      const double smax = std::sqrt(width);
      t.inv_smax_ = 1.0 / smax;
      const int n = order + 1;
      std::vector<double> f(n);
      for (int j = 0; j < n; ++j) {
        const double y = std::cos(constants::kPi * (j + 0.5) / n);  // Chebyshev nodes (first kind)
        const double s = 0.5 * (y + 1.0) * smax;
        f[j] = exact->force(std::max(t.d_min_, t.d_rup_ - s * s));
      }
      t.coef_.assign(n, 0.0);
      for (int k = 0; k < n; ++k) {
        double acc = 0;
        for (int j = 0; j < n; ++j) acc += f[j] * std::cos(constants::kPi * k * (j + 0.5) / n);
        t.coef_[k] = (k == 0 ? 1.0 : 2.0) * acc / n;
      }
      break;
    }
    default:
      throw InvalidParameter("SurrogateKind: unknown enum value");
  }
  t.f_min_ = (kind == SurrogateKind::Exact) ? exact->force(t.d_min_) : t.eval_inside(t.d_min_);
  return t;
}

CapillaryForceTable CapillaryForceTable::from_scene(const scene::Scene& s) {
  const CapillaryParams p = capillary_params(s);
  const SurrogateKind kind = parse_surrogate_kind(s.choice("cohesion.surrogate"));
  const int order = static_cast<int>(s.integer("cohesion.surrogate_order"));
  if (!s.boolean("cohesion.enabled")) {
    CapillaryForceTable t;
    t.kind_ = kind;
    t.d_min_ = p.min_separation;
    return t;
  }
  return build(std::make_shared<const CapillaryBridge>(p), kind, order);
}

double CapillaryForceTable::cohesive_energy() const {
  if (!enabled_) return 0.0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  gsl_function f;
  f.function = [](double u, void* c) {
    auto* self = static_cast<const CapillaryForceTable*>(c);
    return 2.0 * u * self->force(std::max(self->d_min_, self->d_rup_ - u * u));
  };
  f.params = const_cast<CapillaryForceTable*>(this);
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(kQagWorkspace);
  double result = 0, abserr = 0;
  const int st = gsl_integration_qag(&f, 0.0, std::sqrt(d_rup_ - d_min_), 0.0, kEnergyRelTol, kQagWorkspace,
                                     GSL_INTEG_GAUSS31, ws, &result, &abserr);
  gsl_integration_workspace_free(ws);
  gsl_set_error_handler(old);
  if (st != GSL_SUCCESS && abserr > 1e-7 * std::abs(result))
    throw NumericalFailure(std::string("CapillaryForceTable::cohesive_energy: QAG failed: ") + gsl_strerror(st));
  return result;
}

}  // namespace cohbench::cohesion
