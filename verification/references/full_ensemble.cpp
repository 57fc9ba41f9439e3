// Reference generator (long-running): the continuum inputs table of the paper's full ensemble —
// `shear.replicates` (10) replicates × `shear.oscillations` (5) oscillations of the embedded
// oscillating-shear scene (Table 1, 471 particles), merged by `extract` with the scene's
// extraction settings (the paper's pooled recipe, B = 2000 bootstrap resamples over replicates).
// [Kellogg2023] Sec. 2.1.3, Fig. 3.
//
// The replicates are the same runs as
//   seq 0 9 | xargs -P "$(nproc)" -I{} cohbench shear --replicate {} --threads 1 --out DIR/r{}
// (default seed): each is run, resumed from its checkpoint, or — when DIR/r{k} holds a finished
// run of the same scene, seed and replicate — reused. DIR is $COHBENCH_ENSEMBLE_DIR, default
// runs/full-ensemble. One replicate per hardware thread. With COHBENCH_ENSEMBLE_FINISHED_ONLY=1
// only the replicates already finished there are merged (nothing is run) and the table says so.
// Cost measured on the 2-core development VM: 18-21 CPU-minutes per replicate, about 45 for one
// whose cold-start agglomerate never breaks (README, docs/theory-extraction.md).
//
// Run: cohbench reference regenerate --all --only '^full-ensemble-continuum-inputs$'
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rng.h"
#include "dem/checkpoint.h"
#include "dem/shear_run.h"
#include "extraction/continuum_inputs.h"
#include "extraction/replicate_stats.h"
#include "scene/scene.h"
#include "verify/reference.h"

using namespace cohbench;

namespace {
std::filesystem::path ensemble_dir() {
  const char* env = std::getenv("COHBENCH_ENSEMBLE_DIR");
  return env != nullptr && *env != '\0' ? std::filesystem::path(env) : std::filesystem::path("runs/full-ensemble");
}

dem::ShearRunOptions replicate_options(int k, const std::filesystem::path& dir) {
  dem::ShearRunOptions o;
  o.seed = kDefaultSeed;
  o.replicate = k;
  o.threads = 1;
  o.out_dir = dir;
  return o;
}

// An existing run folder must hold this scene, seed and replicate (checked for every replicate
// before any work starts).
void check_existing(const scene::Scene& sc, int k, const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir / dem::kCheckpointFile)) return;
  const Json cp = dem::read_checkpoint(dir);
  // The run's scene as resume_shear rebuilds it (embedded defaults + the saved keys), so keys
  // added since the run was made compare at their defaults.
  scene::Scene run_sc = scene::Scene::embedded(cp.at("scene_name").get<std::string>());
  run_sc.apply_toml(cp.at("scene_toml").get<std::string>(), (dir / dem::kCheckpointFile).string());
  const bool same = run_sc.to_toml() == sc.to_toml() &&
                    cp.at("seed").get<std::uint64_t>() == kDefaultSeed && cp.at("replicate").get<int>() == k;
  if (!same)
    throw InvalidParameter("full-ensemble reference: " + dir.string() +
                           " holds a run of another scene, seed or replicate (expected the embedded oscillating-shear "
                           "scene, seed " + std::to_string(kDefaultSeed) + ", replicate " + std::to_string(k) +
                           "); move it away or set COHBENCH_ENSEMBLE_DIR to an empty folder");
}

// Runs, resumes or reuses replicate k in dir (see the file comment).
void ensure_replicate(const scene::Scene& sc, int k, const std::filesystem::path& dir) {
  const auto o = replicate_options(k, dir);
  if (std::filesystem::exists(dir / dem::kCheckpointFile))
    dem::resume_shear(dir, o);  // a finished run returns at once
  else
    dem::run_shear(sc, o);
}
}  // namespace

