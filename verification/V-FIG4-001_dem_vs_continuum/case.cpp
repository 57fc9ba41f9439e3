// V-FIG4-001 — Figure 4's pipeline: the DEM riser and the continuum riser at the same
// eps_s through `figure4::run`, the code path of `cohbench figure4`.
//
// Quick (CTest): the figure4 --quick box (12 x 56 x 12 cells) for 0.02 s at eps_s = 0.0075 and 0.02.
// Default: the figure4 --quick depth (0.05 s) over the whole sweep (0.0075 ... 0.02). Full: `figure4 --full` (the Table 3
// box, 1 s per eps_s: hours), its runs kept in runs/figure4-full under the source tree and reused.
// Checks (every depth), the pipeline's bookkeeping:
//   - the same particles counted in the DEM's phi and J: sum_i phi_i + phi_above = 1 and
//     sum_i J_i + J_above = J_all (J_all straight from the particle velocities) at every sample;
//   - J_i = rho_s eps_s phi_i u_i on both sides;
//   - the same frame on both sides: the continuum's u_g is riser.target_gas_velocity and every DEM
//     size's reported velocity is shifted by the gas's shift ((u_target - u_i) = slip_i);
//   - the continuum's mass balance (sum_i phi_i = 1, sum_i i n_i conserved) and the DEM's momentum
//     and gas-mass balances.
// Reported (notes and CSV): the total-entrainment error and the phi ratios continuum/DEM per eps_s.
// At quick and default depth the DEM is not at a steady state (0.05 s from rest): the metrics are
// the pipeline's, not the paper's; docs/theory-figure4.md has the default-depth comparison.
//
// Run: cohbench verify --filter V-FIG4-001   (--quick: two eps_s)
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "core/table.h"
#include "figure4/figure4.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

COHBENCH_VERIFICATION_CASE(V_FIG4_001, "V-FIG4-001", "Figure 4 pipeline: DEM riser vs continuum, bookkeeping and metrics") {
  CaseResult r;
  scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  figure4::Options o;
  o.depth = ctx.depth == Depth::Full ? figure4::Depth::Full : figure4::Depth::Quick;
  o.out_dir = ctx.depth == Depth::Full ? std::filesystem::path(COHBENCH_SOURCE_DIR) / "runs" / "figure4-full"
                                       : ctx.out_dir / "figure4";
  // Below full depth the runs are this case's own scratch, minutes long: start them afresh, so that
  // the case measures the code that runs it, never runs an earlier build (or other defaults) left
  // there (figure4::run would reuse those, or refuse them as another scene's). At full depth the
  // hours-long runs in runs/figure4-full are reused or resumed, as `cohbench figure4 --full` does.
  if (ctx.depth != Depth::Full) std::filesystem::remove_all(o.out_dir);
  std::vector<std::string> user;
  if (ctx.depth == Depth::Quick) {  // two eps_s for 20 ms (the bookkeeping needs samples, not a steady state)
    o.eps_values = {0.0075, 0.02};
    sc.set("riser.duration", 0.02);
    sc.set("riser.averaging_start", 0.01);
    user = {"riser.duration", "riser.averaging_start"};
  }
  o.jobs = std::max(1, ctx.threads);
  o.seed = kDefaultSeed;
  o.input_samples = ctx.depth == Depth::Quick ? 20 : 200;
  o.plots = false;
  const figure4::Result res = figure4::run(sc, o, user, ctx.progress);
  double count = 0, flux = 0, defn_dem = 0, frame = 0, mom = 0, gas = 0, phi_sum = 0, mass = 0, defn_c = 0, ug = 0;
  for (const auto& p : res.points) {
    count = std::max(count, p.dem.max_particle_count_error);
    flux = std::max(flux, p.dem.max_flux_count_error);
    defn_dem = std::max(defn_dem, p.dem.max_flux_definition_error);
    frame = std::max(frame, p.dem.max_frame_error);
    mom = std::max(mom, p.dem.momentum_balance_error);
    gas = std::max(gas, p.dem.gas_mass_error);
    phi_sum = std::max(phi_sum, p.continuum.phi_sum_error);
    mass = std::max(mass, p.continuum.mass_conservation_error);
    defn_c = std::max(defn_c, p.continuum.max_flux_definition_error);
    ug = std::max(ug, std::abs(p.continuum.u_gas - res.target_gas_velocity_m_s));
    std::string ratios;
    for (const auto& x : p.phi_ratio) ratios += (ratios.empty() ? "" : ", ") + (x ? format_number(*x) : std::string("-"));
    r.notes.push_back("eps_s " + format_number(p.dem.eps_s) + ": J_total continuum/DEM - 1 = " +
                      format_number(p.total_entrainment_rel_error) + "; phi ratio continuum/DEM (i = 1..S) " + ratios +
                      "; DEM fraction above S " + format_number(p.dem.fraction_above_S.value) +
                      (p.dem.steady ? "" : " (DEM not steady)"));
  }
  r.add(check_le("DEM: max |sum_i phi_i + phi_above - 1| over the window's samples", count, 1e-12,
                 "every particle in exactly one body (round-off of the sum)"));
  r.add(check_le("DEM: max |sum_i J_i + J_above - J_all| / |J_all|", flux, 1e-9,
                 "bodies' centre-of-mass fluxes against the particles' own velocities (round-off)"));
  r.add(check_le("DEM: max |J_i - rho_s eps_s phi_i u_i| / (rho_s eps_s u_target)", defn_dem, 1e-12, "J's definition, round-off"));
  r.add(check_le("DEM: max |(u_target - u_i) - slip_i| / u_target", frame, 1e-12,
                 "every size shifted by the gas's shift: the frame of the continuum"));
  r.add(check_le("DEM: mixture momentum balance (relative)", mom, 1e-10, "round-off (docs/theory-riser-dem.md)"));
  r.add(check_le("DEM: gas mass error (relative)", gas, 1e-12, "volume-conserving eps_g update"));
  r.add(check_le("continuum: max |sum_i phi_i - 1|", phi_sum, 1e-9, "mass balance at the steady state"));
  r.add(check_le("continuum: mass conservation error", mass, 1e-9, "sum_i i n_i / N0 - 1 at the steady state"));
  r.add(check_le("continuum: max |J_i - rho_s eps_s phi_i u_i| / (rho_s eps_s u_target)", defn_c, 1e-12, "J's definition"));
  r.add(check_le("continuum: |u_g - riser.target_gas_velocity| [m/s]", ug, 1e-12, "the frame shift (Table 3)"));
  r.notes.push_back("max |J_total error| = " + format_number(res.max_total_rel_error) + "; worst phi ratio = " +
                    (res.worst_phi_ratio ? format_number(*res.worst_phi_ratio) + " (eps_s " + format_number(res.worst_phi_eps_s) +
                                               ", size " + std::to_string(res.worst_phi_size) + ")"
                                         : std::string("none")));
  Table t = figure4::errors_table(res);
  t.stamp_provenance("cohbench verify --filter V-FIG4-001");
  t.write(ctx.out_dir / "V-FIG4-001.csv");
  r.csv_files.push_back(ctx.out_dir / "V-FIG4-001.csv");
  return r;
}
