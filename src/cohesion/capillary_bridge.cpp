// Capillary bridge, exact solution — see capillary_bridge.h for the model card.
#include "cohesion/capillary_bridge.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>
#include <algorithm>

#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"
#include "scene/scene.h"

namespace cohbench::cohesion {

namespace {

constexpr double kHalfPi = 0.5 * constants::kPi;
/// Largest β tried: tan β stays finite; the large branch has D < 0 long before.
constexpr double kBetaMax = kHalfPi - 1e-6;
/// Smallest β of the rupture scan (the rupture angle is ~√(Kelvin ratio) ≥ ~1e-4 in range).
constexpr double kBetaScanMin = 1e-9;
constexpr int kScanPoints = 400;        ///< log-spaced β grid for bracketing the maximum of D(β)
constexpr int kMaxIterations = 200;     ///< GSL Brent iterations (converges in ~40)
constexpr double kBetaRelTol = 1e-15;   ///< β tolerance of root and minimiser [rad, relative]
constexpr double kEnergyRelTol = 1e-10; ///< QAG relative tolerance of W
constexpr std::size_t kQagWorkspace = 256;

/// Disables GSL's abort-on-error handler in this scope (library code never aborts).
struct GslNoAbort {
  gsl_error_handler_t* old;
  GslNoAbort() : old(gsl_set_error_handler_off()) {}
  ~GslNoAbort() { gsl_set_error_handler(old); }
};

/// Solves the quadratic c2 x² + c1 x + c0 = 0 in x = D/(2 r_s) for fixed β and returns its
/// smaller root (the physical one), or NaN if the discriminant is negative. K = σ/(Δp R_o).
/// Coefficients (docs/theory-capillary.md), written without cancellation at small β:
///   c2 = s(t − s), c1 = t(2s − 1) − 2 s (s−1) + K(2s − t), c0 = t²(t − s + 1)/(s + 1) + K(2(s−1) − t)
/// with s = sec β, t = tan β, s − 1 = t²/(s + 1).  [Kellogg2023, Eqs. (5)-(7), rearranged]
double solve_x(double beta, double k) {
  const double c = std::cos(beta), sn = std::sin(beta);
  const double s = 1.0 / c, t = sn / c;
  const double sm1 = t * t / (s + 1.0);                         // sec β − 1
  const double s_minus_t = c / (1.0 + sn);                       // sec β − tan β
  const double one_minus_smt = (sn + 2.0 * std::pow(std::sin(0.5 * beta), 2)) / (1.0 + sn);  // 1 − (s − t)
  const double c2 = -s * s_minus_t;
  const double c1 = t * (2.0 * s - 1.0) - 2.0 * s * sm1 + k * (2.0 * s - t);
  const double c0 = t * t * one_minus_smt / (s + 1.0) + k * (2.0 * sm1 - t);
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (!(disc >= 0)) return std::numeric_limits<double>::quiet_NaN();
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  const double r1 = q / c2;
  const double r2 = (q != 0) ? c0 / q : r1;
  return std::min(r1, r2);
}

}  // namespace

RadiusReading parse_radius_reading(std::string_view name) {
  if (name == "asperity") return RadiusReading::Asperity;
  if (name == "particle") return RadiusReading::Particle;
  throw InvalidParameter("cohesion.radius_reading = " + std::string(name) + ": must be one of asperity, particle");
}

const char* radius_reading_name(RadiusReading r) {
  switch (r) {
    case RadiusReading::Asperity: return "asperity";
    case RadiusReading::Particle: return "particle";
    default: throw InvalidParameter("RadiusReading: unknown enum value");
  }
}

CapillaryParams capillary_params(const scene::Scene& s) {
  CapillaryParams p;
  p.surface_tension = s.real("cohesion.surface_tension");
  p.relative_humidity = s.real("cohesion.relative_humidity");
  p.temperature = s.real("cohesion.temperature");
  p.liquid_molar_density = s.real("cohesion.liquid_molar_density");
  p.gas_constant = s.real("cohesion.gas_constant");
  p.asperity_wavelength = s.real("cohesion.asperity_wavelength");
  p.asperity_rms = s.real("cohesion.asperity_rms");
  p.asperity_constant = s.real("cohesion.asperity_constant");
  p.min_separation = s.real("cohesion.min_separation");
  p.particle_radius = 0.5 * s.real("particle.diameter");
  p.radius_reading = parse_radius_reading(s.choice("cohesion.radius_reading"));
  validate(p);
  return p;
}

void validate(const CapillaryParams& p) {
  require_in_range("CapillaryParams.surface_tension", p.surface_tension, Range::positive(), "N/m");
  require_in_range("CapillaryParams.relative_humidity", p.relative_humidity,
                   Range::closed(kRelativeHumidityMin, kRelativeHumidityMax), "-");
  require_in_range("CapillaryParams.temperature", p.temperature, Range::positive(), "K");
  require_in_range("CapillaryParams.liquid_molar_density", p.liquid_molar_density, Range::positive(), "mol/m^3");
  require_in_range("CapillaryParams.gas_constant", p.gas_constant, Range::positive(), "J/(mol K)");
  require_in_range("CapillaryParams.asperity_wavelength", p.asperity_wavelength, Range::positive(), "m");
  require_in_range("CapillaryParams.asperity_rms", p.asperity_rms, Range::positive(), "m");
  require_in_range("CapillaryParams.asperity_constant", p.asperity_constant, Range::positive(), "-");
  require_in_range("CapillaryParams.min_separation", p.min_separation, Range::positive(), "m");
  require_in_range("CapillaryParams.particle_radius", p.particle_radius, Range::positive(), "m");
}

double asperity_radius(const CapillaryParams& p) {
  return p.asperity_wavelength * p.asperity_wavelength / (32.0 * p.asperity_constant * p.asperity_rms);  // Table 2
}

double laplace_pressure(const CapillaryParams& p) {
  return -p.liquid_molar_density * p.gas_constant * p.temperature * std::log(p.relative_humidity);  // Eq. (4)
}

double kelvin_radius(const CapillaryParams& p) { return p.surface_tension / laplace_pressure(p); }

CapillaryBridge::CapillaryBridge(const CapillaryParams& p) : p_(p) {
  validate(p_);
  dp_ = cohesion::laplace_pressure(p_);
  rs_ = cohesion::asperity_radius(p_);
  ro_ = p_.radius_reading == RadiusReading::Asperity ? rs_ : p_.particle_radius;
  kelvin_ratio_ = p_.surface_tension / (dp_ * ro_);
  require(std::isfinite(rs_) && std::isfinite(kelvin_ratio_) && kelvin_ratio_ > 0, "CapillaryParams",
          "r_s = " + format_number(rs_) + " m, sigma/(dp R) = " + format_number(kelvin_ratio_),
          "must give a finite asperity radius and Kelvin ratio");

  // 1. Bracket the maximum of x(β) on a log-spaced grid.
  const GslNoAbort guard;
  auto x_of = [this](double b) { return solve_x(b, kelvin_ratio_); };
  int best = -1;
  double best_x = -std::numeric_limits<double>::infinity();
  std::vector<double> grid(kScanPoints);
  for (int i = 0; i < kScanPoints; ++i) {
    grid[i] = kBetaScanMin * std::pow(kBetaMax / kBetaScanMin, double(i) / (kScanPoints - 1));
    const double x = x_of(grid[i]);
    if (std::isfinite(x) && x > best_x) { best_x = x; best = i; }
  }
  if (best <= 0 || best >= kScanPoints - 1)
    throw NumericalFailure("CapillaryBridge: the maximum of D(beta) (rupture) is not inside (" +
                           format_number(kBetaScanMin) + ", " + format_number(kBetaMax) +
                           ") rad; sigma/(dp R) = " + format_number(kelvin_ratio_));
  // 2. Brent minimisation of −x(β).
  struct Ctx { double k; };
  Ctx ctx{kelvin_ratio_};
  gsl_function fm;
  fm.function = [](double b, void* c) { return -solve_x(b, static_cast<Ctx*>(c)->k); };
  fm.params = &ctx;
  std::unique_ptr<gsl_min_fminimizer, decltype(&gsl_min_fminimizer_free)> mn(
      gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent), &gsl_min_fminimizer_free);
  double lo = grid[best - 1], hi = grid[best + 1], m = grid[best];
  if (gsl_min_fminimizer_set_with_values(mn.get(), &fm, m, -best_x, lo, -x_of(lo), hi, -x_of(hi)) != GSL_SUCCESS)
    throw NumericalFailure("CapillaryBridge: could not bracket the rupture angle");
  for (int it = 0; it < kMaxIterations; ++it) {
    gsl_min_fminimizer_iterate(mn.get());
    lo = gsl_min_fminimizer_x_lower(mn.get());
    hi = gsl_min_fminimizer_x_upper(mn.get());
    if (gsl_min_test_interval(lo, hi, 0.0, kBetaRelTol * 8) == GSL_SUCCESS) break;
  }
  rupture_ = at_angle(gsl_min_fminimizer_x_minimum(mn.get()));
  // 3. A large-branch bracket end where D(β) < D_min.
  double b = rupture_.beta;
  do {
    b = std::min(kBetaMax, 2.0 * b);
    const double x = x_of(b);
    if (std::isfinite(x) && 2.0 * rs_ * x < p_.min_separation) break;
  } while (b < kBetaMax);
  beta_far_ = b;
  if (cohesive() && !(2.0 * rs_ * x_of(beta_far_) < p_.min_separation))
    throw NumericalFailure("CapillaryBridge: no meniscus with D < D_min on the large-beta branch");
  const BridgeGeometry at_min = cohesive() ? solve(p_.min_separation) : rupture_;
  require(at_min.a1 > 0 && at_min.a2 > 0, "CapillaryParams", "a1 = " + format_number(at_min.a1) + " m, a2 = " +
          format_number(at_min.a2) + " m at D_min", "the meniscus radii must be positive (toroidal bridge)");
}

