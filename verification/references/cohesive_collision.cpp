// Reference generators "cohesive-collision-restitution" and "cohesive-critical-velocity": head-on
// collisions with Hertz + damping (Table 2, corrected) and the exact capillary bridge (Eqs. 2-7,
// cohesion.surrogate = exact), integrated by contact::simulate_collision /
// contact::find_critical_velocity (adaptive, event-located) — the code V-CON-004 and
// `cohbench collide --find-vcrit` run.
//
// Unlike pairs (documented choice, docs/check-your-implementation.md): an agglomerate of k
// primaries is modelled as ONE equivalent sphere of the same volume and mass,
//   R_k = R_1 k^(1/3),  m_k = k m_1,  same E, nu and e_int,
// and the capillary force between two bodies is the single asperity bridge of Eqs. (2)-(7)
// (independent of the body radii in the asperity reading R_o = r_s, ERRATA). This is the
// simplest pairwise model of a singlet-doublet (or any i-j) impact; it is NOT the DEM's
// multi-contact agglomerate collision (whose v_crit the extraction measures).
//
// Tolerances: the adaptive integration runs at rel_tol 1e-12 and v_crit is bisected to a
// relative bracket of 1e-9. Measured (cohbench collide --set cohesion.surrogate=exact): v_crit
// from --find-vcrit at rel_tol 1e-10, 1e-11 and 1e-12 agrees to 4e-10 (also with another first
// guess), so v_crit carries rel_tol 1e-5 (V-CON-004's convergence tolerance). e_eff is most
// sensitive just above v_crit (d ln e/d ln v ~ 1/(2 (v/v_c - 1)) = 500 at 1.001 v_c): there
// rel_tol 1e-10 / 1e-11 / 1e-12 spread by 8e-7 relative, so e_eff carries rel_tol 1e-5 (10x) with
// an abs floor of 1e-8.
//
// Regenerate: cohbench reference regenerate --only '^cohesive-(collision-restitution|critical-velocity)$'
#include <cmath>
#include <memory>
#include <string>

#include "cohesion/capillary_surrogates.h"
#include "contact/binary_collision.h"
#include "core/validate.h"
#include "scene/scene.h"
#include "verify/reference.h"

using namespace cohbench;

namespace {
constexpr double kAdaptiveRelTol = 1e-12;
constexpr double kBisectRelTol = 1e-9;
constexpr double kVcritRelTol = 1e-5;  // see the file comment
constexpr double kEeffRelTol = 1e-5;
constexpr double kEeffAbsTol = 1e-8;

struct Setup {
  scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
  contact::ContactParams cp;
  cohesion::CapillaryForceTable table;
  Setup() {
    sc.set("cohesion.surrogate", std::string("exact"), "reference generator");
    cp = contact::contact_params(sc);
    table = cohesion::CapillaryForceTable::from_scene(sc);
  }
  /// The equivalent sphere of a k-primary agglomerate (see the file comment).
  contact::Body body(int k) const {
    contact::Body b = cp.primary;
    b.radius = cp.primary.radius * std::cbrt(static_cast<double>(k));
    b.mass = cp.primary.mass * k;
    return b;
  }
  contact::CollisionSetup collision(int i, int j) const {
    contact::CollisionSetup s;
    s.pair = contact::make_hertz_pair(body(i), body(j), cp.restitution, cp.mode);
    s.cohesion = &table;
    s.rel_tol = kAdaptiveRelTol;
    s.impact_speed = 3e-3;
    return s;
  }
  std::string text() const {
    return "primary R_1 = " + format_number(cp.primary.radius) + " m, m_1 = " + format_number(cp.primary.mass) +
           " kg, E = " + format_number(cp.primary.youngs_modulus) + " Pa, nu = " + format_number(cp.primary.poisson_ratio) +
           ", e_int = " + format_number(cp.restitution) + ", damping " + contact::damping_force_name(cp.mode) +
           "; capillary bridge exact (Eqs. 2-7) at Table 1 (RH " + format_number(sc.real("cohesion.relative_humidity")) +
           "), D_r = " + format_number(table.rupture_distance()) + " m; bodies start at D = D_r";
  }
};
}  // namespace

