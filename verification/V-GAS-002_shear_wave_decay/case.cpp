// V-GAS-002 — decay of a periodic shear wave in the riser gas solver (src/gas): u_x = U sin(2 pi y/H)
// (and, second orientation, u_y = U sin(2 pi z/W)) decays as exp(-nu k^2 t), nu = mu_g/rho_g, with
// no pressure and no advection (u is constant along the flow). The stress div(eps mu grad u) and the
// momentum rho eps du/dt carry the same eps_g, so a uniform eps_g < 1 must give the same rate; that
// run also has gravity on, balanced by the mean pressure gradient G = rho g.
// Checks: (1) the measured rate equals the scheme's own amplification (Heun:
// 1 + z + z^2/2, z = -nu k_h^2 dt, k_h = (2/h) sin(k h/2)) to round-off; (2) its error against
// nu k^2 falls at order 2 with the grid (the 1 - (kh)^2/12 of the central Laplacian); (3) the
// finest grid's rate error is below the bound (kh)^2/12 x 1.1 (plus the time error); (4) eps_g
// = 0.6 gives the rate of eps_g = 1 to round-off.
// Air of Table 3 in the riser box (W x H x W); 3 cells across the directions the wave does not vary in.
//
// Run: cohbench verify --filter V-GAS-002   (--quick: 16, 32, 64, 128 cells across the wave)
#include <cmath>
#include <string>
#include <vector>

#include "core/table.h"
#include "core/validate.h"
#include "gas/gas_solver.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::gas;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kSchemeTol = 1e-9;     // linear problem: only round-off over ~10^3 steps separates run and amplification factor
constexpr double kOrderTol = 0.1;       // rate error ~ (kh)^2/12, asymptotic at 16+ cells per wavelength
constexpr double kBoundFactor = 1.1;    // rate error <= 1.1 (kh)^2/12 + time error (higher terms of the sin expansion)
constexpr double kEpsFactorTol = 1e-10;  // eps_g cancels between rho eps du/dt and div(eps mu grad u): round-off only
constexpr double kU = 0.1;              // wave amplitude [m/s]

struct Wave {
  int flow_axis;   // component that varies (0: u_x)
  int vary_axis;   // coordinate it varies along (1: y)
};

struct Run {
  double rate = 0;           // measured -ln(A(t)/A0)/t [1/s]
  double rate_scheme = 0;    // -ln(prod of amplification factors)/t [1/s]
  double dt = 0;
  int steps = 0;
  double max_transverse = 0;  // largest |u| of the other components at the end [m/s]
};

