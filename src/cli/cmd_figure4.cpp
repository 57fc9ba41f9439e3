// `cohbench figure4 --out DIR [--quick|--full] [--inputs TABLE] [--json]` — the paper's Figure 4:
// the DEM riser against the continuum riser fed with the DEM-extracted inputs, with the error
// table (src/figure4/figure4.h, docs/theory-figure4.md).
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/command.h"
#include "cli/interrupt.h"
#include "cli/process.h"
#include "cli/run_folder.h"
#include "core/error.h"
#include "core/validate.h"
#include "continuum/riser_model.h"
#include "figure4/figure4.h"
#include "scene/scene.h"

namespace cohbench::cli {

namespace {
std::string cell(const std::optional<double>& v, int w = 8) {
  std::ostringstream o;
  o << std::setw(w);
  if (v)
    o << std::setprecision(3) << *v;
  else
    o << "-";
  return o.str();
}
}  // namespace

COHBENCH_COMMAND(figure4, "figure4", "Figure 4: DEM riser vs continuum riser at each eps_s, with the error table") {
  CommonFlags f;
  OptionParser p(
      "cohbench figure4 --out DIR [--quick|--full] [--inputs TABLE] [--replicates K] [--jobs N] [--eps-s X ...] "
      "[--input-samples B] [--collisions] [--no-plots] [--json]",
      "Runs (or reuses, or resumes) the DEM riser (`riser-dem`) at each eps_s of riser.solids_fraction_sweep,\n"
      "one run per core, and the continuum riser (`riser-continuum`) at the same eps_s with TABLE (default:\n"
      "reference-data/full-ensemble-continuum-inputs.csv, the shipped DEM ensemble). Depths:\n"
      "  --quick   the riser-dem --quick box (12 x 56 x 12 cells) for 0.05 s: a few minutes, bookkeeping only;\n"
      "  default   the same reduced box for 1 s, averaged over [0.5, 1] s (about 25 min on 2 cores);\n"
      "  --full    the Table 3 box for riser.duration (1 s): hours (docs/theory-figure4.md has the wall time).\n"
      "DIR gets dem/eps_X/rK (the runs; rerunning the command reuses them), figure4_dem.csv,\n"
      "figure4_continuum.csv, figure4_errors.csv, figure4.json and figure4.gp with figure4a.png (phi_i vs\n"
      "eps_s) and figure4b.png (J_i and J_total vs eps_s). The error table: per eps_s the total-entrainment\n"
      "error J_continuum/J_DEM - 1, the ratio continuum/DEM of each phi_i and J_i with the DEM's 95 %\n"
      "interval, and the fraction of DEM particles in agglomerates above S (the continuum has none).",
      f, kOptAll);
  bool full = false, no_plots = false, collisions = false, overwrite = false;
  std::string inputs;
  int replicates = 1, jobs = 0, samples = 200;
  std::vector<double> eps;
  p.options().add_options()("full", po::bool_switch(&full), "the paper's box and time (hours)")(
      "inputs", po::value<std::string>(&inputs)->value_name("TABLE"), "continuum-inputs CSV (default: the shipped ensemble table)")(
      "replicates", po::value<int>(&replicates)->value_name("K"), "DEM replicates per eps_s (default 1)")(
      "jobs", po::value<int>(&jobs)->value_name("N"), "concurrent DEM runs, one thread each (default: all cores)")(
      "eps-s", po::value<std::vector<double>>(&eps)->multitoken()->value_name("X ..."),
      "these eps_s instead of riser.solids_fraction_sweep")(
      "input-samples", po::value<int>(&samples)->value_name("B"),
      "samples of the inputs' 95 % intervals pushed through the continuum (default 200; 0: none)")("no-plots", po::bool_switch(&no_plots), "skip figure4.gp and the PNGs")(
      "collisions", po::bool_switch(&collisions),
      "track the DEM runs' collisions (riser.collision_tracking) and write figure4_collisions.csv: their "
      "outcomes, impact speeds and rates against Eqs. 17-19 and 26")("overwrite", po::bool_switch(&overwrite), kOverwriteHelp);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (f.out.empty()) throw UsageError("figure4 needs --out DIR");
  claim_run_folder(f.out, RunKind::Figure4, overwrite);  // its own DEM runs under DIR/dem are reused
  if (f.quick && full) throw UsageError("figure4: give at most one of --quick and --full");
  if (vm.count("replicates")) require_in_range("--replicates", replicates, Range::closed(1, 1000));
  if (vm.count("input-samples")) require_in_range("--input-samples", samples, Range::closed(0, 100000));
  if (vm.count("jobs")) require_in_range("--jobs", jobs, Range::closed(0, 4096));
  for (double e : eps) {
    require_in_range("--eps-s", e, Range::open(0.0, 0.64));
    continuum::require_continuum_solids_fraction("--eps-s", e);
  }
  scene::Scene sc = load_scene(f, scene::kRiserScene);
  std::vector<std::string> user;
  for (const char* k : {"riser.width", "riser.height", "riser.duration", "riser.averaging_start", "riser.output_interval",
                        "riser.checkpoint_interval"})
    if (key_set_by_user(f, k)) user.push_back(k);
  figure4::Options o;
  o.depth = f.quick ? figure4::Depth::Quick : full ? figure4::Depth::Full : figure4::Depth::Default;
  o.out_dir = f.out;
  o.inputs = inputs;
  o.eps_values = eps;
  o.replicates = replicates;
  o.jobs = jobs;
  o.seed = f.seed;
  o.plots = !no_plots;
  o.input_samples = samples;
  o.collisions = collisions;
  InterruptGuard interrupt;
  o.stop = &interrupt;
  TtyProgress progress(progress_wanted(f));
  const figure4::Result r = figure4::run(sc, o, user, progress.enabled() ? &progress : nullptr);
  progress.finish();
  if (r.interrupted) {
    std::cerr << "figure4: interrupted by " << (interrupt.signal_number() == SIGTERM ? "SIGTERM" : "SIGINT")
              << ": the DEM runs in progress saved their checkpoints under "
              << (std::filesystem::path(f.out) / "dem").string()
              << "; run the same command again to resume them (finished runs are reused)\n";
    return interrupt.exit_code();
  }
  // the library writes figure4.gp; the CLI runs gnuplot (as riser-continuum does)
  if (o.plots && !gnuplot_program().empty() && !run_gnuplot(f.out, "figure4.gp"))
    throw NumericalFailure("figure4: gnuplot failed on " + (std::filesystem::path(f.out) / "figure4.gp").string());
  if (f.json) {
    print_json(figure4::to_json(r));
    return kExitOk;
  }
  std::cout << "figure4 (" << figure4::to_string(r.depth) << "): inputs " << r.inputs << "; wall " << std::setprecision(3)
            << r.wall_s << " s (continuum " << r.continuum_wall_s << " s); DIR " << f.out << "\n";
  std::cout << "eps_s    J_DEM [kg/m2/s] (95 % CI)           J_cont    J err    above S   phi ratio continuum/DEM (i = 1.."
            << r.sizes << "; * = inside the DEM CI)\n";
  for (const auto& pt : r.points) {
    const auto& d = pt.dem;
    std::cout << std::left << std::setw(8) << std::setprecision(4) << d.eps_s << " " << std::right << std::setw(9)
              << std::setprecision(4) << d.total_entrainment.value << " [" << std::setw(9) << d.total_entrainment.lo << ", "
              << std::setw(9) << d.total_entrainment.hi << "]  " << std::setw(9) << pt.continuum.total_entrainment << "  "
              << std::setw(6) << std::setprecision(3) << 100 * pt.total_entrainment_rel_error << "%  " << std::setw(8)
              << d.fraction_above_S.value << "  ";
    for (std::size_t i = 0; i < pt.phi_ratio.size(); ++i) std::cout << cell(pt.phi_ratio[i]) << (pt.phi_in_ci[i] ? "*" : " ");
    std::cout << (d.steady ? "" : "  (DEM not steady)") << "\n";
  }
  std::cout << "max |J_total error| = " << std::setprecision(3) << 100 * r.max_total_rel_error << " %; worst phi ratio = "
            << cell(r.worst_phi_ratio, 0);
  if (r.worst_phi_ratio) std::cout << " (eps_s " << r.worst_phi_eps_s << ", size " << r.worst_phi_size << ")";
  std::cout << "\n";
  return kExitOk;
}

}  // namespace cohbench::cli
