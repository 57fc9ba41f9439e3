// `cohbench shear` — one DEM replicate of oscillating shear flow (Sec. 2.1, Fig. 2): time series,
// per-run statistics for the extraction (docs/shear-statistics.md), checkpoints and --resume.
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "cli/interrupt.h"
#include "cli/run_folder.h"
#include "core/error.h"
#include "core/validate.h"
#include "dem/shear_run.h"
#include "scene/scene.h"

namespace cohbench::cli {

namespace {

/// "75:1,200:1" -> rates [75, 200], durations [1, 1].
void parse_protocol(const std::string& text, std::vector<double>& rates, std::vector<double>& durations) {
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos)
      throw UsageError("--protocol " + text + ": each step must be RATE:SECONDS (e.g. 75:1,200:1)");
    try {
      std::size_t used = 0;
      const std::string r = item.substr(0, colon), d = item.substr(colon + 1);
      rates.push_back(std::stod(r, &used));
      if (used != r.size()) throw std::invalid_argument(r);
      durations.push_back(std::stod(d, &used));
      if (used != d.size()) throw std::invalid_argument(d);
    } catch (const std::exception&) {
      throw UsageError("--protocol " + text + ": '" + item + "' is not RATE:SECONDS with two numbers");
    }
  }
  if (rates.empty()) throw UsageError("--protocol: at least one RATE:SECONDS step");
  for (std::size_t k = 0; k < rates.size(); ++k) {  // the element ranges of shear.rates / shear.durations
    const std::string step = "--protocol step " + std::to_string(k + 1);
    require_key_range(step + " RATE", rates[k], "shear.rates");
    require_key_range(step + " SECONDS", durations[k], "shear.durations");
  }
}

}  // namespace