COHBENCH_REFERENCE_LONG(full_ensemble, "full-ensemble-continuum-inputs",
                        "continuum inputs of the paper's full DEM ensemble (10 replicates x 5 oscillations, 471 particles; "
                        "Fig. 3), with bootstrap CIs over replicates (hours: one replicate per core)") {
  scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
  sc.validate();
  const int R = static_cast<int>(sc.integer("shear.replicates"));
  const auto dir = ensemble_dir();
  // COHBENCH_ENSEMBLE_FINISHED_ONLY=1: merge only the replicates already finished in dir, run
  // nothing (a partial ensemble, labelled as such in the table; see docs/reference-data.md).
  const char* fo = std::getenv("COHBENCH_ENSEMBLE_FINISHED_ONLY");
  const bool finished_only = fo != nullptr && std::string(fo) == "1";
  std::vector<int> use;
  for (int k = 0; k < R; ++k) {
    const auto rk = dir / ("r" + std::to_string(k));
    check_existing(sc, k, rk);
    if (finished_only) {
      if (!std::filesystem::exists(rk / dem::kCheckpointFile) || !dem::read_checkpoint(rk).value("finished", false))
        continue;
    }
    use.push_back(k);
  }
  if (finished_only && use.size() < 2)
    throw InvalidParameter("COHBENCH_ENSEMBLE_FINISHED_ONLY=1: " + std::to_string(use.size()) + " finished replicate(s) in " +
                           dir.string() + "; at least 2 are needed for intervals over replicates");
  std::filesystem::create_directories(dir);
  const int jobs = std::max(1, std::min<int>(R, static_cast<int>(std::thread::hardware_concurrency())));
  std::atomic<int> next{0}, done{0};
  std::mutex mu;
  std::exception_ptr failure;
  auto worker = [&] {
    for (int k = next++; k < R && !finished_only; k = next++) {
      {
        std::lock_guard<std::mutex> lock(mu);
        if (failure) return;  // stop taking replicates after a failure
      }
      try {
        ensure_replicate(sc, k, dir / ("r" + std::to_string(k)));
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu);  // the sink is not thread-safe
      report_progress(progress, static_cast<double>(++done) / R, "full ensemble: replicates");
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  // The builds that advanced the runs (a resumed run: several; resuming a finished run rewrites
  // nothing, so these are the builds that made it).
  std::vector<extraction::ReplicateStats> reps;
  std::vector<std::string> commits;
  for (int k : use) {
    const auto path = dir / ("r" + std::to_string(k)) / "stats.json";
    reps.push_back(extraction::read_replicate_stats(path));
    const Json doc = Json::parse(read_file(path));
    auto cs = doc.value("run_commits", std::vector<std::string>{});
    if (cs.empty()) cs.push_back(doc.value("commit", std::string(dem::kUnrecordedCommit)));
    for (const auto& c : cs)
      if (std::find(commits.begin(), commits.end(), c) == commits.end()) commits.push_back(c);
  }
  extraction::ExtractionParams p = extraction::extraction_params(sc);
  p.seed = kDefaultSeed;
  const auto x = extraction::extract_continuum_inputs(reps, p);
  Table t = extraction::to_table(x, "cohbench reference regenerate --all --only '^full-ensemble-continuum-inputs$'");
  std::string ids;
  for (int k : use) ids += (ids.empty() ? "r" : " r") + std::to_string(k);
  const std::string count = static_cast<int>(use.size()) == R
                                ? std::to_string(R) + " replicates"
                                : "PARTIAL: " + std::to_string(use.size()) + " of the " + std::to_string(R) +
                                      " replicates (finished-only mode: " + ids + ")";
  t.set_meta("ensemble", count + " x " + std::to_string(sc.integer("shear.oscillations")) +
                             " oscillations of the embedded oscillating-shear scene, seed " + std::to_string(kDefaultSeed) +
                             " (same runs as `cohbench shear --replicate K`), in " + dir.string());
  t.set_meta("inputs", std::to_string(use.size()) + " replicate runs (seed " + std::to_string(kDefaultSeed) +
                           ", replicate K of `cohbench shear --replicate K`) of the embedded oscillating-shear scene: " +
                           std::to_string(sc.integer("dem.particles")) + " particles, " +
                           std::to_string(sc.integer("shear.oscillations")) +
                           " oscillations, every key as `cohbench scene show oscillating-shear` lists it; extraction "
                           "with that scene's settings (the averaging, temperature, g0 and discard_intervals lines)");
  std::string cs;
  for (const auto& c : commits) cs += (cs.empty() ? "" : " ") + c;
  t.set_meta("replicate_commits", cs);
  return t;
}
