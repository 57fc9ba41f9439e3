// V-COH-001 — exact capillary bridge (Eqs. 2-7): Eq. (4) = Eq. (5) at the solved geometry,
// continuity of F up to rupture (sqrt law), rupture distance converged, cohesive energy by two
// independent quadratures.
//
// Run: cohbench verify --filter V-COH-001
#include <cmath>

#include "cohesion/capillary_bridge.h"
#include "core/table.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kResidualTol = 1e-12;   // Eq. 5 residual relative to dp: a few ulps of 1/a1 - 1/a2
constexpr double kRuptureTol = 1e-12;    // D_r is a smooth maximum: D error ~ eps, not sqrt(eps)
constexpr double kEnergyTol = 1e-7;      // midpoint Stieltjes sum with 2e4 intervals in beta: O(h^2)
constexpr double kSqrtExponentTol = 0.02;  // slope of log(F - F_r) vs log(D_r - D) near rupture
}  // namespace

COHBENCH_VERIFICATION_CASE(V_COH_001, "V-COH-001", "capillary bridge: Eq. 4 = Eq. 5, continuity to rupture, D_r converged, energy") {
  CaseResult r;
  const cohesion::CapillaryBridge b(cohesion::capillary_params(scene::Scene::embedded(scene::kShearScene)));
  const double dmin = b.min_separation(), dr = b.rupture_distance();
  // 1. Residual of Eq. (4) = Eq. (5) and the curve F(D).
  Table t;
  for (const char* c : {"D_m", "force_N", "beta_rad", "a1_m", "a2_m", "eq5_residual"}) t.add_column(c, "");
  const int n = ctx.depth == Depth::Quick ? 200 : 2000;
  double worst_res = 0;
  bool monotone = true;
  double prev = INFINITY;
  for (int i = 0; i <= n; ++i) {
    const double d = dmin + (dr - dmin) * i / n;
    const auto g = b.solve(d);
    worst_res = std::max(worst_res, std::abs(b.eq5_residual(g)));
    monotone = monotone && g.force < prev;
    prev = g.force;
    t.add_row({d, g.force, g.beta, g.a1, g.a2, b.eq5_residual(g)});
  }
  r.add(check_le("max |Eq.4 - Eq.5| / dp on [D_min, D_r]", worst_res, kResidualTol, "double-precision solve of the quadratic"));
  r.add(check_true("F decreases strictly on [D_min, D_r]", monotone, "the neck thins as the bridge stretches"));
  // 2. Continuity up to rupture: F(D_r - eps) -> F(D_r) like sqrt(eps).
  const double fr = b.rupture_geometry().force;
  const double e1 = 1e-6 * dr, e2 = 1e-8 * dr;
  const double slope = std::log((b.force(dr - e1) - fr) / (b.force(dr - e2) - fr)) / std::log(e1 / e2);
  r.add(check_abs("exponent of F - F_r vs D_r - D at rupture", slope, 0.5, kSqrtExponentTol, "fold of D(beta): F - F_r ~ sqrt(D_r - D)"));
  r.add(check_rel("F(D_r - 1e-12 D_r) -> F(D_r)", b.force(dr * (1 - 1e-12)), fr, 1e-4, 0, "sqrt(1e-12) x O(1) slope"));
  r.add(check_true("F = 0 just past rupture, finite at it", b.force(std::nextafter(dr, 1.0)) == 0.0 && std::isfinite(b.force(dr)),
                   "bridge ruptured"));
  // 3. Rupture distance converged: no beta on a fine grid gives a larger D.
  const double br = b.rupture_geometry().beta;
  double dmax_grid = 0;
  for (int i = -5000; i <= 5000; ++i) dmax_grid = std::max(dmax_grid, b.at_angle(br * (1 + 1e-3 * i / 5000.0)).separation);
  r.add(check_rel("D_r vs max of D(beta) on a 1e4-point grid", dr, dmax_grid, kRuptureTol, 0, "smooth maximum, Brent"));
  // 4. Cohesive energy: QAG in u = sqrt(D_r - D) vs a Stieltjes sum along beta.
  const double b1 = b.solve(dmin).beta;
  const int m = 20000;
  double w = 0;
  for (int k = 0; k < m; ++k) {
    const auto g0 = b.at_angle(br + (b1 - br) * k / m), g1 = b.at_angle(br + (b1 - br) * (k + 1.0) / m);
    w += b.at_angle(br + (b1 - br) * (k + 0.5) / m).force * (g0.separation - g1.separation);
  }
  r.add(check_rel("cohesive energy: QAG(u) vs Stieltjes(beta)", b.cohesive_energy(), w, kEnergyTol, 0, "midpoint rule O(h^2), h = 1/2e4"));
  r.notes.push_back("D_r = " + format_number(dr) + " m, F(D_min) = " + format_number(b.force(dmin)) + " N, W = " +
                    format_number(b.cohesive_energy()) + " J");
  t.stamp_provenance("cohbench verify --filter V-COH-001");
  t.write(ctx.out_dir / "V-COH-001.csv");
  r.csv_files.push_back(ctx.out_dir / "V-COH-001.csv");
  return r;
}
