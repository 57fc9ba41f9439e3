// Head-on binary collision — see binary_collision.h for the model card.
#include "contact/binary_collision.h"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::contact {

namespace {

using State = std::array<double, 2>;  // {δ [m], δ' [m/s]}

/// Regions inside which the right-hand side is smooth (adaptive integrator).
enum class Region { Free, Bridge, Plateau, Contact, ClippedContact };

constexpr int kBisections = 200;           ///< event bisection cap (stops at double resolution)
constexpr double kInitialStepFraction = 1e-4;  ///< adaptive first step, fraction of t_c
constexpr double kMaxStepFraction = 0.02;      ///< adaptive max step, fraction of t_c

struct Forces {
  const HertzPair& pair;
  const cohesion::CapillaryForceTable* coh;  // null: none
  double d_range;                           // D_r or 0

  /// δ'' for the true (unpinned) law.  m δ'' = −F_cont + F_coh.  [Eq. (1)]
  double accel(double x, double u) const {
    const double fc = pair.normal_force(x, u);
    const double fh = coh ? coh->force(-x) : 0.0;
    return (fh - fc) / pair.m_eff;
  }
  Region region(double x, double u) const {
    if (x > 0) {
      if (pair.mode == DampingForce::Clipped && pair.k_hertz * x * std::sqrt(x) + pair.damping_force(x, u) < 0)
        return Region::ClippedContact;
      return Region::Contact;
    }
    if (!coh) return Region::Free;
    const double d = -x;
    if (d > d_range) return Region::Free;
    if (d > coh->min_separation()) return Region::Bridge;
    return Region::Plateau;
  }
  /// δ'' with the formula of region r, extended smoothly a little past the region's ends.
  double accel_pinned(Region r, double x, double u) const {
    double fc = 0, fh = 0;
    switch (r) {
      case Region::Free: break;
      case Region::Bridge: fh = coh->eval_inside(std::clamp(-x, coh->min_separation(), d_range)); break;
      case Region::Plateau: fh = coh->plateau_force(); break;
      case Region::Contact:
      case Region::ClippedContact: {
        fh = coh ? coh->plateau_force() : 0.0;
        if (r == Region::Contact) {
          const double xp = std::max(x, 0.0);  // overshoot past δ = 0 inside a step: spring off
          fc = pair.k_hertz * xp * std::sqrt(xp) + pair.damping_coefficient(xp) * u;
        }
        break;
      }
    }
    return (fh - fc) / pair.m_eff;
  }
};

CollisionResult run_fixed(const CollisionSetup& s, const Forces& f, CollisionResult r) {
  const double dt = r.hertz_contact_time / s.steps_per_tc;
  r.dt = dt;
  const double v = s.impact_speed;
  const long max_steps = static_cast<long>(kMaxContactTimes * s.steps_per_tc) + 10;
  double x = -f.d_range, u = v, t = 0;
  bool separating = false, contact_started = false, contact_ended = false;
  double t_on = 0;
  for (long n = 0; n < max_steps; ++n) {
    const double x0 = x;
    switch (s.integrator) {
      case Integrator::ForwardEuler: {
        const double a = f.accel(x, u);
        x += dt * u;
        u += dt * a;
        r.force_evaluations += 1;
        break;
      }
      case Integrator::SemiImplicitEuler: {
        u += dt * f.accel(x, u);
        x += dt * u;
        r.force_evaluations += 1;
        break;
      }
      case Integrator::VelocityVerlet: {
        // kick-drift-kick; the closing kick uses a corrected velocity so that the velocity-
        // dependent damping force is evaluated at O(dt^2) accuracy.
        const double uh = u + 0.5 * dt * f.accel(x, u);
        x += dt * uh;
        const double up = uh + 0.5 * dt * f.accel(x, uh);
        u = uh + 0.5 * dt * f.accel(x, up);
        r.force_evaluations += 3;
        break;
      }
      default:
        throw InvalidParameter("run_fixed: not a fixed-step integrator");
    }
    t += dt;
    r.steps = n + 1;
    r.max_overlap = std::max(r.max_overlap, x);
    if (!contact_started && x > 0) {
      contact_started = true;
      t_on = t - dt * x / (x - x0);  // linear interpolation of the crossing
    } else if (contact_started && !contact_ended && x <= 0 && x0 > 0) {
      contact_ended = true;
      r.contact_time = (t - dt * x / (x - x0)) - t_on;
    }
    if (u < 0) separating = true;
    if (separating && u > 0) { r.stuck = true; break; }
    if (separating && -x > f.d_range) {
      r.outgoing_speed = -u;
      break;
    }
  }
  if (r.outgoing_speed == 0) r.stuck = true;
  r.duration = t;
  r.restitution = r.stuck ? 0.0 : r.outgoing_speed / v;
  return r;
}

CollisionResult run_adaptive(const CollisionSetup& s, const Forces& f, CollisionResult r) {
  namespace odeint = boost::numeric::odeint;
  const double v = s.impact_speed;
  const double tc = r.hertz_contact_time;
  const double abs_tol = s.rel_tol * std::max(r.max_overlap, 1e-30);  // scale: the Hertz δ_max
  auto stepper = odeint::make_dense_output(abs_tol, s.rel_tol, kMaxStepFraction * tc,
                                           odeint::runge_kutta_dopri5<State>());
  State st{-f.d_range, v};
  double t = 0;
  Region reg = f.region(st[0], st[1]);
  if (reg == Region::Free && f.coh) reg = Region::Bridge;  // start on the range edge, inside it
  auto sys = [&](const State& y, State& dy, double) {
    dy[0] = y[1];
    dy[1] = f.accel_pinned(reg, y[0], y[1]);
    ++r.force_evaluations;
  };
  stepper.initialize(st, t, kInitialStepFraction * tc);
  r.max_overlap = 0;
  bool separating = false;
  double t_on = -1;
  const double t_max = kMaxContactTimes * tc;
  while (true) {
    const auto [t0, t1] = stepper.do_step(sys);
    ++r.steps;
    State y1 = stepper.current_state();
    const Region r1 = f.region(y1[0], y1[1]);
    double t_event = t1;
    State y_event = y1;
    bool event = false;
    // Event: a region change inside (t0, t1]; find the first one by bisection on the dense output.
    if (r1 != reg) {
      double lo = t0, hi = t1;
      State ym;
      for (int i = 0; i < kBisections && hi - lo > 0; ++i) {
        const double tm = 0.5 * (lo + hi);
        if (tm <= lo || tm >= hi) break;
        stepper.calc_state(tm, ym);
        if (f.region(ym[0], ym[1]) == reg) lo = tm; else hi = tm;
      }
      t_event = hi;
      stepper.calc_state(hi, y_event);
      event = true;
    }
    // Turning point δ' = 0 inside the step (maximum overlap or turn-back).
    State y0s;
    stepper.calc_state(t0, y0s);
    if (y0s[1] > 0 && y_event[1] <= 0) {
      double lo = t0, hi = t_event;
      State ym;
      for (int i = 0; i < kBisections; ++i) {
        const double tm = 0.5 * (lo + hi);
        if (tm <= lo || tm >= hi) break;
        stepper.calc_state(tm, ym);
        if (ym[1] > 0) lo = tm; else hi = tm;
      }
      stepper.calc_state(lo, ym);
      r.max_overlap = std::max(r.max_overlap, ym[0]);
    }
    r.max_overlap = std::max(r.max_overlap, y_event[0]);
    if (y_event[1] < 0) separating = true;
    if (separating && y_event[1] > 0) { r.stuck = true; t = t_event; break; }
    if (event) {
      Region next = f.region(y_event[0], y_event[1]);
      if (next == reg) next = r1;  // rounding put the event state on the old side
      const bool was_contact = reg == Region::Contact || reg == Region::ClippedContact;
      const bool is_contact = next == Region::Contact || next == Region::ClippedContact;
      if (!was_contact && is_contact && t_on < 0) t_on = t_event;
      if (was_contact && !is_contact && r.contact_time == 0 && t_on >= 0) r.contact_time = t_event - t_on;
      reg = next;
      t = t_event;
      st = y_event;
      if (reg == Region::Free && separating) break;
      stepper.initialize(st, t, std::max(stepper.current_time_step(), 1e-12 * tc));
    } else {
      t = t1;
      st = y1;
    }
    if (t > t_max) { r.stuck = true; break; }
  }
  r.duration = t;
  if (!r.stuck) {
    r.outgoing_speed = -st[1];
    r.restitution = r.outgoing_speed / v;
  }
  r.dt = r.steps > 0 ? t / static_cast<double>(r.steps) : 0.0;
  return r;
}

}  // namespace

