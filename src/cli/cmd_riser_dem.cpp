// `cohbench riser-dem` — the DEM of the unbounded riser with two-way gas coupling (Sec. 2.2.1,
// Eqs. 29-31, Table 3): time series, summary (the --json keys of docs/theory-riser-dem.md), checkpoints and --resume.
#include <iostream>

#include "cli/command.h"
#include "cli/interrupt.h"
#include "cli/run_folder.h"
#include "core/error.h"
#include "core/validate.h"
#include "coupling/riser_dem.h"
#include "dem/placement.h"
#include "scene/scene.h"

namespace cohbench::cli {

COHBENCH_COMMAND(riser_dem, "riser-dem", "DEM of the unbounded riser with two-way gas coupling (Fig. 4's DEM)") {
  CommonFlags f;
  OptionParser p(
      "cohbench riser-dem --eps-s X --out DIR [--duration S] [--particles N] [--replicate K] [--seed S] "
      "[--cohesion on|off] [--threads N] [--quick] [--json] [--snapshots S] | --resume DIR",
      "Runs the CFD-DEM of the fully periodic riser (scene `unbounded-riser`, Table 3): particles of Table 1\n"
      "with Hertz contact, damping and capillary cohesion, gravity in -y, App. A drag, and an incompressible\n"
      "gas on a periodic MAC grid driven by the mean pressure gradient that balances the system's weight.\n"
      "Particles and gas start at rest at random positions. DIR gets timeseries.csv, stats.json,\n"
      "summary.json (what --json prints) and checkpoint.json; --resume DIR continues bit for bit.\n"
      "--particles N overrides the eps_s-derived count (N = 1: the settling test).\n"
      "--quick: a box of 12 x 56 x 12 cells (about W/2 x H/2 x W/2) for 0.03 s, averaged over the last 0.01 s:\n"
      "bookkeeping in seconds, not a steady state (the particles relax in ~30 ms, the structure in > 0.3 s).\n"
      "docs/theory-riser-dem.md explains the coupling and every output.\n"
      "DIR must not hold another run (docs/conventions.md, \"Run folders\"): a finished or unfinished riser-dem\n"
      "run there is refused unless --resume DIR continues it or --overwrite replaces it. SIGINT or SIGTERM\n"
      "(Ctrl-C) finishes the current gas step, writes checkpoint.json, prints how to resume and exits 130 or 143.\n"
      "--threads N: at most the machine's hardware threads (more are refused).",
      f, kOptAll);
  double eps_s = 0, duration = 0, snapshots = 0, stop_after = 0;
  int particles = 0, replicate = 0, threads = 1;
  std::string cohesion, resume;
  bool overwrite = false;
  p.options().add_options()("eps-s", po::value<double>(&eps_s)->value_name("X"),
      "solids fraction in (0, 0.35) (riser.solids_fraction; the random initial placement jams near 0.38)")(
      "duration", po::value<double>(&duration)->value_name("S"), "simulated time [s] (riser.duration)")(
      "particles", po::value<int>(&particles)->value_name("N"), "particle count (overrides the eps_s-derived N)")(
      "replicate", po::value<int>(&replicate)->value_name("K"), "replicate index (seed stream)")(
      "cohesion", po::value<std::string>(&cohesion)->value_name("on|off"), "capillary cohesion (cohesion.enabled)")(
      "threads", po::value<int>(&threads)->value_name("N"), "OpenMP threads for the DEM engine (default 1: one run per core, see docs/theory-riser-dem.md; 0 = all)")(
      "snapshots", po::value<double>(&snapshots)->value_name("S"),
      "write particle and gas snapshots (legacy VTK, ParaView) every S seconds of simulated time")(
      "resume", po::value<std::string>(&resume)->value_name("DIR"), "continue the run saved in DIR/checkpoint.json")(
      "overwrite", po::bool_switch(&overwrite), kOverwriteHelp)(
      "stop-after", po::value<double>(&stop_after)->value_name("S"),
      "testing: stop (as if killed) after the first checkpoint at or after S seconds");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  const auto given = [&](const char* name) { return vm.count(name) > 0; };
  if (given("eps-s")) {
    require_key_range("--eps-s", eps_s, "riser.solids_fraction");
    if (!(eps_s < dem::kMaxPlacementSolidsFraction))
      throw InvalidParameter("--eps-s = " + format_number(eps_s) + ": must be in (0, " +
                             format_number(dem::kMaxPlacementSolidsFraction) +
                             ") for riser-dem (the particles start at random positions, and random sequential "
                             "addition jams near 0.38)");
  }
  if (given("duration")) require_key_range("--duration", duration, "riser.duration");
  if (given("particles")) require_in_range("--particles", particles, Range::closed(1, 10000000));
  if (given("replicate")) require_in_range("--replicate", replicate, Range::at_least(0));
  if (given("threads")) require_threads_option("--threads", threads);
  if (given("snapshots")) require_in_range("--snapshots", snapshots, Range::positive(), "s");
  if (given("stop-after")) require_in_range("--stop-after", stop_after, Range::non_negative(), "s");
  if (given("cohesion") && cohesion != "on" && cohesion != "off")
    throw InvalidParameter("--cohesion = " + cohesion + ": must be on or off");
  coupling::RiserDemOptions opt;
  opt.threads = threads;
  opt.stop_after_s = given("stop-after") ? stop_after : -1.0;
  InterruptGuard interrupt;
  opt.stop = &interrupt;
  TtyProgress progress(progress_wanted(f));
  coupling::RiserDemResult r;
  if (given("resume")) {
    require(!resume.empty(), "--resume", "(empty)", "must name the run directory");
    require_utf8_path("--resume", resume);
    if (overwrite) throw UsageError("--resume DIR continues the saved run; do not give --overwrite");
    for (const char* o : {"eps-s", "duration", "particles", "replicate", "cohesion", "snapshots", "seed", "scene", "set"})
      if (given(o))
        throw UsageError(std::string("--resume DIR continues the saved run with its own scene and seed; do not give --") + o);
    if (f.quick) throw UsageError("--resume DIR continues the saved run with its own scene; do not give --quick");
    if (!f.out.empty() && f.out != resume) throw UsageError("--resume DIR writes into DIR; do not give a different --out");
    r = coupling::resume_riser_dem(resume, opt, progress.enabled() ? &progress : nullptr);
  } else {
    if (f.out.empty()) throw UsageError("riser-dem needs --out DIR (or --resume DIR)");
    if (!given("eps-s") && !given("particles") && !key_set_by_user(f, "riser.solids_fraction"))
      throw UsageError("riser-dem needs --eps-s X (or --particles N)");
    scene::Scene sc = load_scene(f, scene::kRiserScene);
    if (f.quick) {  // a reduced box for a short time (user --set wins)
      auto quick = [&](const std::string& key, const scene::Value& v) {
        if (!key_set_by_user(f, key)) sc.set(key, v, "--quick");
      };
      // 12 x 56 x 12 cells of 2 d_1 (about half the Table 3 box each way; 12 rather than 13 cells
      // across keeps the FFT preconditioner on small prime factors)
      const double cell = sc.real("riser.grid_ratio") * sc.real("particle.diameter");
      quick("riser.width", 12 * cell);
      quick("riser.height", 56 * cell);
      quick("riser.duration", 0.03);
      quick("riser.averaging_start", 0.02);
      quick("riser.output_interval", 5e-4);
      quick("riser.checkpoint_interval", 0.01);
    }
    if (given("eps-s")) sc.set("riser.solids_fraction", eps_s, "--eps-s");
    if (given("duration")) {
      sc.set("riser.duration", duration, "--duration");
      if (sc.real("riser.averaging_start") >= duration && !key_set_by_user(f, "riser.averaging_start"))
        sc.set("riser.averaging_start", 0.5 * duration, "--duration (half the run)");
    }
    if (given("cohesion")) sc.set("cohesion.enabled", cohesion == "on", "--cohesion");
    sc.validate();
    claim_run_folder(f.out, RunKind::RiserDem, overwrite, "--out", "--resume");
    opt.out_dir = f.out;
    opt.seed = f.seed;
    opt.replicate = replicate;
    opt.particles_override = given("particles") ? particles : 0;
    opt.snapshot_interval_s = given("snapshots") ? snapshots : 0.0;
    r = coupling::run_riser_dem(sc, opt, progress.enabled() ? &progress : nullptr);
  }
  progress.finish();
  if (r.interrupted) {
    const std::string dir = given("resume") ? resume : f.out;
    return report_interrupted(interrupt, dir, "cohbench riser-dem --resume " + shell_quote_for_display(dir));
  }
  Json summary = r.summary;
  summary["finished"] = r.finished;
  emit(summary, f);
  return kExitOk;
}

}  // namespace cohbench::cli
