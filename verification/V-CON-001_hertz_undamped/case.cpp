// V-CON-001 — undamped Hertz head-on impact: energy conservation, analytic contact time
// t_c = 2.9432 delta_max / v and maximum overlap delta_max = (15 m v^2 / (16 E sqrt R))^{2/5}.
//
// Run: cohbench verify --filter V-CON-001
// Expected: adaptive restitution 1 to ~1e-10; t_c and delta_max to ~1e-9 at every speed.
#include <cmath>

#include "contact/binary_collision.h"
#include "core/table.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kEnergyTol = 1e-8;  // adaptive rel_tol 1e-11 per step, ~100 steps, plus events
constexpr double kTimeTol = 1e-7;    // contact start/end located by bisection on 4th-order dense output
}  // namespace

COHBENCH_VERIFICATION_CASE(V_CON_001, "V-CON-001", "undamped Hertz: energy conserved, analytic contact time and overlap") {
  CaseResult r;
  // 1. Scene: the paper's primaries (Table 1), e = 1 (no damping), no cohesion.
  contact::ContactParams cp = contact::contact_params(scene::Scene::embedded(scene::kShearScene));
  cp.restitution = 1.0;
  contact::CollisionSetup s;
  s.pair = contact::primary_pair(cp);
  s.rel_tol = 1e-11;
  Table t;
  for (const char* c : {"v_m_s", "restitution", "contact_time_s", "hertz_contact_time_s", "max_overlap_m", "hertz_max_overlap_m"})
    t.add_column(c, "");
  const int n = ctx.depth == Depth::Quick ? 4 : 13;
  double worst_e = 0, worst_t = 0, worst_d = 0;
  // 2. Run: impact speeds over four decades (Hertz has no intrinsic speed scale to hide behind).
  for (int i = 0; i < n; ++i) {
    s.impact_speed = 1e-3 * std::pow(1e4, double(i) / (n - 1));
    const auto res = contact::simulate_collision(s);
    const double dmax = contact::hertz_max_overlap(s.pair, s.impact_speed);
    worst_e = std::max(worst_e, std::abs(res.restitution - 1.0));
    worst_t = std::max(worst_t, std::abs(res.contact_time / res.hertz_contact_time - 1));
    worst_d = std::max(worst_d, std::abs(res.max_overlap / dmax - 1));
    t.add_row({s.impact_speed, res.restitution, res.contact_time, res.hertz_contact_time, res.max_overlap, dmax});
  }
  // 3. Compare.
  r.add(check_le("max |e - 1| (energy conservation)", worst_e, kEnergyTol, "adaptive rel_tol 1e-11 x ~100 steps"));
  r.add(check_le("max rel. error of t_c vs 2.9432 delta_max/v", worst_t, kTimeTol, "event bisection on dense output"));
  r.add(check_le("max rel. error of delta_max", worst_d, kTimeTol, "turning point located on dense output"));
  r.add(check_rel("t_c prefactor 2 sqrt(pi) Gamma(7/5)/Gamma(9/10)", contact::hertz_contact_time_prefactor(), 2.94328,
                  2e-6, 0, "value quoted to 6 digits (rounding <= 1.7e-6)"));
  t.stamp_provenance("cohbench verify --filter V-CON-001");
  t.write(ctx.out_dir / "V-CON-001.csv");
  r.csv_files.push_back(ctx.out_dir / "V-CON-001.csv");
  return r;
}
