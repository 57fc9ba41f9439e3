// cohbench continuum — Odeint drivers and the steady-state solver; see riser_solver.h.
#include "continuum/riser_solver.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>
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

RiserResult solve_steady(const RiserRhs& rhs, ProgressSink* progress) {
  const RiserParams& p = rhs.params();
  State z = rhs.initial_state();
  State dz(z.size());
  IntegrationStats total;
  double t = 0, dt = p.initial_dt, residual = std::numeric_limits<double>::infinity();
  const double p_scale = p.rho_s * p.eps_s * std::max(p.gravity, 1.0);
  double max_momentum = 0;
  while (t < p.max_time) {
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
    report_progress(progress, std::min(1.0, std::log10(1.0 + 1.0 / residual) / std::log10(1.0 + 1.0 / p.steady_tol)),
                    "riser eps_s = " + format_number(p.eps_s));
    if (residual < p.steady_tol) break;
  }
  if (!(residual < p.steady_tol))
    throw NumericalFailure("riser eps_s = " + format_number(p.eps_s) + ": no steady state by t = " +
                           format_number(p.max_time) + " s (residual " + format_number(residual) + " >= continuum.steady_tol " +
                           format_number(p.steady_tol) + "); raise continuum.max_time");
  RiserResult r = outputs_from_state(rhs, z);
  r.steady = true;
  r.time_to_steady = t;
  r.stats = total;
  r.momentum_error = max_momentum;
  return r;
}

std::vector<RiserResult> solve_sweep(const RiserParams& params, const ContinuumInputs& inputs,
                                     const std::vector<double>& eps_values, ProgressSink* progress) {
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
      out[static_cast<std::size_t>(k)] = solve_steady(rhs, nullptr);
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
