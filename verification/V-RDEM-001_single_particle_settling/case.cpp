// V-RDEM-001 — one particle in the gas-coupled riser settles at the isolated-sphere terminal slip
// of App. A's drag, wherever it starts relative to the grid (docs/theory-riser-dem.md).
//
// Scene: the riser scene (Table 3 air, Table 1 particle, cells of 2 d_1, Gaussian filter sigma =
// 3 d_1, self-response correction on) in a reduced periodic box of 12 x 48 x 12 cells (1.536 x
// 6.144 x 1.536 mm; --quick: 8 x 32 x 8 cells), one particle, the balancing mean gradient. The particle starts at the
// isolated terminal velocity (the gas moving uniformly so that the mixture momentum is zero) so
// that the run measures the coupling's steady state,
// not the particle's spin-up (tau_p ~ 28 ms); the gas disturbance builds up in the run.
// Reference: s_t from 3 pi mu d F(0, Re(s_t)) s_t = V_p (rho_s - rho_g) g V_g / V (GSL Brent).
// Measured: s = <u_g> - v_p (box-mean interstitial gas velocity minus the particle velocity),
// averaged over the last 40 % of the run.
// Checks: |s / s_t - 1| <= 1 % at every start position (the coupling's acceptance bound); the spread between the
// positions <= 0.5 %; momentum and gas volume to round-off. Without the correction (default depth,
// reported) the particle sees its own disturbance and settles faster.
//
// Run: cohbench verify --filter V-RDEM-001   (--quick: one position, 8 x 32 x 8 cells, 0.1 s)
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
constexpr double kSlipTol = 0.01;      // acceptance bound: terminal slip within 1 %
constexpr double kSpreadTol = 0.005;   // position independence (the kernel varies by 0.46 % x ~0.15)
constexpr double kMomentumTol = 1e-10; // round-off over ~4000 coupled steps
constexpr double kH = 128e-6;          // cell = 2 d_1 [m]

struct Run {
  double slip = 0, slip_t = 0, momentum = 0, mass = 0, self_share = 0, product_slip = 0;
};

