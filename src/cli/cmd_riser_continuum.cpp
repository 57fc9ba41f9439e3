// `cohbench riser-continuum [--inputs TABLE] (--eps-s X | --sweep) [--json] [--out DIR]` — the
// homogeneous continuum riser (Eqs. 8-28) integrated to a steady state, frame-shifted to the
// mean gas velocity of Table 3; the continuum side of Figure 4 (phi_i and J vs eps_s).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "cli/process.h"
#include "cli/run_folder.h"
#include "continuum/inputs_table.h"
#include "continuum/riser_solver.h"
#include "core/atomic_file.h"
#include "core/gnuplot_style.h"
#include "core/table.h"
#include "core/validate.h"
#include "figure4/figure4.h"

namespace cohbench::cli {

namespace {

std::vector<double> to_vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Json result_json(const continuum::RiserResult& r) {
  // Keys of the public contract first (tests/cli/riser_continuum.sh checks them), then extras.
  Json j{{"eps_s", r.eps_s},
              {"phi", to_vec(r.phi)},
              {"entrainment_kg_m2_s", to_vec(r.entrainment)},
              {"total_entrainment_kg_m2_s", r.total_entrainment},
              {"theta_m2_s2", to_vec(r.theta)},
              {"u_m_s", to_vec(r.u)},
              {"u_gas_m_s", r.u_gas},
              {"steady_residual", r.steady_residual},
              {"mass_conservation_error", r.mass_conservation_error},
              {"time_to_steady_s", r.time_to_steady},
              {"e_eff_like_pairs", to_vec(r.e_eff)},
              {"frame_shift_m_s", r.frame_shift},
              {"momentum_error", r.momentum_error},
              {"steps", r.stats.steps},
              {"rejected_steps", r.stats.rejected},
              {"rhs_evaluations", r.stats.rhs_evals},
              // direct steady solve (--solver steady|auto); time_to_steady_s is null when it found the state
              {"solver_used", r.solver_used},
              {"newton_iterations", r.newton_iterations},
              {"max_growth_rate_1_s", r.max_growth_rate},
              {"warm_start_time_s", r.warm_start_time},
              {"fallback_reason", r.fallback_reason}};
  if (r.cross_checked)
    j["cross_check"] = Json{{"transient_steady_residual", r.transient_residual},
                            {"max_rel_diff_phi", r.cross_check_max_rel_diff_phi},
                            {"rel_diff_total_entrainment", r.cross_check_rel_diff_total_entrainment},
                            {"predicted_rel_diff_phi", r.cross_check_predicted_rel_diff_phi},
                            {"same_root", r.cross_check_same_root}};
  return j;
}

Table sweep_table(const std::vector<continuum::RiserResult>& rs, int S) {
  Table t;
  t.add_column("eps_s", "-");
  for (int k = 1; k <= S; ++k) t.add_column("phi_" + std::to_string(k), "-", 1e-6, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("J_" + std::to_string(k) + "_kg_m2_s", "kg/(m^2 s)", 1e-6, 1e-10);
  t.add_column("J_total_kg_m2_s", "kg/(m^2 s)", 1e-6, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("theta_" + std::to_string(k) + "_m2_s2", "m^2/s^2", 1e-6, 1e-14);
  for (int k = 1; k <= S; ++k) t.add_column("u_" + std::to_string(k) + "_m_s", "m/s", 1e-6, 1e-10);
  t.add_column("steady_residual", "1/s");
  t.add_column("time_to_steady_s", "s");
  for (const auto& r : rs) {
    std::vector<double> row{r.eps_s};
    for (int k = 0; k < S; ++k) row.push_back(r.phi(k));
    for (int k = 0; k < S; ++k) row.push_back(r.entrainment(k));
    row.push_back(r.total_entrainment);
    for (int k = 0; k < S; ++k) row.push_back(r.theta(k));
    for (int k = 0; k < S; ++k) row.push_back(r.u(k));
    row.push_back(r.steady_residual);
    row.push_back(r.time_to_steady);
    t.add_row(row);
  }
  return t;
}

/// gnuplot script for Figure 4 (continuum curves): (a) phi_i vs eps_s, (b) J_i and J vs eps_s, and
/// (c) theta_i vs eps_s (not in the paper's Figure 4; what sets psi_a and psi_b, Eqs. 18-19).
/// eps_lo, eps_hi: the range of the sweep; a single point gets a +-10 % x range of its own (gnuplot
/// would warn of an empty range).
std::string figure4_script(int S, double eps_lo, double eps_hi) {
  // Columns of riser_continuum_sweep.csv: 1 eps_s, 1+k phi_k, S+1+k J_k, 2S+2 J total, 2S+2+k theta_k.
  std::ostringstream g;
  g << "# Figure 4 (continuum curves), written by cohbench riser-continuum --sweep --out DIR\n"
    << gnuplot_style() << "set terminal @cb_term size 1500,480\n"
       "set output 'figure4_continuum.png'\n"
       "set key outside right\n"
       "set multiplot layout 1,3 title cb_title('Figure 4, continuum model: steady riser against the solids fraction')\n";
  if (!(eps_hi > eps_lo)) g << "set xrange [" << format_number(0.9 * eps_lo) << ":" << format_number(1.1 * eps_hi) << "]\n";
  g << "set title '(a) fraction of particles in each size'\n"
       "set xlabel 'total solids fraction {/Symbol e}_s'\nset ylabel 'number fraction {/Symbol f}_i'\n"
       "set logscale y\nset format y cb_log\n";
  g << "plot for [k=1:" << S << "] 'riser_continuum_sweep.csv' using 1:(column(1+k)) with linespoints lt k "
       "title sprintf('{/Symbol f}_%d', k)\n";
  // log axis: J_2 ... J_S are decades below J_1 and vanish on a linear axis
  g << "set title '(b) entrainment flux of each size and in total'\n"
       "set ylabel 'entrainment flux J [kg m^{-2} s^{-1}]'\n";
  g << "plot for [k=1:" << S << "] 'riser_continuum_sweep.csv' using 1:(column(" << S + 1
    << "+k)) with linespoints lt k title sprintf('J_%d', k), \\\n"
       "     'riser_continuum_sweep.csv' using 1:(column("
    << 2 * S + 2 << ")) with linespoints lt 7 dt 2 pt 4 ps 1.6 title 'J, all sizes'\n";
  g << "unset logscale y\nset format y '%g'\nset title '(c) granular temperature of each size'\n"
       "set ylabel 'granular temperature {/Symbol q}_i [m^2/s^2]'\n";
  g << "plot for [k=1:" << S << "] 'riser_continuum_sweep.csv' using 1:(column(" << 2 * S + 2
    << "+k)) with linespoints lt k title sprintf('{/Symbol q}_%d', k)\n";
  g << "unset multiplot\n";
  return g.str();
}

}  // namespace

COHBENCH_COMMAND(riser_continuum, "riser-continuum",
                 "homogeneous continuum riser (Eqs. 8-28) to steady state; Figure 4 continuum curves") {
  CommonFlags f;
  OptionParser p("cohbench riser-continuum [--inputs TABLE] (--eps-s X | --sweep) [--json] [--out DIR] [--set KEY=VALUE]",
                 "Integrates the spatially homogeneous continuum model of the unbounded riser (population\n"
                 "balance Eqs. 8-16, momentum Eq. 20, granular energy Eq. 21 per size, gas Eqs. 27-28) from\n"
                 "all singlets at rest with T_i/m_i = 1e-4 m^2/s^2 to a steady state (residual below\n"
                 "continuum.steady_tol), then shifts every velocity so that u_g = riser.target_gas_velocity.\n"
                 "TABLE: CSV with '#' lines and columns i,j,v_a_crit_m_s,v_b_crit_m_s,d_coll_m (i <= j); default\n"
                 "reference-data/full-ensemble-continuum-inputs.csv, the shipped DEM ensemble's inputs (as figure4).\n"
                 "--sweep runs riser.solids_fraction_sweep (0.0075 ... 0.02). --out DIR writes\n"
                 "riser_continuum_sweep.csv and Figure 4 (figure4_continuum.gp, .png with gnuplot).\n"
                 "--solver: steady (direct PTC-Newton solve of the steady equations), transient (the\n"
                 "integration above), auto (default: steady; on failure a transient warm start, then the\n"
                 "full transient). --cross-check also integrates the transient and compares the roots.\n"
                 "Choices and numerics: see `cohbench scene show riser` (continuum.*) and docs/theory-riser.md.",
                 f, kOptJson | kOptOut | kOptScene);
  std::string inputs;
  double eps = -1;
  bool sweep = false;
  std::string solver_name = "auto";
  bool cross = false, overwrite = false;
  p.options().add_options()("inputs", po::value<std::string>(&inputs)->value_name("TABLE"),
                            "continuum-inputs CSV (default: the shipped ensemble table)")(
      "eps-s", po::value<double>(&eps)->value_name("X"), "one total solids fraction in (0, 0.64)")(
      "sweep", po::bool_switch(&sweep), "run the eps_s sweep (riser.solids_fraction_sweep)")(
      "solver", po::value<std::string>(&solver_name)->value_name("steady|transient|auto"),
      "steady-state path (default auto: direct solve, transient fallback)")(
      "cross-check", po::bool_switch(&cross), "also integrate the transient and check it reaches the same root")(
      "overwrite", po::bool_switch(&overwrite), kOverwriteHelp);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  const bool inputs_default = inputs.empty();
  if (inputs_default) inputs = figure4::default_inputs().string();  // the shipped ensemble, as figure4 uses
  if (sweep == (vm.count("eps-s") > 0)) throw UsageError("riser-continuum needs exactly one of --eps-s X or --sweep");
  continuum::SteadyOptions sopts;
  sopts.solver = continuum::parse_steady_solver(solver_name, "--solver");
  sopts.cross_check = cross;
  scene::Scene sc = load_scene(f, scene::kRiserScene);
  if (!sweep) {
    require_in_range("--eps-s", eps, Range::open(0.0, 0.64));
    continuum::require_continuum_solids_fraction("--eps-s", eps);
    sc.set("riser.solids_fraction", eps, "--eps-s");
  } else {
    for (double e : sc.reals("riser.solids_fraction_sweep"))
      continuum::require_continuum_solids_fraction("riser.solids_fraction_sweep element", e);
  }
  if (!f.out.empty()) claim_run_folder(f.out, RunKind::RiserContinuum, overwrite);
  const continuum::RiserParams params = continuum::riser_params(sc);
  const continuum::ContinuumInputs in = continuum::read_continuum_inputs(inputs, params.sizes);
  const std::vector<double> eps_values = sweep ? sc.reals("riser.solids_fraction_sweep") : std::vector<double>{eps};
  TtyProgress progress(progress_wanted(f));
  const auto t0 = std::chrono::steady_clock::now();
  const auto results = continuum::solve_sweep(params, in, eps_values, sopts, progress.enabled() ? &progress : nullptr);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish();
  for (const auto& r : results)
    if (r.cross_checked && !r.cross_check_same_root)
      std::cerr << "warning: eps_s = " << format_number(r.eps_s) << ": " << r.fallback_reason
                << "; the transient's state is reported\n";

  std::string filled;
  for (const auto& [a, b] : in.filled) filled += (filled.empty() ? "" : " ") + std::to_string(a) + "," + std::to_string(b);
  if (!f.json && !filled.empty())
    std::cerr << "note: pairs with no collisions in " << inputs << " filled (docs/theory-riser.md, item 11): " << filled << "\n";
  if (!f.out.empty()) {
    const std::filesystem::path dir(f.out);
    Table t = sweep_table(results, params.sizes);
    t.set_meta("inputs", inputs);
    if (!filled.empty()) t.set_meta("filled_pairs", filled);
    t.set_meta("stepper", continuum::to_string(params.stepper));
    t.set_meta("solver", continuum::to_string(sopts.solver));
    t.stamp_provenance("cohbench riser-continuum --inputs " + inputs + (sweep ? " --sweep" : " --eps-s " + format_number(eps)) +
                        " --solver " + continuum::to_string(sopts.solver));
    t.write(dir / "riser_continuum_sweep.csv");
    const auto [lo, hi] = std::minmax_element(eps_values.begin(), eps_values.end());
    write_file_atomic(dir / "figure4_continuum.gp", figure4_script(params.sizes, *lo, *hi));
    if (!gnuplot_program().empty() && !run_gnuplot(dir, "figure4_continuum.gp"))
      std::cerr << "warning: gnuplot failed on " << (dir / "figure4_continuum.gp").string() << "\n";
  }
  if (f.json) {
    if (sweep) {
      Json arr = Json::array();
      for (const auto& r : results) arr.push_back(result_json(r));
      print_json(Json{{"inputs", inputs}, {"inputs_default", inputs_default}, {"sizes", params.sizes},
                      {"stepper", continuum::to_string(params.stepper)},
                      {"solver", continuum::to_string(sopts.solver)}, {"wall_time_s", wall}, {"filled_pairs", filled},
                      {"results", arr}});
    } else {
      Json j = result_json(results.front());
      j["inputs"] = inputs;
      j["inputs_default"] = inputs_default;
      j["filled_pairs"] = filled;
      j["stepper"] = continuum::to_string(params.stepper);
      j["solver"] = continuum::to_string(sopts.solver);
      j["wall_time_s"] = wall;
      print_json(j);
    }
    return kExitOk;
  }
  std::cout << "riser-continuum: inputs " << inputs << (inputs_default ? " (default: the shipped ensemble table)" : "")
            << ", S = " << params.sizes << ", solver "
            << continuum::to_string(sopts.solver) << ", stepper " << continuum::to_string(params.stepper) << ", wall "
            << std::setprecision(3) << wall << " s\n";
  for (const auto& r : results) {
    std::cout << std::setprecision(6) << "eps_s = " << r.eps_s << "  (";
    if (r.solver_used == "transient")
      std::cout << "steady at t = " << r.time_to_steady << " s";
    else
      std::cout << "direct solve, " << r.newton_iterations << " iterations"
                << (r.warm_start_time > 0 ? ", transient warm start to t = " + format_number(r.warm_start_time) + " s" : "");
    std::cout << ", residual " << r.steady_residual << ", mass error " << r.mass_conservation_error << ")\n";
    if (!r.fallback_reason.empty()) std::cout << "  fallback: " << r.fallback_reason << "\n";
    if (r.cross_checked)
      std::cout << "  cross-check with the transient (residual " << r.transient_residual << "): max |dphi|/phi = "
                << r.cross_check_max_rel_diff_phi << " (linearised prediction " << r.cross_check_predicted_rel_diff_phi
                << "), " << (r.cross_check_same_root ? "same root" : "DIFFERENT ROOT: the transient's state is reported")
                << "\n";
    std::cout << "  size  phi           u [m/s]       theta [m2/s2]  J [kg/m2/s]\n";
    for (int k = 0; k < params.sizes; ++k)
      std::cout << "  " << std::setw(4) << k + 1 << "  " << std::setw(12) << r.phi(k) << "  " << std::setw(12) << r.u(k)
                << "  " << std::setw(13) << r.theta(k) << "  " << std::setw(12) << r.entrainment(k) << "\n";
    std::cout << "  u_gas = " << r.u_gas << " m/s, total J = " << r.total_entrainment << " kg/(m^2 s)\n";
  }
  return kExitOk;
}

}  // namespace cohbench::cli