Integrator parse_integrator(std::string_view name) {
  if (name == "forward-euler") return Integrator::ForwardEuler;
  if (name == "semi-implicit-euler") return Integrator::SemiImplicitEuler;
  if (name == "velocity-verlet") return Integrator::VelocityVerlet;
  if (name == "adaptive") return Integrator::Adaptive;
  throw InvalidParameter("--integrator = " + std::string(name) +
                         ": must be one of forward-euler, semi-implicit-euler, velocity-verlet, adaptive");
}

const char* integrator_name(Integrator i) {
  switch (i) {
    case Integrator::ForwardEuler: return "forward-euler";
    case Integrator::SemiImplicitEuler: return "semi-implicit-euler";
    case Integrator::VelocityVerlet: return "velocity-verlet";
    case Integrator::Adaptive: return "adaptive";
    default: throw InvalidParameter("Integrator: unknown enum value");
  }
}

void validate(const CollisionSetup& s) {
  require_in_range("impact_speed", s.impact_speed, Range::positive(), "m/s");
  require_in_range("steps_per_tc", s.steps_per_tc, Range::at_least(4), "-");
  require_in_range("rel_tol", s.rel_tol, Range::closed(1e-14, 1e-2), "-");
  require(s.pair.m_eff > 0 && s.pair.k_hertz > 0, "pair", "m_eff/k_hertz", "must be built by make_hertz_pair");
}