COHBENCH_REFERENCE(cohesive_collision_restitution, "cohesive-collision-restitution",
                   "head-on collisions with capillary cohesion (singlet-singlet, singlet-doublet, doublet-doublet, "
                   "singlet-5): e_eff(v) from 0.5 to 100 v_crit, with the square-well closure Eq. 23 for comparison") {
  const Setup su;
  Table t;
  t.set_meta("description",
             "effective restitution (outgoing/incoming relative speed; 0 = stuck) of a head-on collision between "
             "equivalent spheres of sizes i and j (R_k = R_1 k^(1/3), m_k = k m_1) with Hertz + damping (Table 2, "
             "corrected) and one capillary bridge (Eqs. 2-7) at impact speed v; v_crit of the pair from the same "
             "simulation (bisected to " + format_number(kBisectRelTol) + "), e0 the pair's restitution without cohesion, "
             "e_eq23 the square-well closure (Eqs. 23, 25) at that v_crit");
  t.set_meta("inputs", su.text());
  t.add_column("i", "-");
  t.add_column("j", "-");
  t.add_column("v_over_v_crit", "-");
  t.add_column("v_m_s", "m/s");  // an input: run at this speed
  t.add_column("v_crit_m_s", "m/s", kVcritRelTol, 0.0);
  t.add_column("e_eff", "-", kEeffRelTol, kEeffAbsTol);
  t.add_column("stuck", "-");
  t.add_column("e0", "-", kEeffRelTol, 0.0);
  t.add_column("e_eq23", "-", kEeffRelTol, kEeffAbsTol);
  const double ratios[] = {0.5, 0.9, 0.99, 1.001, 1.003, 1.01, 1.03, 1.1, 1.3, 1.6, 2.0, 3.0, 5.0, 10.0, 30.0, 100.0};
  const int pairs[][2] = {{1, 1}, {1, 2}, {2, 2}, {1, 5}};
  int done = 0;
  for (const auto& ij : pairs) {
    contact::CollisionSetup s = su.collision(ij[0], ij[1]);
    const double vc = contact::find_critical_velocity(s, kBisectRelTol).critical_velocity;
    contact::CollisionSetup s0 = s;
    s0.cohesion = nullptr;
    const double e0 = contact::simulate_collision(s0).restitution;
    const double dw = contact::square_well_depth(s.pair.m_eff, vc, su.cp.restitution);
    for (double ratio : ratios) {
      s.impact_speed = ratio * vc;
      const auto res = contact::simulate_collision(s);
      const double e23 = contact::square_well_restitution(s.impact_speed, s.pair.m_eff, dw, vc, su.cp.restitution);
      t.add_text_row({std::to_string(ij[0]), std::to_string(ij[1]), format_number(ratio), format_number(s.impact_speed),
                      format_number(vc), format_number(res.restitution), res.stuck ? "1" : "0", format_number(e0),
                      format_number(e23)});
    }
    report_progress(progress, ++done / 4.0, "cohesive e_eff(v)");
  }
  return t;
}

COHBENCH_REFERENCE(cohesive_critical_velocity, "cohesive-critical-velocity",
                   "critical sticking velocity of head-on capillary-cohesive collisions for every size pair i <= j <= 5 "
                   "(agglomerates as equivalent spheres)") {
  const Setup su;
  Table t;
  t.set_meta("description",
             "critical sticking velocity v_crit (stuck below, rebound above) of a head-on collision between equivalent "
             "spheres of sizes i and j (R_k = R_1 k^(1/3), m_k = k m_1), Hertz + damping (Table 2, corrected) and one "
             "capillary bridge (Eqs. 2-7); R_eff, m_eff as in Table 2; bisection to a relative bracket of " +
                 format_number(kBisectRelTol));
  t.set_meta("inputs", su.text());
  t.add_column("i", "-");
  t.add_column("j", "-");
  t.add_column("R_eff_m", "m", 1e-12, 0.0);
  t.add_column("m_eff_kg", "kg", 1e-12, 0.0);
  t.add_column("v_crit_m_s", "m/s", kVcritRelTol, 0.0);
  int done = 0;
  for (int i = 1; i <= 5; ++i)
    for (int j = i; j <= 5; ++j) {
      const auto s = su.collision(i, j);
      const double vc = contact::find_critical_velocity(s, kBisectRelTol).critical_velocity;
      t.add_row({static_cast<double>(i), static_cast<double>(j), s.pair.r_eff, s.pair.m_eff, vc});
      report_progress(progress, ++done / 15.0, "v_crit per pair");
    }
  return t;
}
