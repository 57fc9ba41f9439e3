// V-CON-003 — order of accuracy of the fixed-step collision integrators, dt = t_c/N, N doubled
// over >= 5 levels, against the adaptive reference.
//
// Run: cohbench verify --filter V-CON-003
// Expected (measured, see README): forward Euler order 1 with e > 1 (energy gain); semi-implicit
// Euler and velocity Verlet: contact time order 2, undamped restitution order 3.5 (time-
// reversible schemes; limited by the delta^{3/2} onset), damped restitution order ~1.25 (limited
// by the delta^{1/4} onset of the damping force).
#include <cmath>
#include <string>
#include <vector>

#include "contact/binary_collision.h"
#include "core/table.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kOrderTolSmooth = 0.15;   // least-squares slope over 5+ levels of a clean power law
constexpr double kOrderTolOnset = 0.3;     // onset-limited orders wobble with the step phase at contact
constexpr double kImpactSpeed = 0.01;      // m/s (any speed: the problem is scale invariant)

/// Least-squares slope of log(err) against log(1/N) (the observed order).
double fitted_order(const std::vector<double>& n, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = -std::log(n[i]), y = std::log(err[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_CON_003, "V-CON-003", "collision integrators: observed order over >= 5 refinements") {
  CaseResult r;
  const contact::ContactParams base = contact::contact_params(scene::Scene::embedded(scene::kShearScene));
  const int levels = ctx.depth == Depth::Quick ? 5 : 7;
  Table t;
  t.add_column("damped", "-");
  t.add_column("integrator", "-");
  t.add_column("level", "-");
  t.add_column("steps_per_tc", "-");
  t.add_column("h_s", "s");
  t.add_column("restitution_error", "-");
  t.add_column("contact_time_rel_error", "-");
  t.add_column("observed_order", "-");
  for (int damped = 0; damped < 2; ++damped) {
    contact::ContactParams cp = base;
    cp.restitution = damped ? base.restitution : 1.0;
    contact::CollisionSetup s;
    s.pair = contact::primary_pair(cp);
    s.impact_speed = kImpactSpeed;
    s.rel_tol = 1e-12;
    const auto ref = contact::simulate_collision(s);
    for (auto in : {contact::Integrator::ForwardEuler, contact::Integrator::SemiImplicitEuler,
                    contact::Integrator::VelocityVerlet}) {
      std::vector<double> ns, es, ts;
      bool gains = true;
      for (int l = 0; l < levels; ++l) {
        s.integrator = in;
        s.steps_per_tc = 25 << l;
        const auto res = contact::simulate_collision(s);
        ns.push_back(s.steps_per_tc);
        es.push_back(std::abs(res.restitution - ref.restitution));
        ts.push_back(std::abs(res.contact_time / ref.contact_time - 1));
        gains = gains && res.restitution > ref.restitution;
        const double ord = l > 0 ? std::log2(es[l - 1] / es[l]) : std::nan("");
        t.add_text_row({damped ? "1" : "0", contact::integrator_name(in), std::to_string(l), std::to_string(s.steps_per_tc),
                        format_number(res.dt), format_number(es.back()), format_number(ts.back()), format_number(ord)});
      }
      const std::string tag = std::string(damped ? "damped " : "undamped ") + contact::integrator_name(in);
      const double p_e = fitted_order(ns, es), p_t = fitted_order(ns, ts);
      if (in == contact::Integrator::ForwardEuler) {
        r.add(check_order(tag + ": restitution order", p_e, 1.0, kOrderTolSmooth, "explicit Euler is first order"));
        r.add(check_true(tag + ": restitution too high at every dt (energy gain)", gains, "forward Euler pumps energy into a spring"));
      } else {
        if (damped)
          r.add(check_ge(tag + ": contact-time order", p_t, 1.0 - kOrderTolSmooth,
                         "onset-limited (delta^{1/4} damping) and, for SIE, first-order velocity lag in the damping"));
        else
          r.add(check_order(tag + ": contact-time order", p_t, 2.0, kOrderTolOnset, "second-order scheme; onset phase wobble"));
        if (damped)
          r.add(check_order(tag + ": restitution order", p_e, 1.25, kOrderTolOnset,
                            "limited by the delta^{1/4} onset of the damping force: error ~ dt^{1+1/4}"));
        else
          r.add(check_order(tag + ": restitution order", p_e, 3.5, kOrderTolOnset,
                            "time-reversible scheme; limited by the delta^{3/2} onset"));
      }
      r.notes.push_back(tag + ": fitted restitution order " + format_number(p_e) + ", contact-time order " + format_number(p_t));
    }
  }
  t.stamp_provenance("cohbench verify --filter V-CON-003");
  t.write(ctx.out_dir / "V-CON-003.csv");
  r.csv_files.push_back(ctx.out_dir / "V-CON-003.csv");
  return r;
}