/// The isolated terminal slip solved independently of the product: 3 pi mu d F(0, Re(s)) s equals
/// the force the drag must carry, V_p (rho_s - rho_g) g (1 - eps_s), with App. A coded in
/// verification/references/app_a_drag.h; bisection to 1e-14 relative.
double independent_terminal_slip(const coupling::RiserDemSpec& spec) {
  const double d = spec.diameter_m, mu = spec.gas.viscosity, rho = spec.gas.density;
  const double net = M_PI / 6.0 * d * d * d * (spec.density_kg_m3 - rho) * spec.gravity_m_s2 * (1.0 - spec.solids_fraction);
  auto excess = [&](double s) {
    return reference::app_a_particle(mu, 0.0, d, reference::app_a_F(0.0, reference::app_a_reynolds(rho, mu, 0.0, s, d))) * s -
           net;
  };
  double lo = 0.0, hi = net / (3.0 * M_PI * mu * d);
  while (excess(hi) <= 0.0) hi *= 2.0;
  while (hi - lo > 1e-14 * hi) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

Run settle(const std::array<double, 3>& frac, double duration, bool correction, int cells) {
  scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  sc.set("riser.width", cells * kH);
  sc.set("riser.height", 4 * cells * kH);
  sc.set("riser.self_correction", correction);
  sc.set("cohesion.enabled", false);
  const auto spec = coupling::riser_dem_spec(sc, 1);
  dem::Particle p;
  p.radius_m = 0.5 * spec.diameter_m;
  p.mass_kg = spec.density_kg_m3 * 3.14159265358979 / 6 * std::pow(spec.diameter_m, 3);
  // a cell centre is at (i + 1/2) h: frac = 0.5 puts it on a centre, 0 on a face
  p.position_m = {(3 + frac[0]) * kH, (10 + frac[1]) * kH, (5 + frac[2]) * kH};
  const double st = independent_terminal_slip(spec);
  const double product_slip = coupling::homogeneous_slip(spec, 0.0);
  p.velocity_m_s = {0.0, -st, 0.0};  // start at the terminal velocity
  coupling::RiserDem q(spec, {p});
  // and the gas moving so that the mixture momentum is zero (the frame of every riser run)
  q.set_uniform_gas_velocity({0.0, p.mass_kg * st / q.gas().total_mass(), 0.0});
  Run out;
  out.slip_t = st;
  out.product_slip = product_slip;
  double sum = 0;
  int n = 0;
  while (q.time() < duration) {
    q.advance();
    if (q.time() >= 0.6 * duration) {
      sum += q.mean_gas_velocity()[1] - q.system().vy()[0];
      ++n;
    }
  }
  out.slip = sum / n;
  const auto s = q.sample();
  out.momentum = s.momentum_balance;
  out.mass = s.gas_mass_error;
  return out;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_RDEM_001, "V-RDEM-001", "riser DEM: one particle settles at the isolated terminal slip") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  const double duration = quick ? 0.1 : 0.25;
  const int cells = quick ? 8 : 12;
  std::vector<std::array<double, 3>> starts = {{0.5, 0.5, 0.5}};
  if (!quick) starts = {{0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}, {0.0, 0.5, 0.25}, {0.83, 0.17, 0.61}};
  Table t;
  t.add_column("start_fraction_x", "-");
  t.add_column("start_fraction_y", "-");
  t.add_column("start_fraction_z", "-");
  t.add_column("self_correction", "-");
  t.add_column("slip_m_s", "m/s");
  t.add_column("terminal_slip_m_s", "m/s");
  t.add_column("rel_error", "-");
  double lo = 1e9, hi = -1e9, worst_mom = 0, worst_mass = 0;
  for (const auto& f : starts) {
    const Run a = settle(f, duration, true, cells);
    const double e = a.slip / a.slip_t - 1;
    lo = std::min(lo, a.slip), hi = std::max(hi, a.slip);
    worst_mom = std::max(worst_mom, a.momentum), worst_mass = std::max(worst_mass, a.mass);
    r.add(check_rel("slip vs isolated terminal slip, start (" + format_number(f[0]) + ", " + format_number(f[1]) + ", " +
                        format_number(f[2]) + ") cells",
                    a.slip, a.slip_t, kSlipTol, 0.0, "the isolated App. A value within 1 %"));
    if (&f == &starts.front())
      r.add(check_rel("the product's terminal slip (coupling::homogeneous_slip) vs the independent root", a.product_slip,
                      a.slip_t, 1e-10, 0.0, "one balance solved twice (Brent, bisection) with App. A coded twice"));
    t.add_text_row({format_number(f[0]), format_number(f[1]), format_number(f[2]), "on", format_number(a.slip),
                    format_number(a.slip_t), format_number(e)});
    if (ctx.progress) ctx.progress->update(0.0, "V-RDEM-001 start " + format_number(f[0]));
  }
  if (starts.size() > 1)
    r.add(check_le("spread of the slip over the start positions (relative)", (hi - lo) / lo, kSpreadTol,
                   "the kernel is position independent to its fourth moment"));
  if (!quick) {
    const Run b = settle(starts[0], duration, false, cells);
    t.add_text_row({format_number(starts[0][0]), format_number(starts[0][1]), format_number(starts[0][2]), "off",
                    format_number(b.slip), format_number(b.slip_t), format_number(b.slip / b.slip_t - 1)});
    r.notes.push_back("without the self-response correction the slip is " + format_number(100 * (b.slip / b.slip_t - 1)) +
                      " % above the isolated value (the particle is carried by its own disturbance)");
  }
  r.add(check_le("mixture momentum balance (relative)", worst_mom, kMomentumTol, "round-off: drag, G and p' balance exactly"));
  r.add(check_le("gas mass error (relative)", worst_mass, 1e-12, "eps_g moves with a volume-conserving rate"));
  t.stamp_provenance("cohbench verify --filter V-RDEM-001");
  t.write(ctx.out_dir / "V-RDEM-001.csv");
  r.csv_files.push_back(ctx.out_dir / "V-RDEM-001.csv");
  return r;
}
