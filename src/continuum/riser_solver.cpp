// cohbench continuum — Odeint drivers and the steady-state solver; see riser_solver.h.
#include "continuum/riser_solver.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <boost/numeric/odeint.hpp>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <limits>
#include <exception>
#include <string>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::continuum {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

namespace {

/// The right-hand side as an Odeint system that counts its evaluations.
struct CountingSystem {
  const RiserRhs* rhs;
  IntegrationStats* stats;
  void operator()(const State& z, State& dz, double t) const {
    ++stats->rhs_evals;
    (*rhs)(z.data(), dz.data(), t);
  }
};

/// GSL odeiv2 adapter: the right-hand side and a forward-difference Jacobian
/// J_kl = (f_k(z + h e_l) - f_k(z))/h, h = sqrt(eps) max(|z_l|, 1e-6); df/dt by the same
/// difference in t (non-zero only with a manufactured forcing).
struct GslContext {
  const RiserRhs* rhs;
  IntegrationStats* stats;
  std::vector<double> f0, f1, zp;
};

int gsl_rhs(double t, const double z[], double dz[], void* params) {
  auto* c = static_cast<GslContext*>(params);
  ++c->stats->rhs_evals;
  try {
    (*c->rhs)(z, dz, t);
  } catch (const NumericalFailure&) {
    return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

int gsl_jacobian(double t, const double z[], double* dfdz, double dfdt[], void* params) {
  auto* c = static_cast<GslContext*>(params);
  ++c->stats->jacobian_evals;
  const std::size_t n = static_cast<std::size_t>(c->rhs->state_size());
  c->f0.resize(n);
  c->f1.resize(n);
  c->zp.assign(z, z + n);
  try {
    (*c->rhs)(z, c->f0.data(), t);
    ++c->stats->rhs_evals;
    const double sq = std::sqrt(std::numeric_limits<double>::epsilon());
    for (std::size_t l = 0; l < n; ++l) {
      const double h = sq * std::max(std::abs(z[l]), 1e-6);
      c->zp[l] = z[l] + h;
      (*c->rhs)(c->zp.data(), c->f1.data(), t);
      ++c->stats->rhs_evals;
      for (std::size_t k = 0; k < n; ++k) dfdz[k * n + l] = (c->f1[k] - c->f0[k]) / h;  // row-major
      c->zp[l] = z[l];
    }
    if (c->rhs->forcing) {
      const double ht = sq * std::max(std::abs(t), 1e-3);
      (*c->rhs)(z, c->f1.data(), t + ht);
      ++c->stats->rhs_evals;
      for (std::size_t k = 0; k < n; ++k) dfdt[k] = (c->f1[k] - c->f0[k]) / ht;
    } else {
      for (std::size_t k = 0; k < n; ++k) dfdt[k] = 0.0;
    }
  } catch (const NumericalFailure&) {
    return GSL_EBADFUNC;
  }
  return GSL_SUCCESS;
}

void require_finite(const State& z, double t) {
  for (std::size_t k = 0; k < z.size(); ++k)
    if (!std::isfinite(z[k]))
      throw NumericalFailure("riser integration: state component " + std::to_string(k) + " is not finite at t = " +
                             format_number(t) + " s");
}

/// A controlled stepper loop that counts accepted and rejected steps.
template <class Controlled, class Sys, class St>
void controlled_loop(Controlled& stepper, Sys sys, St& z, double t0, double t1, double& dt, IntegrationStats& st) {
  double t = t0;
  const double dt_min = 1e-14 * std::max(1.0, std::abs(t1));
  long tries = 0;
  while (t < t1) {
    if (t + dt > t1) dt = t1 - t;
    const odeint::controlled_step_result r = stepper.try_step(sys, z, t, dt);
    if (r == odeint::success) {
      ++st.steps;
      tries = 0;
    } else {
      ++st.rejected;
      if (dt < dt_min || ++tries > 500)
        throw NumericalFailure("riser integration: step size underflow (dt = " + format_number(dt) + " s) at t = " +
                               format_number(t) + " s");
    }
  }
}

}  // namespace

IntegrationStats integrate_fixed(const RiserRhs& rhs, Stepper stepper, State& z, double t0, double t1, long steps) {
  require_in_range("integrate_fixed.steps", static_cast<double>(steps), Range::at_least(1));
  IntegrationStats st;
  CountingSystem sys{&rhs, &st};
  const double dt = (t1 - t0) / static_cast<double>(steps);
  if (stepper == Stepper::Euler) {
    odeint::euler<State> s;
    for (long k = 0; k < steps; ++k) s.do_step(sys, z, t0 + dt * static_cast<double>(k), dt);
  } else if (stepper == Stepper::Rk4) {
    odeint::runge_kutta4<State> s;
    for (long k = 0; k < steps; ++k) s.do_step(sys, z, t0 + dt * static_cast<double>(k), dt);
  } else {
    throw InvalidParameter(std::string("integrate_fixed: stepper = ") + to_string(stepper) + ": must be euler or rk4");
  }
  st.steps = steps;
  require_finite(z, t1);
  return st;
}

IntegrationStats integrate_adaptive(const RiserRhs& rhs, Stepper stepper, double abs_tol, double rel_tol, State& z,
                                    double t0, double t1, double& dt) {
  IntegrationStats st;
  switch (stepper) {
    case Stepper::Dopri5: {
      auto s = odeint::make_controlled(abs_tol, rel_tol, odeint::runge_kutta_dopri5<State>());
      controlled_loop(s, CountingSystem{&rhs, &st}, z, t0, t1, dt, st);
      break;
    }
    case Stepper::CashKarp54: {
      auto s = odeint::make_controlled(abs_tol, rel_tol, odeint::runge_kutta_cash_karp54<State>());
      controlled_loop(s, CountingSystem{&rhs, &st}, z, t0, t1, dt, st);
      break;
    }
    case Stepper::Msbdf: {
      // GSL variable-order BDF (stiff) with the finite-difference Jacobian. Boost 1.74's
      // rosenbrock4 (ublas) does not compile under C++20 (std::allocator::construct was removed),
      // so the stiff-capable method comes from GSL; see docs/theory-riser.md "Numerics".
      GslContext ctx{&rhs, &st, {}, {}, {}};
      gsl_odeiv2_system sys{&gsl_rhs, &gsl_jacobian, z.size(), &ctx};
      gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_standard_new(&sys, gsl_odeiv2_step_msbdf, dt, abs_tol, rel_tol, 1.0, 0.0);
      if (d == nullptr) throw NumericalFailure("riser integration: GSL msbdf driver allocation failed");
      gsl_odeiv2_driver_set_hmin(d, 0.0);
      gsl_odeiv2_driver_set_nmax(d, 10000000);
      double t = t0;
      const int status = gsl_odeiv2_driver_apply(d, &t, t1, z.data());
      dt = d->h > 0 ? d->h : dt;
      st.steps = static_cast<long>(d->n);
      gsl_odeiv2_driver_free(d);
      if (status != GSL_SUCCESS)
        throw NumericalFailure("riser integration (msbdf): GSL status " + std::to_string(status) + " (" +
                               gsl_strerror(status) + ") at t = " + format_number(t) + " s");
      break;
    }
    default:
      throw InvalidParameter(std::string("integrate_adaptive: stepper = ") + to_string(stepper) +
                             ": must be dopri5, cash_karp54 or msbdf");
  }
  require_finite(z, t1);
  return st;
}

RiserResult outputs_from_state(const RiserRhs& rhs, const State& z) {
  const RiserParams& p = rhs.params();
  const int S = rhs.sizes();
  RiserResult r;
  r.eps_s = p.eps_s;
  r.state = z;
  RiserTerms terms;
  State dz(z.size());
  rhs(z.data(), dz.data(), 0.0, &terms);
  r.steady_residual = rhs.steady_residual(z.data(), dz.data());
  const RiserPrimitives q = rhs.primitives(z.data());
  r.frame_shift = p.target_gas_velocity - q.u_g;  // Sec. 2.2.2: same shift for every phase
  r.u_gas = q.u_g + r.frame_shift;
  const double mass = rhs.primary_fraction(z.data());
  r.mass_conservation_error = std::abs(mass - 1.0);
  r.phi.resize(S);
  r.entrainment.resize(S);
  r.u.resize(S);
  r.theta.resize(S);
  r.e_eff.resize(S);
  r.total_entrainment = 0;
  for (int k = 0; k < S; ++k) {
    r.phi(k) = (k + 1.0) * std::max(z[static_cast<std::size_t>(k)], 0.0) / mass;
    r.u(k) = q.u(k) + r.frame_shift;
    r.theta(k) = q.theta(k);
    r.e_eff(k) = terms.e_eff(k, k);
    r.entrainment(k) = p.rho_s * p.eps_s * r.phi(k) * r.u(k);  // J_i = rho_s eps_s phi_i u_i (Sec. 3.2)
    r.total_entrainment += r.entrainment(k);
  }
  return r;
}

namespace {

/// The transient integration from the paper's initial state, resumable: advance_until() integrates
/// in chunks of check_interval until the residual is below a bound (or max_time), and keeps z, t,
/// dt and the counts, so that a warm start (auto) continues into the full transient with exactly
/// the steps one uninterrupted run takes.
struct TransientRun {
  const RiserRhs& rhs;
  State z;
  State dz;
  IntegrationStats total;
  double t = 0, dt = 0, residual = std::numeric_limits<double>::infinity(), max_momentum = 0;

  explicit TransientRun(const RiserRhs& r) : rhs(r), z(r.initial_state()), dz(z.size()), dt(r.params().initial_dt) {}

  /// Integrates until residual < tol or t = max_time; returns whether residual < tol.
  bool advance_until(double tol, ProgressSink* progress) {
    const RiserParams& p = rhs.params();
    const double p_scale = p.rho_s * p.eps_s * std::max(p.gravity, 1.0);
    while (t < p.max_time && total.steps + total.rejected < p.max_steps && !(residual < tol)) {
      const double t1 = std::min(t + p.check_interval, p.max_time);
      const IntegrationStats st = integrate_adaptive(rhs, p.stepper, p.abs_tol, p.rel_tol, z, t, t1, dt);
      total.steps += st.steps;
      total.rejected += st.rejected;
      total.rhs_evals += st.rhs_evals;
      total.jacobian_evals += st.jacobian_evals;
      t = t1;
      if (dt <= 0) dt = p.initial_dt;
      rhs(z.data(), dz.data(), t);
      residual = rhs.steady_residual(z.data(), dz.data());
      max_momentum = std::max(max_momentum, std::abs(rhs.total_momentum(z.data())) / (p_scale * t));
      // the larger of the residual's progress towards tol and the used share of the bounds
      const double by_residual = std::log10(1.0 + 1.0 / residual) / std::log10(1.0 + 1.0 / p.steady_tol);
      const double by_bound = std::max(t / p.max_time, static_cast<double>(total.steps + total.rejected) /
                                                           static_cast<double>(p.max_steps));
      report_progress(progress, std::min(1.0, std::max(by_residual, by_bound)),
                      "transient eps_s " + format_number(p.eps_s) + " t " + format_number(std::round(t * 100) / 100) + " s");
    }
    return residual < tol;
  }

  RiserResult finish() const {
    const RiserParams& p = rhs.params();
    if (!(residual < p.steady_tol)) {
      const long long steps = total.steps + total.rejected;
      if (steps >= p.max_steps && t < p.max_time)
        throw NumericalFailure("riser eps_s = " + format_number(p.eps_s) + ": no steady state after " +
                               std::to_string(steps) + " steps (continuum.max_steps " + std::to_string(p.max_steps) +
                               "), at t = " + format_number(t) + " s (residual " + format_number(residual) +
                               " >= continuum.steady_tol " + format_number(p.steady_tol) + "); raise continuum.max_steps");
      throw NumericalFailure("riser eps_s = " + format_number(p.eps_s) + ": no steady state by t = " +
                             format_number(p.max_time) + " s (residual " + format_number(residual) +
                             " >= continuum.steady_tol " + format_number(p.steady_tol) + "); raise continuum.max_time");
    }
    RiserResult r = outputs_from_state(rhs, z);
    r.steady = true;
    r.time_to_steady = t;
    r.stats = total;
    r.momentum_error = max_momentum;
    r.solver_used = "transient";
    return r;
  }
};

}  // namespace

RiserResult solve_transient(const RiserRhs& rhs, ProgressSink* progress) {
  TransientRun run(rhs);
  run.advance_until(rhs.params().steady_tol, progress);
  return run.finish();
}

// ---------------------------------------------------------------------------------------------
// Direct steady solve: pseudo-transient continuation (PTC) with SER, Newton in log variables.
// ---------------------------------------------------------------------------------------------

SteadySolver parse_steady_solver(const std::string& name, const std::string& what) {
  if (name == "steady") return SteadySolver::Steady;
  if (name == "transient") return SteadySolver::Transient;
  if (name == "auto") return SteadySolver::Auto;
  throw InvalidParameter(what + " = '" + name + "': must be one of steady, transient, auto");
}

const char* to_string(SteadySolver s) {
  switch (s) {
    case SteadySolver::Steady: return "steady";
    case SteadySolver::Transient: return "transient";
    case SteadySolver::Auto: return "auto";
  }
  throw InvalidParameter("SteadySolver: unknown enumerator");
}

void validate(const SteadyOptions& o) {
  require_in_range("SteadyOptions.residual_tol", o.residual_tol, Range::open(0.0, 1.0), "1/s");
  require_in_range("SteadyOptions.max_iterations", o.max_iterations, Range::closed(1, 100000));
  require_in_range("SteadyOptions.initial_pseudo_dt", o.initial_pseudo_dt, Range::open_closed(0.0, Range::inf), "s");
  require_in_range("SteadyOptions.stall_iterations", o.stall_iterations, Range::closed(1, 100000));
  require_in_range("SteadyOptions.jacobian_refresh_ratio", o.jacobian_refresh_ratio, Range::open_closed(0.0, Range::inf));
  require_in_range("SteadyOptions.jacobian_reuse", o.jacobian_reuse, Range::closed(1, 1000));
  require_in_range("SteadyOptions.max_residual_growth", o.max_residual_growth, Range::open_closed(1.0, Range::inf));
  require_in_range("SteadyOptions.max_log_step", o.max_log_step, Range::positive());
  require_in_range("SteadyOptions.empty_seed", o.empty_seed, Range::open_closed(0.0, 0.01));
  require_in_range("SteadyOptions.absorbing_theta_ratio", o.absorbing_theta_ratio, Range::open(0.0, 1.0));
  require_in_range("SteadyOptions.warm_start_residual", o.warm_start_residual, Range::open(0.0, 1.0), "1/s");
  for (std::size_t k = 0; k < o.initial_guess.size(); ++k)
    if (!std::isfinite(o.initial_guess[k]))
      throw InvalidParameter("SteadyOptions.initial_guess[" + std::to_string(k) + "] = " +
                             format_number(o.initial_guess[k]) + ": must be finite");
}

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The riser in the solver's variables x = (ln z_n,i, u_i [m/s], ln theta_i [ln(m^2/s^2)], u_g [m/s])
/// and the function whose root is the steady state:
///   G_n,i = d ln z_n,i/dt = f_n,i / z_n,i                               [1/s]
///   G_u,i = du_i/dt = (f_p,i - u_i i f_n,i) / phi_i                      [m/s^2]
///   G_T,i = d ln theta_i/dt = (f_E,i - theta_i i f_n,i) / (phi_i theta_i) [1/s]
///   G_g   = du_g/dt = f_g                                                [m/s^2]
/// (f = dz/dt of RiserRhs, phi_i = i z_n,i) with two rows replaced by the invariants of the
/// transient: row n,1 by C_mass = sum_i i z_n,i - 1 and row g by
/// C_mom = (rho_s eps_s sum_i phi_i u_i + rho_g eps_g u_g)/(rho_s eps_s + rho_g eps_g) [m/s] (= 0:
/// the transient starts from rest and conserves momentum, Eq. 20 + Eq. 28). Their rows of the
/// pseudo-time mass matrix M are 0 (algebraic), every other diagonal entry is 1.
class LogSystem {
 public:
  explicit LogSystem(const RiserRhs& rhs) : rhs_(rhs), S_(rhs.sizes()), N_(rhs.state_size()) {
    const RiserParams& p = rhs.params();
    w_s_ = p.rho_s * p.eps_s;
    w_g_ = p.rho_g * (1.0 - p.eps_s);
  }
  int size() const { return N_; }
  int mass_row() const { return 0; }
  int momentum_row() const { return 3 * S_; }
  bool algebraic(int row) const { return row == mass_row() || row == momentum_row(); }
  bool is_log(int k) const { return k < S_ || (k >= 2 * S_ && k < 3 * S_); }

  /// The scaled state of x. The n_i are normalised to sum_i i z_n,i = 1 here, so that every
  /// trial state conserves mass exactly (the closures reject eps_i > eps_s); the mass row of G
  /// then fixes the free scale of the ln z_n,i.
  std::vector<double> to_state(const VectorXd& x) const {
    std::vector<double> z(static_cast<std::size_t>(N_));
    double mass = 0;
    for (int k = 0; k < S_; ++k) mass += (k + 1.0) * std::exp(x(k));
    for (int k = 0; k < S_; ++k) {
      const double zn = std::exp(x(k)) / mass;
      z[static_cast<std::size_t>(k)] = zn;
      z[static_cast<std::size_t>(S_ + k)] = (k + 1.0) * zn * x(S_ + k);
      z[static_cast<std::size_t>(2 * S_ + k)] = (k + 1.0) * zn * std::exp(x(2 * S_ + k));
    }
    z[static_cast<std::size_t>(3 * S_)] = x(3 * S_);
    return z;
  }

  /// x of a scaled state; empty sizes (phi_i < 1e-14, as in the paper's initial state) get
  /// phi_i = seed and the mixture's u and theta (as RiserRhs::primitives regularises them), then
  /// all n_i are rescaled to sum_i i z_n,i = 1. Populated sizes keep their state.
  VectorXd from_state(const std::vector<double>& z, double seed) const {
    const RiserPrimitives q = rhs_.primitives(z.data());
    VectorXd x(N_);
    double mass = 0;
    std::vector<double> zn(static_cast<std::size_t>(S_));
    for (int k = 0; k < S_; ++k) {
      const double zk = z[static_cast<std::size_t>(k)];
      zn[static_cast<std::size_t>(k)] = (k + 1.0) * zk < 1e-14 ? seed / (k + 1.0) : zk;
      mass += (k + 1.0) * zn[static_cast<std::size_t>(k)];
    }
    for (int k = 0; k < S_; ++k) {
      x(k) = std::log(zn[static_cast<std::size_t>(k)] / mass);
      x(S_ + k) = q.u(k);
      x(2 * S_ + k) = std::log(q.theta(k));
    }
    x(3 * S_) = q.u_g;
    return x;
  }

  /// G(x) with the two invariant rows; f receives dz/dt, residual the RiserRhs steady residual.
  /// false if the right-hand side is not finite there (NumericalFailure) or exp overflowed.
  bool eval(const VectorXd& x, VectorXd& g, std::vector<double>& z, std::vector<double>& f, double& residual) const {
    ++evals;
    z = to_state(x);
    f.assign(z.size(), 0.0);
    for (double v : z)
      if (!std::isfinite(v)) return false;
    try {
      rhs_(z.data(), f.data(), 0.0);
    } catch (const NumericalFailure&) {
      return false;
    } catch (const InvalidParameter&) {  // a trial state outside a closure's range
      return false;
    }
    g.resize(N_);
    double mass = 0, mom = 0;
    for (int k = 0; k < S_; ++k) {
      const double zn = z[static_cast<std::size_t>(k)], phi = (k + 1.0) * zn, th = std::exp(x(2 * S_ + k));
      mass += (k + 1.0) * std::exp(x(k));  // before normalisation
      const double fn = f[static_cast<std::size_t>(k)];
      g(k) = fn / zn;
      g(S_ + k) = (f[static_cast<std::size_t>(S_ + k)] - x(S_ + k) * (k + 1.0) * fn) / phi;
      g(2 * S_ + k) = (f[static_cast<std::size_t>(2 * S_ + k)] - th * (k + 1.0) * fn) / (phi * th);
      mom += phi * x(S_ + k);
    }
    g(mass_row()) = mass - 1.0;
    g(momentum_row()) = (w_s_ * mom + w_g_ * x(3 * S_)) / (w_s_ + w_g_);
    residual = rhs_.steady_residual(z.data(), f.data());
    for (int k = 0; k < N_; ++k)
      if (!std::isfinite(g(k))) return false;
    return std::isfinite(residual);
  }

  /// Residual used for convergence and SER: the RiserRhs residual and the invariants' defects.
  static double combined(const VectorXd& g, double residual, int mass_row, int mom_row) {
    return std::max({residual, std::abs(g(mass_row)), std::abs(g(mom_row))});
  }

  /// Forward-difference Jacobian dG/dx, h_l = sqrt(eps) max(|x_l|, 1) (ln variables) or
  /// sqrt(eps) max(|x_l|, 0.1 m/s) (velocities). Throws NumericalFailure if G is not finite.
  MatrixXd jacobian(const VectorXd& x, const VectorXd& g0) const {
    ++jacobians;
    MatrixXd J(N_, N_);
    VectorXd xp = x, g1;
    std::vector<double> z, f;
    double res = 0;
    const double sq = std::sqrt(std::numeric_limits<double>::epsilon());
    for (int l = 0; l < N_; ++l) {
      const double h = sq * std::max(std::abs(x(l)), is_log(l) ? 1.0 : 0.1);
      xp(l) = x(l) + h;
      if (!eval(xp, g1, z, f, res)) throw NumericalFailure("Jacobian: right-hand side not finite");
      J.col(l) = (g1 - g0) / h;
      xp(l) = x(l);
    }
    return J;
  }

  /// Largest real part of the eigenvalues of the linearisation on the invariant manifold: the
  /// algebraic rows c = {mass, momentum} are eliminated with the variables {ln z_n,1, u_g} (index-1
  /// DAE; J_cc is invertible), A = J_dd - J_dc J_cc^-1 J_cd.  [Eigen EigenSolver]
  double max_growth_rate(const MatrixXd& J) const {
    std::vector<int> d, c{mass_row(), momentum_row()};
    for (int k = 0; k < N_; ++k)
      if (!algebraic(k)) d.push_back(k);
    const int nd = static_cast<int>(d.size());
    MatrixXd Jdd(nd, nd), Jdc(nd, 2), Jcd(2, nd), Jcc(2, 2);
    for (int a = 0; a < nd; ++a) {
      for (int b = 0; b < nd; ++b) Jdd(a, b) = J(d[static_cast<std::size_t>(a)], d[static_cast<std::size_t>(b)]);
      for (int b = 0; b < 2; ++b) {
        Jdc(a, b) = J(d[static_cast<std::size_t>(a)], c[static_cast<std::size_t>(b)]);
        Jcd(b, a) = J(c[static_cast<std::size_t>(b)], d[static_cast<std::size_t>(a)]);
      }
    }
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) Jcc(a, b) = J(c[static_cast<std::size_t>(a)], c[static_cast<std::size_t>(b)]);
    const MatrixXd A = Jdd - Jdc * Jcc.partialPivLu().solve(Jcd);
    const Eigen::EigenSolver<MatrixXd> es(A, false);
    if (es.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
    return es.eigenvalues().real().maxCoeff();
  }

  mutable long evals = 0;
  mutable long jacobians = 0;

 private:
  const RiserRhs& rhs_;
  int S_, N_;
  double w_s_ = 0, w_g_ = 0;
};

/// What one PTC-Newton attempt found.
struct DirectOutcome {
  bool converged = false;
  std::string reason;  ///< why not
  VectorXd x;
  MatrixXd J;          ///< Jacobian at x (converged: at the root)
  double residual = 0;
  int iterations = 0;
  long rejected = 0;
  double growth = std::numeric_limits<double>::quiet_NaN();
};

/// One attempt of PTC [KelleyKeyes1998]: (M/dt - J) dx = G(x), x += s dx with s limiting the change
/// of every ln variable to max_log_step, dt_{k+1} = dt_k R_k / R_{k+1} (SER), dt = inf: Newton.
/// A step whose G is not finite is retried with dt/4. Converged when R < residual_tol; then the
/// root is checked: T -> 0 absorbing state, linear stability.
DirectOutcome ptc_attempt(const LogSystem& sys, const RiserRhs& rhs, VectorXd x, const SteadyOptions& o) {
  DirectOutcome out;
  const int N = sys.size();
  const int mr = sys.mass_row(), pr = sys.momentum_row();
  VectorXd g, gn;
  std::vector<double> z, f;
  double res = 0;
  if (!sys.eval(x, g, z, f, res)) {
    out.reason = "right-hand side not finite at the initial guess";
    return out;
  }
  double R = LogSystem::combined(g, res, mr, pr);
  double dt = o.initial_pseudo_dt;
  const double dt_min = std::isfinite(dt) ? 1e-8 * dt : 1e-8;
  const int S = rhs.sizes();
  MatrixXd J;
  int age = 0, best_it = 0;
  double last_ratio = 1.0, best_R = std::numeric_limits<double>::infinity();
  try {
    while (true) {
      if (R < o.residual_tol && res < o.residual_tol) break;
      if (R < best_R) {
        best_R = R;
        best_it = out.iterations;
      }
      if (out.iterations >= o.max_iterations || out.iterations - best_it >= o.stall_iterations) {
        out.reason = out.iterations >= o.max_iterations
                         ? "no convergence in " + std::to_string(o.max_iterations) + " iterations (residual " + format_number(R) + ")"
                         : "stalled: no residual below " + format_number(best_R) + " in the last " +
                               std::to_string(o.stall_iterations) + " of " + std::to_string(out.iterations) +
                               " iterations (residual " + format_number(R) + ")";
        out.x = x;
        out.residual = R;
        return out;
      }
      ++out.iterations;
      // Jacobian reuse (chord steps): a fresh FD Jacobian after a rejected step, when the last
      // step reduced the residual by less than the factor jacobian_refresh_ratio, or every
      // jacobian_reuse iterations.
      if (J.size() == 0 || age >= o.jacobian_reuse || last_ratio > o.jacobian_refresh_ratio) {
        J = sys.jacobian(x, g);
        age = 0;
      }
      ++age;
      bool accepted = false;
      for (int tries = 0; tries < 60 && !accepted; ++tries) {
        MatrixXd A = -J;
        if (std::isfinite(dt))
          for (int k = 0; k < N; ++k)
            if (!sys.algebraic(k)) A(k, k) += 1.0 / dt;
        const Eigen::PartialPivLU<MatrixXd> lu(A);
        VectorXd dx = lu.solve(g);
        if (!dx.allFinite()) {
          dt = std::isfinite(dt) ? 0.25 * dt : 1.0;
          ++out.rejected;
          J = sys.jacobian(x, g);
          age = 1;
          continue;
        }
        // A step that changes some n_i or theta_i by more than a factor exp(max_log_step) means
        // the pseudo step is too long for the linearisation: shorten it (no new evaluations).
        double big = 0;
        for (int k = 0; k < N; ++k)
          if (sys.is_log(k)) big = std::max(big, std::abs(dx(k)));
        if (big > o.max_log_step) {
          const double shorter = std::isfinite(dt) ? dt * 0.5 * o.max_log_step / big : 1.0;
          if (o.shorten_long_steps && shorter >= dt_min) {
            dt = shorter;
            ++out.rejected;
            continue;
          }
          dx *= o.max_log_step / big;  // damped step along the PTC direction
        }
        const VectorXd xn = x + dx;
        double resn = 0;
        if (!sys.eval(xn, gn, z, f, resn)) {
          dt = std::isfinite(dt) ? 0.25 * dt : 1.0;
          ++out.rejected;
          if (dt < dt_min) throw NumericalFailure("pseudo time step underflow");
          if (age > 1) {
            J = sys.jacobian(x, g);
            age = 1;
          }
          continue;
        }
        const double Rn = LogSystem::combined(gn, resn, mr, pr);
        if (Rn > o.max_residual_growth * R) {  // shorter pseudo step, fresh Jacobian
          dt = std::isfinite(dt) ? 0.25 * dt : 1.0;
          ++out.rejected;
          if (dt < dt_min) throw NumericalFailure("pseudo time step underflow");
          if (age > 1) {
            J = sys.jacobian(x, g);
            age = 1;
          }
          continue;
        }
        last_ratio = Rn / std::max(R, 1e-300);
        // SER: the pseudo step grows as the residual falls; dt = inf stays Newton.
        if (std::isfinite(dt)) dt = std::min(std::max(dt * R / std::max(Rn, 1e-300), dt_min), 1e15);
        x = xn;
        g = gn;
        R = Rn;
        res = resn;
        accepted = true;
      }
      if (!accepted) throw NumericalFailure("no acceptable step");
    }
    out.x = x;
    out.residual = res;
    // The root's checks. theta_bar = sum_i phi_i theta_i.
    double th_bar = 0;
    for (int k = 0; k < S; ++k) th_bar += (k + 1.0) * std::exp(x(k) + x(2 * S + k));
    if (th_bar < o.absorbing_theta_ratio * rhs.params().initial_theta) {
      out.reason = "converged to the T -> 0 absorbing state (theta_bar = " + format_number(th_bar) + " m^2/s^2)";
      return out;
    }
    out.J = sys.jacobian(x, g);
    out.growth = sys.max_growth_rate(out.J);
    if (o.require_stable && !(out.growth < 0)) {
      out.reason = "converged to an unstable root (largest growth rate " + format_number(out.growth) + " 1/s)";
      return out;
    }
    out.converged = true;
  } catch (const NumericalFailure& e) {
    out.reason = e.what();
    out.x = x;
    out.residual = R;
  }
  return out;
}

RiserResult result_from_direct(const RiserRhs& rhs, const LogSystem& sys, const DirectOutcome& d) {
  const std::vector<double> z = sys.to_state(d.x);
  RiserResult r = outputs_from_state(rhs, z);
  const RiserParams& p = rhs.params();
  std::vector<double> f(z.size());
  rhs(z.data(), f.data(), 0.0);
  // Momentum created per second at the root, relative to the solids' weight (the transient's
  // momentum_error is the same rate averaged over the run).
  const double dp = p.rho_s * p.eps_s * std::accumulate(f.begin() + rhs.sizes(), f.begin() + 2 * rhs.sizes(), 0.0) +
                    p.rho_g * (1.0 - p.eps_s) * f[static_cast<std::size_t>(3 * rhs.sizes())];
  r.momentum_error = std::abs(dp) / (p.rho_s * p.eps_s * std::max(p.gravity, 1.0));
  r.steady = true;
  r.time_to_steady = std::numeric_limits<double>::quiet_NaN();
  r.solver_used = "steady";
  r.newton_iterations = d.iterations;
  r.max_growth_rate = d.growth;
  r.stats.steps = d.iterations;
  r.stats.rejected = d.rejected;
  r.stats.rhs_evals = sys.evals;
  r.stats.jacobian_evals = sys.jacobians;
  return r;
}

[[noreturn]] void direct_failed(const RiserRhs& rhs, const DirectOutcome& d) {
  throw NumericalFailure("riser eps_s = " + format_number(rhs.params().eps_s) + ": direct steady solve failed after " +
                         std::to_string(d.iterations) + " iterations: " + d.reason);
}

/// Cross-check of a direct result against the transient: the transient's state z_t has residual
/// R_t, so a same-root pair differs by dx ~ J^-1 G(x_t) (linearisation at the root); in ln
/// variables dx_i is the relative difference of phi_i. Same root when the measured differences
/// are within 2 x that prediction + 1e-9 (FD Jacobian error, second-order terms).
void cross_check(const RiserRhs& rhs, const SteadyOptions& o, RiserResult& r, const MatrixXd& J_root,
                 const VectorXd& x_root) {
  const RiserResult t = solve_transient(rhs);
  const LogSystem sys(rhs);
  const int S = rhs.sizes();
  const VectorXd xt = sys.from_state(t.state, o.empty_seed);
  VectorXd gt;
  std::vector<double> z, f;
  double res = 0;
  double predicted = std::numeric_limits<double>::infinity();
  if (sys.eval(xt, gt, z, f, res) && J_root.size() > 0) {
    const VectorXd dx = J_root.partialPivLu().solve(gt);
    predicted = 0;
    for (int k = 0; k < S; ++k) predicted = std::max(predicted, std::abs(dx(k)));
  }
  double worst = 0, worst_dev = 0;
  for (int k = 0; k < S; ++k) {
    worst = std::max(worst, std::abs(r.phi(k) - t.phi(k)) / t.phi(k));
    worst_dev = std::max(worst_dev, std::abs((xt(k) - x_root(k))));
  }
  r.cross_checked = true;
  r.transient_residual = t.steady_residual;
  r.cross_check_max_rel_diff_phi = worst;
  r.cross_check_rel_diff_total_entrainment = std::abs(r.total_entrainment - t.total_entrainment) / std::abs(t.total_entrainment);
  r.cross_check_predicted_rel_diff_phi = predicted;
  r.cross_check_same_root = worst_dev <= 2.0 * predicted + 1e-9;
  if (!r.cross_check_same_root) {
    // The transient defines the model's answer (the state reached from the paper's start).
    RiserResult out = t;
    out.cross_checked = true;
    out.transient_residual = t.steady_residual;
    out.cross_check_max_rel_diff_phi = worst;
    out.cross_check_rel_diff_total_entrainment = r.cross_check_rel_diff_total_entrainment;
    out.cross_check_predicted_rel_diff_phi = predicted;
    out.cross_check_same_root = false;
    out.newton_iterations = r.newton_iterations;
    out.fallback_reason = "direct solve (" + r.solver_used + ") found another root: max |dphi|/phi = " +
                          format_number(worst) + ", linearised prediction " + format_number(predicted);
    r = out;
  }
}

}  // namespace

RiserResult solve_direct(const RiserRhs& rhs, const SteadyOptions& opts) {
  validate(opts);
  const LogSystem sys(rhs);
  const std::vector<double> z0 = opts.initial_guess.empty() ? rhs.initial_state() : opts.initial_guess;
  if (static_cast<int>(z0.size()) != rhs.state_size())
    throw InvalidParameter("SteadyOptions.initial_guess has " + std::to_string(z0.size()) +
                           " entries: must be empty or 3 S + 1 = " + std::to_string(rhs.state_size()));
  const DirectOutcome d = ptc_attempt(sys, rhs, sys.from_state(z0, opts.empty_seed), opts);
  if (!d.converged) direct_failed(rhs, d);
  return result_from_direct(rhs, sys, d);
}

RiserResult solve_steady(const RiserRhs& rhs, const SteadyOptions& opts, ProgressSink* progress) {
  validate(opts);
  if (opts.solver == SteadySolver::Transient) return solve_transient(rhs, progress);  // nothing to cross-check
  const LogSystem sys(rhs);
  const std::vector<double> z0 = opts.initial_guess.empty() ? rhs.initial_state() : opts.initial_guess;
  if (static_cast<int>(z0.size()) != rhs.state_size())
    throw InvalidParameter("SteadyOptions.initial_guess has " + std::to_string(z0.size()) +
                           " entries: must be empty or 3 S + 1 = " + std::to_string(rhs.state_size()));
  DirectOutcome d = ptc_attempt(sys, rhs, sys.from_state(z0, opts.empty_seed), opts);
  RiserResult r;
  if (d.converged) {
    r = result_from_direct(rhs, sys, d);
  } else if (opts.solver == SteadySolver::Steady) {
    direct_failed(rhs, d);
  } else {
    // auto: the transient from the paper's start as a warm start, then PTC-Newton again ...
    const std::string first = d.reason;
    const int first_iterations = d.iterations;
    const long first_evals = sys.evals;
    TransientRun run(rhs);
    run.advance_until(opts.warm_start_residual, progress);
    SteadyOptions o2 = opts;
    const LogSystem sys2(rhs);
    d = ptc_attempt(sys2, rhs, sys2.from_state(run.z, opts.empty_seed), o2);
    if (d.converged) {
      r = result_from_direct(rhs, sys2, d);
      r.solver_used = "steady_after_warm_start";
      r.warm_start_time = run.t;
      r.newton_iterations += first_iterations;
      r.stats.rhs_evals += first_evals + run.total.rhs_evals;
      r.fallback_reason = first;
    } else {
      // ... and the full transient (the warm start continued) as the last resort.
      run.advance_until(rhs.params().steady_tol, progress);
      try {
        r = run.finish();
      } catch (const NumericalFailure& e) {
        throw NumericalFailure(std::string(e.what()) + " (solver auto: the direct solve failed: " + first +
                               "; after the transient warm start: " + d.reason + ")");
      }
      r.newton_iterations = first_iterations + d.iterations;
      r.stats.rhs_evals += first_evals + sys2.evals;
      r.fallback_reason = first + "; after the warm start: " + d.reason;
    }
  }
  if (opts.cross_check && r.solver_used != "transient") cross_check(rhs, opts, r, d.J, d.x);
  return r;
}

RiserResult solve_steady(const RiserRhs& rhs, ProgressSink* progress) { return solve_steady(rhs, SteadyOptions{}, progress); }

std::vector<RiserResult> solve_sweep(const RiserParams& params, const ContinuumInputs& inputs,
                                     const std::vector<double>& eps_values, ProgressSink* progress) {
  return solve_sweep(params, inputs, eps_values, SteadyOptions{}, progress);
}

std::vector<RiserResult> solve_sweep(const RiserParams& params, const ContinuumInputs& inputs,
                                     const std::vector<double>& eps_values, const SteadyOptions& opts,
                                     ProgressSink* progress) {
  validate(opts);
  // The runs are independent: one per thread where OpenMP is available (results in input order).
  const long n = static_cast<long>(eps_values.size());
  std::vector<RiserResult> out(eps_values.size());
  std::vector<std::exception_ptr> errors(eps_values.size());
  long done = 0;
#if defined(COHBENCH_HAVE_OPENMP)
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (long k = 0; k < n; ++k) {
    try {
      RiserParams p = params;
      p.eps_s = eps_values[static_cast<std::size_t>(k)];
      const RiserRhs rhs(p, inputs);
      // one run: its own progress (the transient's time); several: one tick per finished run
      out[static_cast<std::size_t>(k)] = solve_steady(rhs, opts, n == 1 ? progress : nullptr);
    } catch (...) {
      errors[static_cast<std::size_t>(k)] = std::current_exception();
    }
#if defined(COHBENCH_HAVE_OPENMP)
#pragma omp critical(cohbench_riser_progress)
#endif
    report_progress(progress, static_cast<double>(++done) / static_cast<double>(n), "riser sweep");
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);  // the first failing eps_s, with its own type
  return out;
}

}  // namespace cohbench::continuum