Run run(const Wave& w, int cells, double eps_g, bool gravity) {
  const double W = 0.3234375e-2, H = 1.4375e-2;  // Table 3 [m]
  GridSpec spec{{W, H, W}, {3, 3, 3}};
  spec.cells[static_cast<std::size_t>(w.vary_axis)] = cells;
  GasParams gp;  // air of Table 3
  if (gravity) {
    gp.mean_pressure_gradient = {gp.density * gp.gravity[0], gp.density * gp.gravity[1], gp.density * gp.gravity[2]};
  } else {
    gp.gravity = {0, 0, 0};
  }
  GasSolver s(spec, gp);
  const PeriodicGrid& g = s.grid();
  const double L = g.length(w.vary_axis), k = 2 * kPi / L, nu = gp.viscosity / gp.density;
  const auto fa = static_cast<std::size_t>(w.flow_axis), va = static_cast<std::size_t>(w.vary_axis);
  s.set_eps(std::vector<double>(g.size(), eps_g));
  FaceField u;
  for (auto& f : u) f.assign(g.size(), 0.0);
  std::vector<double> shape(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) {
    shape[c] = std::sin(k * g.node_position(c, face_location(w.flow_axis))[va]);
    u[fa][c] = kU * shape[c];
  }
  s.set_velocity(u);
  auto amplitude = [&] {
    double num = 0, den = 0;
    for (std::size_t c = 0; c < g.size(); ++c) {
      num += s.velocity(w.flow_axis)[c] * shape[c];
      den += shape[c] * shape[c];
    }
    return num / den;
  };
  const double t_end = 1 / (nu * k * k);  // one e-folding time
  Run r;
  r.steps = static_cast<int>(std::ceil(t_end / s.stable_dt()));
  r.dt = t_end / r.steps;
  const double a0 = amplitude();
  for (int i = 0; i < r.steps; ++i) s.step(r.dt);
  r.rate = -std::log(amplitude() / a0) / t_end;
  const double h = g.h(w.vary_axis);
  const double kh2 = std::pow(2 / h * std::sin(k * h / 2), 2);
  const double z = -nu * kh2 * r.dt;
  r.rate_scheme = -std::log(1 + z + z * z / 2) / r.dt;
  for (int a = 0; a < 3; ++a)
    if (a != w.flow_axis)
      for (double v : s.velocity(a)) r.max_transverse = std::max(r.max_transverse, std::abs(v));
  return r;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_GAS_002, "V-GAS-002", "gas solver: periodic shear wave decays at nu k^2, eps_g factors out") {
  CaseResult r;
  const std::vector<int> levels = ctx.depth == Depth::Quick ? std::vector<int>{16, 32, 64, 128}
                                  : ctx.depth == Depth::Default ? std::vector<int>{16, 32, 64, 128, 256}
                                                                : std::vector<int>{16, 32, 64, 128, 256, 512};
  Table t;
  t.add_column("orientation", "-");
  t.add_column("eps_g", "-");
  t.add_column("cells", "-");
  t.add_column("dt_s", "s");
  t.add_column("steps", "-");
  t.add_column("rate_measured", "1/s");
  t.add_column("rate_exact", "1/s");
  t.add_column("rel_error", "-");
  t.add_column("observed_order", "-");
  t.add_column("rate_scheme", "1/s");
  double worst_scheme = 0, worst_eps = 0, worst_transverse = 0;
  for (const Wave& w : {Wave{0, 1}, Wave{1, 2}}) {
    const std::string name = w.flow_axis == 0 ? "u_x(y)" : "u_y(z)";
    double prev = 0, order = 0, err_fine = 0, bound_fine = 0;
    for (std::size_t l = 0; l < levels.size(); ++l) {
      const int n = levels[l];
      const Run a = run(w, n, 1.0, false);
      const Run b = run(w, n, 0.6, true);
      const double L = w.vary_axis == 1 ? 1.4375e-2 : 0.3234375e-2;
      const double k = 2 * kPi / L, nu = 1.8335e-5 / 0.97;
      const double exact = nu * k * k;
      const double err = std::abs(a.rate - exact) / exact;
      order = l > 0 ? std::log2(prev / err) : 0.0;
      prev = err;
      const double kh = k * L / n;
      err_fine = err;
      bound_fine = kBoundFactor * kh * kh / 12 + std::pow(exact * a.dt, 2) / 6;  // + Heun's O(z^2) time error
      worst_scheme = std::max(worst_scheme, std::abs(a.rate - a.rate_scheme) / a.rate_scheme);
      worst_eps = std::max(worst_eps, std::abs(b.rate - a.rate) / a.rate);
      worst_transverse = std::max({worst_transverse, a.max_transverse, b.max_transverse});
      for (const auto& [e, run_] : {std::pair{1.0, a}, std::pair{0.6, b}})
        t.add_text_row({name, format_number(e), std::to_string(n), format_number(run_.dt), std::to_string(run_.steps),
                        format_number(run_.rate), format_number(exact),
                        format_number(std::abs(run_.rate - exact) / exact), l > 0 && e == 1.0 ? format_number(order) : "",
                        format_number(run_.rate_scheme)});
      if (ctx.progress) ctx.progress->update(0.0, "V-GAS-002 " + name + " n=" + std::to_string(n));
    }
    r.add(check_order(name + ": observed order of the rate error (finest pair)", order, 2.0, kOrderTol,
                      "central Laplacian: rate error (kh)^2/12"));
    r.add(check_le(name + ": rate error on the finest grid", err_fine, bound_fine,
                   "1.1 (kh)^2/12 + (nu k^2 dt)^2/6"));
  }
  r.add(check_le("measured rate vs the scheme's amplification factor (relative)", worst_scheme, kSchemeTol,
                 "linear problem, round-off only"));
  r.add(check_le("eps_g = 0.6 (gravity balanced by G) vs eps_g = 1: relative rate difference", worst_eps, kEpsFactorTol,
                 "eps_g cancels exactly in the equations"));
  r.add(check_le("largest transverse velocity [m/s]", worst_transverse, 1e-12 * kU,
                 "no force acts across the wave; G balances rho g exactly"));
  t.stamp_provenance("cohbench verify --filter V-GAS-002");
  t.write(ctx.out_dir / "V-GAS-002.csv");
  r.csv_files.push_back(ctx.out_dir / "V-GAS-002.csv");
  return r;
}
