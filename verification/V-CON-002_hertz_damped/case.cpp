// V-CON-002 — damped Hertz (delta^1/4 damping, Table 2 corrected): restitution is the same at
// every impact speed; literal (tensile) Table 2 returns e_int; clipping raises it (measured);
// the elastic force scales as delta^{3/2}.
//
// Run: cohbench verify --filter V-CON-002
#include <cmath>

#include "contact/binary_collision.h"
#include "core/table.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kInvarianceTol = 1e-8;  // exact scale invariance; adaptive rel_tol 1e-11
constexpr double kEintTol = 1e-6;        // the eta prefactor is derived for e_int (Tsuji/LIGGGHTS)
constexpr double kExponentTol = 1e-9;    // log-log slope of an exact power law
}  // namespace

COHBENCH_VERIFICATION_CASE(V_CON_002, "V-CON-002", "damped Hertz: speed-independent restitution, tensile = e_int, F ~ delta^1.5") {
  CaseResult r;
  const contact::ContactParams base = contact::contact_params(scene::Scene::embedded(scene::kShearScene));
  Table t;
  for (const char* c : {"e_int", "v_m_s", "e_clipped", "e_tensile"}) t.add_column(c, "-");
  const std::vector<double> e_list = ctx.depth == Depth::Quick ? std::vector<double>{0.5, 0.97}
                                                               : std::vector<double>{0.3, 0.5, 0.7, 0.9, 0.97, 0.99};
  const int nv = ctx.depth == Depth::Quick ? 3 : 9;
  double worst_inv = 0, worst_eint = 0, clip_gain_paper = 0;
  for (double e : e_list) {
    contact::ContactParams cp = base;
    cp.restitution = e;
    double ref_c = -1, ref_t = -1;
    for (int i = 0; i < nv; ++i) {
      contact::CollisionSetup s;
      s.rel_tol = 1e-11;
      s.impact_speed = 1e-4 * std::pow(1e5, double(i) / (nv - 1));
      cp.mode = contact::DampingForce::Clipped;
      s.pair = contact::primary_pair(cp);
      const double ec = contact::simulate_collision(s).restitution;
      cp.mode = contact::DampingForce::Tensile;
      s.pair = contact::primary_pair(cp);
      const double et = contact::simulate_collision(s).restitution;
      if (ref_c < 0) { ref_c = ec; ref_t = et; }
      worst_inv = std::max({worst_inv, std::abs(ec - ref_c), std::abs(et - ref_t)});
      worst_eint = std::max(worst_eint, std::abs(et - e));
      if (e == 0.97) clip_gain_paper = ec - et;
      t.add_row({e, s.impact_speed, ec, et});
    }
  }
  r.add(check_le("max |e(v) - e(v_0)| over 5 decades of v", worst_inv, kInvarianceTol, "exact scale invariance of delta^1/4 damping"));
  r.add(check_le("max |e_tensile - e_int|", worst_eint, kEintTol, "eta derived so that the literal law returns e_int"));
  r.notes.push_back("clipping raises the restitution at e_int = 0.97 by " + std::to_string(clip_gain_paper));
  r.add(check_true("clipped restitution > tensile (clipping removes the attractive tail)", clip_gain_paper > 0,
                   "the clipped force does no negative work"));
  // Elastic force exponent: log-log slope of F(delta) over 4 decades.
  contact::ContactParams cp = base;
  const contact::HertzPair hp = contact::primary_pair(cp);
  const double slope = std::log(hp.normal_force(1e-6, 0) / hp.normal_force(1e-10, 0)) / std::log(1e4);
  r.add(check_abs("d ln F / d ln delta", slope, 1.5, kExponentTol, "Hertz F = (4/3) E sqrt(R) delta^1.5"));
  t.stamp_provenance("cohbench verify --filter V-CON-002");
  t.write(ctx.out_dir / "V-CON-002.csv");
  r.csv_files.push_back(ctx.out_dir / "V-CON-002.csv");
  return r;
}
