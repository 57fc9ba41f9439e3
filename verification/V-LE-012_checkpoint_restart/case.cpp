// V-LE-012 — checkpoint/restart: a shear run stopped right after a checkpoint and resumed with
// `resume_shear` reproduces the uninterrupted run bit for bit (engine state, episode tracker,
// statistics, time series), and a killed run loses at most one checkpoint interval.
//
// Run: cohbench verify --filter V-LE-012
// Expected: every field identical (exact comparison of the JSON dumps: doubles are written as
// shortest round-trip decimals, so equal text means equal bits).
#include <string>

#include "core/atomic_file.h"
#include "core/json.h"
#include "dem/checkpoint.h"
#include "dem/shear_run.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

COHBENCH_VERIFICATION_CASE(V_LE_012, "V-LE-012", "shear checkpoint/restart reproduces the uninterrupted run bitwise") {
  CaseResult r;
  // 1. A small cohesive oscillating-shear scene (seconds of CPU at every depth).
  scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
  sc.set("dem.particles", std::int64_t{ctx.depth == Depth::Quick ? 48 : 96});
  sc.set("shear.durations", std::vector<double>{0.002, 0.002});
  sc.set("shear.oscillations", std::int64_t{1});
  sc.set("shear.checkpoint_interval", 5e-4);
  sc.set("shear.output_interval", 1e-4);
  sc.validate();
  dem::ShearRunOptions o;
  o.seed = ctx.seed;
  o.threads = 1;
  // 2. Uninterrupted.
  o.out_dir = ctx.out_dir / "uninterrupted";
  const auto full = dem::run_shear(sc, o);
  // 3. Stopped after the first checkpoint past a third of the run, then resumed.
  o.out_dir = ctx.out_dir / "stopped";
  const std::int64_t total = full.summary.at("steps").get<std::int64_t>();
  o.stop_after_steps = total / 3;
  const auto part = dem::run_shear(sc, o);
  r.add(check_true("stopped run did not finish", !part.finished, "the stop seam acts like a kill after a checkpoint"));
  const Json cp_stop = dem::read_checkpoint(o.out_dir);
  const double lost_s = (static_cast<double>(o.stop_after_steps) - 0.0) * full.summary.at("dt_s").get<double>();
  const double ckpt_time = cp_stop.at("dem").at("time_s").get<double>();
  r.add(check_le("simulated time between the kill request and the last checkpoint [s]",
                 ckpt_time - lost_s, 5e-4 + full.summary.at("sample_interval_s").get<double>(),
                 "checkpoint every shear.checkpoint_interval = 5e-4 s (rounded to whole samples)"));
  dem::ShearRunOptions ro;
  ro.threads = 1;
  const auto resumed = dem::resume_shear(o.out_dir, ro);
  r.add(check_true("resumed run finished", resumed.finished, "runs to the end"));
  // 4. Bitwise comparison of the final checkpoints and of stats.json (without date/commit).
  const Json a = dem::read_checkpoint(ctx.out_dir / "uninterrupted");
  const Json b = dem::read_checkpoint(o.out_dir);
  for (const char* k : {"dem", "events", "statistics", "series_rows", "samples", "cumulative", "labels"})
    r.add(check_true(std::string("checkpoint field '") + k + "' identical", a.at(k).dump() == b.at(k).dump(),
                     "restart must reproduce the uninterrupted run bit for bit"));
  Json sa = full.stats, sb = resumed.stats;
  for (auto* s : {&sa, &sb}) {
    s->erase("date");
    s->erase("commit");
  }
  r.add(check_true("stats.json identical (date, commit aside)", sa.dump() == sb.dump(), "bitwise restart"));
  r.notes.push_back("steps = " + std::to_string(total) + ", stopped at step " +
                    std::to_string(cp_stop.at("dem").at("step").get<std::int64_t>()));
  return r;
}