CollisionResult simulate_collision(const CollisionSetup& s) {
  validate(s);
  const cohesion::CapillaryForceTable* coh = (s.cohesion && s.cohesion->enabled()) ? s.cohesion : nullptr;
  const Forces f{s.pair, coh, coh ? coh->rupture_distance() : 0.0};
  CollisionResult r;
  r.hertz_contact_time = hertz_contact_time(s.pair, s.impact_speed);
  r.energy_in = 0.5 * s.pair.m_eff * s.impact_speed * s.impact_speed;
  if (s.integrator == Integrator::Adaptive) {
    r.max_overlap = hertz_max_overlap(s.pair, s.impact_speed);  // scale for the absolute tolerance
    r = run_adaptive(s, f, r);
  } else {
    r = run_fixed(s, f, r);
  }
  r.energy_out = 0.5 * s.pair.m_eff * r.outgoing_speed * r.outgoing_speed;
  if (!std::isfinite(r.restitution) || !std::isfinite(r.max_overlap))
    throw NumericalFailure("simulate_collision: non-finite result at v = " + format_number(s.impact_speed) +
                           " m/s with " + integrator_name(s.integrator));
  return r;
}

CriticalVelocity find_critical_velocity(const CollisionSetup& s, double rel_tol) {
  CriticalVelocity c;
  auto stuck_at = [&](double v) {
    CollisionSetup t = s;
    t.impact_speed = v;
    ++c.simulations;
    return simulate_collision(t).stuck;
  };
  double v = s.impact_speed > 0 ? s.impact_speed : 1e-3;
  constexpr double kVMin = 1e-9, kVMax = 1e3;
  double lo = 0, hi = 0;
  if (stuck_at(v)) {
    lo = v;
    hi = 2 * v;
    while (stuck_at(hi)) {
      lo = hi;
      hi *= 2;
      if (hi > kVMax) throw NumericalFailure("find_critical_velocity: stuck up to " + format_number(kVMax) + " m/s");
    }
  } else {
    hi = v;
    lo = 0.5 * v;
    while (!stuck_at(lo)) {
      hi = lo;
      lo *= 0.5;
      if (lo < kVMin)
        throw NumericalFailure("find_critical_velocity: rebound down to " + format_number(kVMin) +
                               " m/s (no sticking: is cohesion on?)");
    }
  }
  while (hi - lo > rel_tol * hi) {
    const double m = 0.5 * (lo + hi);
    if (stuck_at(m)) lo = m; else hi = m;
  }
  c.stuck_below = lo;
  c.rebound_above = hi;
  c.critical_velocity = 0.5 * (lo + hi);
  return c;
}

double square_well_depth(double m_eff, double v_crit, double e_int) {
  require_in_range("e_int", e_int, Range::open(0.0, 1.0), "-");
  return 2.0 * m_eff * v_crit * v_crit * e_int * e_int / (1.0 - e_int * e_int);  // Eq. (25)
}

double square_well_restitution(double v, double m_eff, double d_well, double v_crit, double e_int) {
  if (!(v > v_crit)) return 0.0;  // Eq. (24): H(x) = 0 for x <= 0
  const double e2 = e_int * e_int;
  const double arg = e2 + (e2 - 1.0) * d_well / (2.0 * m_eff * v * v);  // Eq. (23)
  return std::sqrt(std::max(0.0, arg));  // rounding can make arg -0 just above v_c
}

}  // namespace cohbench::contact
