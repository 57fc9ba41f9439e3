// V-RDEM-002 — a frozen random array of particles in the gas-coupled riser, driven by the mean
// pressure gradient: the mean drag per particle equals App. A's F(phi, Re) at the box's solids
// fraction and the measured mean slip (docs/theory-riser-dem.md).
//
// Scene: riser scene, reduced periodic box of 12 x 48 x 12 cells (1.536 x 6.144 x 1.536 mm;
// --quick: 8 x 32 x 8), a
// random non-overlapping array at eps_s = 0.015 and 0.02 held fixed (riser.frozen_particles), the
// gas driven by the mean gradient G = -(rho_g V_g + M_s) g / V, gravity on the gas. In steady state
// the gas's momentum balance fixes the total drag (the particles' buoyant weight x eps_g); the
// slip it takes is what the coupled scheme predicts. Reference: 3 pi mu d (1 - eps_s)^2 F(eps_s,
// Re(<u_g>)) <u_g>, <u_g> the box-mean interstitial gas velocity (App. A, the continuum's code).
// Checks: measured mean drag per particle / reference within 2 % at both eps_s (the coupling's acceptance bound); the
// drag equals the force balance (buoyant weight x eps_g) within 0.5 % (steady). Reported: eps_s =
// 0.01, App. A's branch switch, with phi local (each particle its filtered value) and mean.
//
// Run: cohbench verify --filter V-RDEM-002   (--quick: eps_s = 0.02 only)
#include "../references/app_a_drag.h"
#include <cmath>
#include <string>
#include <vector>

#include "core/table.h"
#include "core/validate.h"
#include "coupling/riser_dem.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kDragTol = 0.02;     // acceptance bound
constexpr double kSteadyTol = 0.005;  // the gas relaxes in rho_g/(n beta) ~ 1 ms; the run is 30 ms
constexpr double kH = 128e-6;

struct Run {
  double drag = 0, reference = 0, balance = 0, slip = 0, product_reference = 0;
  int particles = 0;
};

Run frozen(double eps, const std::string& fraction, int cells) {
  scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  sc.set("riser.width", cells * kH);
  sc.set("riser.height", 4 * cells * kH);
  sc.set("riser.solids_fraction", eps);
  sc.set("riser.frozen_particles", true);
  sc.set("riser.drag_fraction", fraction);
  sc.set("cohesion.enabled", false);
  const auto spec = coupling::riser_dem_spec(sc, 0);
  dem::InitialState init;
  init.particles = spec.particles;
  init.random_velocity_m_s = 0.0;
  coupling::RiserDem r(spec, dem::random_particles(spec.dem, init, 20230915));
  while (r.time() < 0.03) r.advance();
  Run out;
  const auto d = r.mean_drag_y();
  out.drag = d[0];
  out.slip = r.mean_gas_velocity()[1];  // frozen particles: the mean slip is the gas's mean velocity
  // The reference drag from the independently coded App. A (verification/references/app_a_drag.h)
  // at the mean slip and the box's solids fraction; the product's own value (d[1]) must equal it.
  const double phi = spec.solids_fraction, mu = spec.gas.viscosity, dp = spec.diameter_m;
  const double F = reference::app_a_F(phi, reference::app_a_reynolds(spec.gas.density, mu, phi, out.slip, dp));
  out.reference = reference::app_a_particle(mu, phi, dp, F) * out.slip;
  out.product_reference = d[1];
  const double vp = 3.14159265358979 / 6 * std::pow(spec.diameter_m, 3);
  out.balance = vp * (spec.density_kg_m3 - spec.gas.density) * spec.gravity_m_s2 * (1 - spec.solids_fraction);
  out.particles = spec.particles;
  return out;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_RDEM_002, "V-RDEM-002", "riser DEM: frozen random array, mean drag = App. A F(phi, Re)") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  Table t;
  t.add_column("eps_s", "-");
  t.add_column("drag_fraction", "-");
  t.add_column("particles", "-");
  t.add_column("mean_slip_m_s", "m/s");
  t.add_column("mean_drag_n", "N");
  t.add_column("app_a_drag_n", "N");
  t.add_column("ratio", "-");
  t.add_column("force_balance_n", "N");
  std::vector<double> eps = quick ? std::vector<double>{0.02} : std::vector<double>{0.015, 0.02};
  const int cells = quick ? 8 : 12;
  for (double e : eps) {
    const Run a = frozen(e, "local", cells);
    r.add(check_rel("eps_s = " + format_number(e) + ": mean drag per particle vs App. A at the mean slip", a.drag,
                    a.reference, kDragTol, 0.0, "within 2 %"));
    r.add(check_rel("eps_s = " + format_number(e) + ": the product's App. A drag at the mean slip vs the independent one",
                    a.product_reference, a.reference, 1e-12, 0.0, "same formula coded twice: rounding"));
    r.add(check_rel("eps_s = " + format_number(e) + ": mean drag vs the steady force balance", a.drag, a.balance,
                    kSteadyTol, 0.0, "steady: the drag carries the buoyant weight x eps_g"));
    t.add_text_row({format_number(e), "local", std::to_string(a.particles), format_number(a.slip), format_number(a.drag),
                    format_number(a.reference), format_number(a.drag / a.reference), format_number(a.balance)});
    if (ctx.progress) ctx.progress->update(0.0, "V-RDEM-002 eps_s " + format_number(e));
  }
  if (!quick) {
    for (const std::string f : {"local", "mean"}) {
      const Run a = frozen(0.01, f, cells);
      t.add_text_row({"0.01", f, std::to_string(a.particles), format_number(a.slip), format_number(a.drag),
                      format_number(a.reference), format_number(a.drag / a.reference), format_number(a.balance)});
      r.notes.push_back("eps_s = 0.01 (App. A's branch switch), phi " + f + ": slip " + format_number(a.slip) +
                        " m/s, drag / App. A(dilute branch) = " + format_number(a.drag / a.reference));
    }
  }
  t.stamp_provenance("cohbench verify --filter V-RDEM-002");
  t.write(ctx.out_dir / "V-RDEM-002.csv");
  r.csv_files.push_back(ctx.out_dir / "V-RDEM-002.csv");
  return r;
}
