// Reference generators "hertz-restitution" and "hertz-integrator-convergence": head-on impacts of
// two Table 1 primaries (64 um glass, E = 10 MPa, nu = 0.3) with the Hertz + delta^(1/4) damping
// law of src/contact/hertz.h (Table 2, corrected per ERRATA), integrated by
// contact::simulate_collision (src/contact/binary_collision.h) — the code V-CON-001..003 and
// `cohbench collide` run.
//
// Tolerances:
//   hertz-restitution: the adaptive (Dormand-Prince, event-located) reference at rel_tol 1e-12.
//     V-CON-002 measures its speed invariance (an exact property) to < 1e-8 at rel_tol 1e-11, so
//     the values carry errors ~1e-9; rel_tol 1e-7 (abs floor 1e-12 for e) admits any converged
//     integrator and rejects a wrong law (a misread damping prefactor moves e by > 1e-3).
//     t_c and delta_max are closed forms (Johnson 1985, round-off): rel_tol 1e-12.
//   hertz-integrator-convergence: fixed-step schemes with dt = t_c(v)/N from the first contact,
//     the bodies starting in touch (D_start = 0). A user's scheme with the same definition agrees
//     to round-off in e itself; the error column is |e_N - e_ref| whose reference is accurate to
//     ~1e-9 (above), so: rel_tol 1e-6 with abs floor 1e-9 on the error, 1e-9 on e_N.
//
// Regenerate: cohbench reference regenerate --only '^hertz-(restitution|integrator-convergence)$'
#include <cmath>
#include <string>
#include <vector>

#include "contact/binary_collision.h"
#include "core/validate.h"
#include "scene/scene.h"
#include "verify/reference.h"

using namespace cohbench;

namespace {
constexpr double kAdaptiveRelTol = 1e-12;  // simulate_collision's own tolerance
constexpr double kERelTol = 1e-7;          // see the file comment
constexpr double kClosedFormRelTol = 1e-12;

contact::ContactParams table1_contact() {
  return contact::contact_params(scene::Scene::embedded(scene::kShearScene));
}

std::string contact_text(const contact::ContactParams& p) {
  return "two equal primaries: R = " + format_number(p.primary.radius) + " m, m = " + format_number(p.primary.mass) +
         " kg, E = " + format_number(p.primary.youngs_modulus) + " Pa, nu = " + format_number(p.primary.poisson_ratio);
}
}  // namespace

COHBENCH_REFERENCE(hertz_restitution, "hertz-restitution",
                   "head-on Hertz impacts: restitution, contact time, max overlap over impact speed; undamped and "
                   "damped (e_int 0.5, 0.97), clipped and literal (Table 2)") {
  const auto base = table1_contact();
  Table t;
  t.set_meta("description",
             "head-on impact of two Table 1 primaries, relative normal speed v, no cohesion; F_n = (4/3) E_eff sqrt(R_eff) "
             "delta^1.5 + eta(delta) d(delta)/dt (Kellogg2023 Table 2, corrected per ERRATA); damping 'clipped' = "
             "max(0, F_n), 'tensile' = literal sum; restitution = outgoing/incoming relative speed; contact_time = "
             "duration of delta > 0; integrated adaptively (Dormand-Prince 5(4), events located) at rel_tol " +
                 format_number(kAdaptiveRelTol));
  t.set_meta("inputs", contact_text(base));
  t.add_column("e_int", "-");
  t.add_column("damping", "-");
  t.add_column("v_m_s", "m/s");
  t.add_column("restitution", "-", kERelTol, 1e-12);
  t.add_column("contact_time_s", "s", kERelTol, 0.0);
  t.add_column("max_overlap_m", "m", kERelTol, 0.0);
  t.add_column("hertz_contact_time_s", "s", kClosedFormRelTol, 0.0);
  t.add_column("hertz_max_overlap_m", "m", kClosedFormRelTol, 0.0);
  const std::vector<double> speeds = {1e-4, 1e-3, 1e-2, 0.1, 1.0};
  for (double e : {1.0, 0.97, 0.5}) {
    for (auto mode : {contact::DampingForce::Clipped, contact::DampingForce::Tensile}) {
      if (e == 1.0 && mode == contact::DampingForce::Tensile) continue;  // no damping: the modes coincide
      contact::ContactParams cp = base;
      cp.restitution = e;
      cp.mode = mode;
      for (double v : speeds) {
        contact::CollisionSetup s;
        s.pair = contact::primary_pair(cp);
        s.impact_speed = v;
        s.rel_tol = kAdaptiveRelTol;
        const auto res = contact::simulate_collision(s);
        t.add_text_row({format_number(e), e == 1.0 ? "none" : contact::damping_force_name(mode), format_number(v),
                        format_number(res.restitution), format_number(res.contact_time), format_number(res.max_overlap),
                        format_number(contact::hertz_contact_time(s.pair, v)),
                        format_number(contact::hertz_max_overlap(s.pair, v))});
      }
      report_progress(progress, e == 1.0 ? 0.2 : (e == 0.97 ? 0.6 : 1.0), "hertz restitution");
    }
  }
  return t;
}

COHBENCH_REFERENCE(hertz_integrator_convergence, "hertz-integrator-convergence",
                   "restitution and contact-time error vs steps per t_c for forward Euler, semi-implicit Euler, velocity "
                   "Verlet (undamped and damped e_int = 0.97)") {
  const auto base = table1_contact();
  constexpr double kV = 0.01;  // m/s; the problem is scale invariant (docs/theory-contact.md)
  Table t;
  t.set_meta("description",
             "fixed-step integration of one head-on Hertz impact (Table 2, clipped damping) at v = " + format_number(kV) +
                 " m/s with dt = t_c/N, t_c = 2.9432 delta_max/v the undamped Hertz contact time (Johnson 1985); "
                 "bodies start in touch (D = 0) with relative speed v; errors against the adaptive reference at rel_tol "
                 "1e-12 (V-CON-003). Schemes: forward Euler (x, v from the old force), semi-implicit Euler (v first, "
                 "then x with the new v), velocity Verlet with one velocity corrector for the damping");
  t.set_meta("inputs", contact_text(base));
  t.add_column("e_int", "-");
  t.add_column("integrator", "-");
  t.add_column("steps_per_tc", "-");
  t.add_column("dt_s", "s", kClosedFormRelTol, 0.0);
  t.add_column("restitution", "-", 1e-9, 0.0);
  t.add_column("restitution_error", "-", 1e-6, 1e-9);
  t.add_column("contact_time_rel_error", "-", 1e-6, 1e-9);
  for (double e : {1.0, 0.97}) {
    contact::ContactParams cp = base;
    cp.restitution = e;
    contact::CollisionSetup s;
    s.pair = contact::primary_pair(cp);
    s.impact_speed = kV;
    s.rel_tol = kAdaptiveRelTol;
    const auto ref = contact::simulate_collision(s);
    for (auto in : {contact::Integrator::ForwardEuler, contact::Integrator::SemiImplicitEuler,
                    contact::Integrator::VelocityVerlet}) {
      for (int l = 0; l < 6; ++l) {
        s.integrator = in;
        s.steps_per_tc = 25 << l;
        const auto res = contact::simulate_collision(s);
        t.add_text_row({format_number(e), contact::integrator_name(in), std::to_string(s.steps_per_tc),
                        format_number(res.dt), format_number(res.restitution),
                        format_number(std::abs(res.restitution - ref.restitution)),
                        format_number(std::abs(res.contact_time / ref.contact_time - 1.0))});
      }
    }
  }
  return t;
}
