// V-CON-004 — head-on collision with capillary cohesion: the critical sticking velocity is
// converged in the adaptive tolerance and agrees with a fine fixed-step run; e_eff(v) rises
// monotonically from 0 at v_crit towards the cohesionless e_0; its distance from the square-well
// closure (Eq. 23 with D_well from Eq. 25) is bounded: Eq. 23 lies above the simulation, by at most
// 0.02 in e at every speed.
//
// Run: cohbench verify --filter V-CON-004
#include <cmath>

#include "cohesion/capillary_surrogates.h"
#include "contact/binary_collision.h"
#include "core/table.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kVcritTolConvergence = 1e-5;  // bisection to 1e-7; tolerance 1e-8 vs 1e-10
constexpr double kVcritTolFixed = 2e-3;        // VV at N = 3200: bridge zone crossed in ~1 step (erratic O(dt))
constexpr double kHighSpeedTol = 5e-3;         // at 100 v_c the cohesive loss is ~(v_c/v)^2 ~ 1e-4 plus contact deepening
// Eq. 23 (square well of depth D_well, Eq. 25, matched at the same v_crit) against the capillary
// bridge: measured max (e_Eq23 - e_sim) = 0.0128 near 2 v_crit at quick and default depth, 3.6e-4
// at 100 v_crit, always >= 0 (the bridge's loss grows with impact speed, the square well's is
// fixed). Cap 0.02 (1.6x the measured gap); the sign is the physics of the comparison.
constexpr double kEq23GapCap = 0.02;
}  // namespace

COHBENCH_VERIFICATION_CASE(V_CON_004, "V-CON-004", "cohesive collision: v_crit converged, e_eff(v) monotone, vs Eq. 23") {
  CaseResult r;
  const auto sc = scene::Scene::embedded(scene::kShearScene);
  const auto table = cohesion::CapillaryForceTable::from_scene(sc);
  contact::CollisionSetup s;
  s.pair = contact::primary_pair(contact::contact_params(sc));
  s.cohesion = &table;
  s.impact_speed = 3e-3;
  const double bis = ctx.depth == Depth::Quick ? 1e-6 : 1e-7;
  s.rel_tol = 1e-8;
  const double vc8 = contact::find_critical_velocity(s, bis).critical_velocity;
  s.rel_tol = 1e-10;
  const double vc10 = contact::find_critical_velocity(s, bis).critical_velocity;
  r.add(check_rel("v_crit: adaptive rel_tol 1e-8 vs 1e-10", vc8, vc10, kVcritTolConvergence, 0, "event-located reference converged"));
  contact::CollisionSetup f = s;
  f.integrator = contact::Integrator::VelocityVerlet;
  f.steps_per_tc = 3200;
  const double vcf = contact::find_critical_velocity(f, 1e-4).critical_velocity;
  r.add(check_rel("v_crit: velocity Verlet N = 3200 vs adaptive", vcf, vc10, kVcritTolFixed, 0, "fixed step, un-located rupture jump"));
  // e_eff(v) sweep.
  contact::CollisionSetup s0 = s;
  s0.cohesion = nullptr;
  const double e0 = contact::simulate_collision(s0).restitution;
  const double e_int = contact::contact_params(sc).restitution;
  const double dw = contact::square_well_depth(s.pair.m_eff, vc10, e_int);
  Table t;
  for (const char* c : {"v_over_vcrit", "e_sim", "e_eq23", "e0"}) t.add_column(c, "-");
  const int n = ctx.depth == Depth::Quick ? 8 : 30;
  double prev = -1, worst_gap = 0, least_gap = 1;
  bool monotone = true;
  double e_top = 0;
  for (int i = 0; i < n; ++i) {
    const double ratio = 1.001 * std::pow(100.0 / 1.001, double(i) / (n - 1));
    s.impact_speed = ratio * vc10;
    const double e = contact::simulate_collision(s).restitution;
    const double e23 = contact::square_well_restitution(s.impact_speed, s.pair.m_eff, dw, vc10, e_int);
    monotone = monotone && e > prev;
    prev = e;
    worst_gap = std::max(worst_gap, e23 - e);
    least_gap = std::min(least_gap, e23 - e);
    e_top = e;
    t.add_row({ratio, e, e23, e0});
  }
  r.add(check_true("e_eff increases monotonically with v above v_crit", monotone, "less relative cohesive loss at higher speed"));
  r.add(check_rel("e_eff(100 v_crit) -> e_0 (no cohesion)", e_top, e0, kHighSpeedTol, 0, "cohesive loss ~ (v_c/v)^2"));
  r.add(check_le("max (Eq. 23 - simulation) over v in [1.001, 100] v_crit", worst_gap, kEq23GapCap,
                 "square well vs capillary bridge at the same v_crit; measured 0.0128"));
  r.add(check_ge("min (Eq. 23 - simulation): the square well never loses more", least_gap, 0.0,
                 "bridge loss grows with speed, the well's is fixed; measured min 3.6e-4"));
  r.notes.push_back("v_crit = " + format_number(vc10) + " m/s; max (Eq. 23 - simulation) = " + format_number(worst_gap) +
                    " (the capillary well is not a square well: docs/theory-contact.md)");
  t.stamp_provenance("cohbench verify --filter V-CON-004");
  t.write(ctx.out_dir / "V-CON-004.csv");
  r.csv_files.push_back(ctx.out_dir / "V-CON-004.csv");
  return r;
}