COHBENCH_COMMAND(shear, "shear", "DEM of oscillating shear flow: time series, event statistics, checkpoints") {
  CommonFlags f;
  OptionParser p(
      "cohbench shear --out DIR [--replicate K] [--seed S] [--oscillations N] [--rate R --duration SECONDS | "
      "--protocol R:S,...] [--cohesion on|off] [--snapshots SECONDS] [--quick] [--json] | --resume DIR",
      "Runs one replicate of the oscillating-shear DEM (Sec. 2.1.1-2.1.3 of the paper; scene\n"
      "`oscillating-shear`, Table 1) and writes into DIR: stats.json (format cohbench-shear-stats/1,\n"
      "docs/shear-statistics.md), timeseries.csv (t, shear rate, theta, T, n_i, cumulative outcomes),\n"
      "summary.json (what --json prints) and checkpoint.json (every shear.checkpoint_interval of simulated\n"
      "time). `--resume DIR` continues a killed run from its checkpoint and reproduces the uninterrupted run\n"
      "bit for bit. The summary temperature is the particle theta averaged over the second half of the\n"
      "last shear interval (of the run for a constant --rate), stderr from block averages.\n"
      "--quick: 64 particles, one oscillation of 2 x 2 ms (seconds of CPU).\n"
      "DIR must not hold another run (docs/conventions.md, \"Run folders\"): a finished or unfinished shear run\n"
      "there is refused unless --resume DIR continues it or --overwrite replaces it. SIGINT or SIGTERM (Ctrl-C)\n"
      "finishes the current sample, writes checkpoint.json, prints how to resume and exits 130 or 143.\n"
      "--threads N: at most the machine's hardware threads (more are refused).",
      f, kOptAll);
  // No sentinel defaults: whether an option was given is vm.count(name), and every given value is
  // range-checked (the scene key's range where it sets one) before anything runs or is written.
  int replicate = 0;
  long long oscillations = 0, stop_after = 0;
  double rate = 0, duration = 0, snapshots = 0;
  std::string protocol, cohesion, resume;
  int threads = 0;
  bool overwrite = false;
  p.options().add_options()("replicate", po::value<int>(&replicate)->value_name("K"),
                            "replicate index (the engine seed is derived from --seed and K)")(
      "oscillations", po::value<long long>(&oscillations)->value_name("N"), "oscillations (shear.oscillations)")(
      "rate", po::value<double>(&rate)->value_name("R"), "constant shear rate [1/s] (with --duration)")(
      "duration", po::value<double>(&duration)->value_name("SECONDS"), "run length at --rate [s]")(
      "protocol", po::value<std::string>(&protocol)->value_name("R:S,..."),
      "shear steps of one oscillation, RATE[1/s]:SECONDS, e.g. 75:1,200:1")(
      "cohesion", po::value<std::string>(&cohesion)->value_name("on|off"), "capillary cohesion (cohesion.enabled)")(
      "snapshots", po::value<double>(&snapshots)->value_name("SECONDS"),
      "write extended-XYZ particle snapshots (OVITO/ParaView) every SECONDS of simulated time")(
      "threads", po::value<int>(&threads)->value_name("N"), "OpenMP threads for the engine (0 = default)")(
      "resume", po::value<std::string>(&resume)->value_name("DIR"), "continue the run saved in DIR/checkpoint.json")(
      "overwrite", po::bool_switch(&overwrite), kOverwriteHelp)(
      "stop-after-steps", po::value<long long>(&stop_after)->value_name("STEPS"),
      "testing: stop (as if killed) after the first checkpoint at or after STEPS steps");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  const auto given = [&](const char* name) { return vm.count(name) > 0; };
  if (given("replicate")) require_in_range("--replicate", replicate, Range::at_least(0));
  if (given("oscillations")) require_key_range("--oscillations", static_cast<double>(oscillations), "shear.oscillations");
  if (given("rate")) require_key_range("--rate", rate, "shear.rates");
  if (given("duration")) require_key_range("--duration", duration, "shear.durations");
  if (given("snapshots")) require_key_range("--snapshots", snapshots, "shear.snapshot_interval");
  if (given("threads")) require_threads_option("--threads", threads);
  if (given("stop-after-steps")) require_in_range("--stop-after-steps", static_cast<double>(stop_after), Range::at_least(0));
  if (given("cohesion") && cohesion != "on" && cohesion != "off")
    throw InvalidParameter("--cohesion = " + cohesion + ": must be on or off");
  if (given("resume")) {
    require(!resume.empty(), "--resume", "(empty)", "must name the run directory");
    require_utf8_path("--resume", resume);
    if (overwrite) throw UsageError("--resume DIR continues the saved run; do not give --overwrite");
    // A resumed run continues with the scene, seed and replicate saved in its checkpoint: an option
    // that would change them is refused instead of being silently ignored.
    for (const char* o : {"replicate", "oscillations", "rate", "duration", "protocol", "cohesion", "snapshots",
                          "seed", "scene", "set"})
      if (given(o))
        throw UsageError(std::string("--resume DIR continues the saved run with its own scene, seed and replicate; "
                                     "do not give --") + o);
    if (f.quick) throw UsageError("--resume DIR continues the saved run with its own scene; do not give --quick");
  }

  dem::ShearRunOptions opt;
  opt.threads = threads;
  InterruptGuard interrupt;
  opt.stop = &interrupt;
  opt.stop_after_steps = given("stop-after-steps") ? stop_after : -1;
  TtyProgress progress(progress_wanted(f));
  dem::ShearRunResult r;
  if (given("resume")) {
    if (!f.out.empty() && f.out != resume) throw UsageError("--resume DIR writes into DIR; do not give a different --out");
    r = dem::resume_shear(resume, opt, progress.enabled() ? &progress : nullptr);
  } else {
    if (f.out.empty()) throw UsageError("shear needs --out DIR (or --resume DIR)");
    if (given("rate") != given("duration")) throw UsageError("--rate and --duration go together");
    if (given("rate") && given("protocol")) throw UsageError("give either --rate/--duration or --protocol, not both");
    scene::Scene sc = load_scene(f, scene::kShearScene);
    if (f.quick) {  // reduced scene: seconds of CPU (user --set wins)
      auto quick = [&](const std::string& key, const scene::Value& v) {
        if (!key_set_by_user(f, key)) sc.set(key, v, "--quick");
      };
      quick("dem.particles", std::int64_t{64});
      quick("shear.durations", std::vector<double>(sc.reals("shear.rates").size(), 0.002));
      quick("shear.oscillations", std::int64_t{1});
      quick("shear.output_interval", 1e-4);
      quick("shear.checkpoint_interval", 1e-3);
    }
    if (given("rate")) {
      sc.set("shear.rates", std::vector<double>{rate}, "--rate");
      sc.set("shear.durations", std::vector<double>{duration}, "--duration");
      sc.set("shear.oscillations", std::int64_t{1}, "--rate/--duration");
    }
    if (given("protocol")) {
      std::vector<double> rates, durs;
      parse_protocol(protocol, rates, durs);
      sc.set("shear.rates", rates, "--protocol");
      sc.set("shear.durations", durs, "--protocol");
    }
    if (given("oscillations")) sc.set("shear.oscillations", static_cast<std::int64_t>(oscillations), "--oscillations");
    if (given("cohesion")) sc.set("cohesion.enabled", cohesion == "on", "--cohesion");
    if (given("snapshots")) sc.set("shear.snapshot_interval", snapshots, "--snapshots");
    sc.validate();
    claim_run_folder(f.out, RunKind::Shear, overwrite, "--out", "--resume");
    opt.out_dir = f.out;
    opt.seed = f.seed;
    opt.replicate = replicate;
    r = dem::run_shear(sc, opt, progress.enabled() ? &progress : nullptr);
  }
  progress.finish();
  if (r.interrupted) {
    const std::string dir = given("resume") ? resume : f.out;
    return report_interrupted(interrupt, dir, "cohbench shear --resume " + shell_quote_for_display(dir));
  }
  Json summary = r.summary;
  summary["finished"] = r.finished;
  emit(summary, f);
  return kExitOk;
}

}  // namespace cohbench::cli