BridgeGeometry CapillaryBridge::at_angle(double beta) const {
  BridgeGeometry g;
  g.beta = beta;
  const double x = solve_x(beta, kelvin_ratio_);
  const double c = std::cos(beta), sn = std::sin(beta);
  const double s = 1.0 / c, t = sn / c;
  const double sm1 = t * t / (s + 1.0);
  const double s_minus_t = c / (1.0 + sn);
  const double one_minus_smt = (sn + 2.0 * std::pow(std::sin(0.5 * beta), 2)) / (1.0 + sn);
  g.separation = 2.0 * rs_ * x;                       // x = D/(2 r_s)
  g.a1 = ro_ * (sm1 + x * s);                         // Eq. (6): R[(1+x) sec β − 1]
  g.a2 = ro_ * (one_minus_smt - x * s_minus_t);       // Eq. (7): R[(1+x)(tan β − sec β) + 1]
  g.force = 2.0 * constants::kPi * g.a2 * p_.surface_tension + constants::kPi * g.a2 * g.a2 * dp_;  // Eq. (2)
  return g;
}

BridgeGeometry CapillaryBridge::solve(double separation) const {
  if (!cohesive())
    throw InvalidParameter("separation = " + format_number(separation) +
                           " m: no meniscus exists at or beyond D_min (rupture distance " +
                           format_number(rupture_distance()) + " m <= D_min)");
  require_in_range("separation", separation, Range::closed(p_.min_separation, rupture_distance()), "m");
  if (separation == rupture_distance()) return rupture_;
  const GslNoAbort guard;
  struct Ctx { double k, target_x; };
  Ctx ctx{kelvin_ratio_, separation / (2.0 * rs_)};
  gsl_function f;
  f.function = [](double b, void* c) {
    auto* cc = static_cast<Ctx*>(c);
    return solve_x(b, cc->k) - cc->target_x;
  };
  f.params = &ctx;
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> rs(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  if (gsl_root_fsolver_set(rs.get(), &f, rupture_.beta, beta_far_) != GSL_SUCCESS)
    throw NumericalFailure("CapillaryBridge::solve: beta not bracketed at D = " + format_number(separation) + " m");
  double lo = rupture_.beta, hi = beta_far_;
  for (int it = 0; it < kMaxIterations; ++it) {
    gsl_root_fsolver_iterate(rs.get());
    lo = gsl_root_fsolver_x_lower(rs.get());
    hi = gsl_root_fsolver_x_upper(rs.get());
    if (gsl_root_test_interval(lo, hi, 0.0, kBetaRelTol) == GSL_SUCCESS) break;
  }
  BridgeGeometry g = at_angle(gsl_root_fsolver_root(rs.get()));
  if (!std::isfinite(g.force))
    throw NumericalFailure("CapillaryBridge::solve: non-finite force at D = " + format_number(separation) + " m");
  return g;
}

double CapillaryBridge::force(double separation) const {
  if (!cohesive() || !(separation <= rupture_distance())) return 0.0;  // ruptured (also NaN input)
  if (separation <= p_.min_separation) return solve(p_.min_separation).force;  // Eq. (3)
  return solve(separation).force;                                              // Eq. (2)
}

double CapillaryBridge::cohesive_energy() const {
  if (!cohesive()) return 0.0;
  const GslNoAbort guard;
  gsl_function f;
  f.function = [](double u, void* c) {
    auto* self = static_cast<const CapillaryBridge*>(c);
    const double d = std::max(self->min_separation(), self->rupture_distance() - u * u);
    return 2.0 * u * self->force(d);  // dD = −2u du
  };
  f.params = const_cast<CapillaryBridge*>(this);
  std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> ws(
      gsl_integration_workspace_alloc(kQagWorkspace), &gsl_integration_workspace_free);
  double result = 0, abserr = 0;
  const double umax = std::sqrt(rupture_distance() - p_.min_separation);
  const int st = gsl_integration_qag(&f, 0.0, umax, 0.0, kEnergyRelTol, kQagWorkspace, GSL_INTEG_GAUSS31,
                                     ws.get(), &result, &abserr);
  if (st != GSL_SUCCESS && abserr > 1e-7 * std::abs(result))
    throw NumericalFailure(std::string("CapillaryBridge::cohesive_energy: QAG failed: ") + gsl_strerror(st));
  return result;
}

double CapillaryBridge::eq5_residual(const BridgeGeometry& g) const {
  return (dp_ - p_.surface_tension * (1.0 / g.a1 - 1.0 / g.a2)) / dp_;  // Eq. (4) − Eq. (5)
}

}  // namespace cohbench::cohesion
