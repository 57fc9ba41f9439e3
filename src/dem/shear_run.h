// cohbench dem — the oscillating-shear driver: engine + observers + statistics + checkpoints.
//
// Model card
//   Name: one DEM replicate of oscillating shear flow (Kellogg et al. 2023, Sec. 2.1.1–2.1.3,
//     Fig. 2): the engine (src/dem/system.h) advances K steps at a time; after each K steps the
//     observers read a Snapshot (observe_snapshot.h), update the agglomerates, the collision
//     episodes (events.h) and the statistics (statistics.h). Observers never change the state.
//   References: [Kellogg2023] Sec. 2.1; docs/shear-statistics.md (outputs), docs/theory-events.md
//     (episodes), docs/conventions.md "DEM observables and events" (θ, T, bonds, agglomerates).
//   Sampling: K = max(1, floor(shear.sample_contact_times · t_c / dt)), so K·dt ≤ t_c/10 with t_c the
//     Hertz contact time at dem.reference_impact_speed (the dt reference of the scene).
//     τ_settle = shear.settle_contact_times · t_c.
//   Summary temperature: particle θ (and T) averaged over the second half of the last protocol
//     interval (for a constant rate, the second half of the run), standard error from
//     shear.summary_blocks block averages.
//   Outputs in the run directory (all written atomically): stats.json (cohbench-shear-stats/1),
//     timeseries.csv, summary.json, checkpoint.json (every shear.checkpoint_interval of simulated
//     time and at the end), snapshots/snap_NNNNNNNN.xyz and/or .vtp + snapshots.pvd (opt-in,
//     shear.snapshot_interval > 0; shear.snapshot_format).
//   Restart: resume_shear(dir) continues from dir/checkpoint.json with the scene and options saved
//     there; the resumed run reproduces the uninterrupted one bit for bit (same thread count or
//     not: the engine is thread-count independent, src/dem/system.h).
//   Units: SI.
#pragma once
#include <cstdint>
#include <filesystem>

#include "core/json.h"
#include "core/progress.h"
#include "core/stop.h"
#include "core/rng.h"
#include "scene/scene.h"

namespace cohbench::dem {

struct ShearRunOptions {
  std::uint64_t seed = kDefaultSeed;  ///< user seed; the replicate's engine seed is derive_seed(seed, replicate)
  int replicate = 0;                  ///< replicate index k >= 0
  std::filesystem::path out_dir;      ///< run directory (created)
  int threads = 0;                    ///< OpenMP threads for the engine; 0 = default
  /// Testing seam for restart: stop (as if killed) right after the checkpoint at or after this
  /// many steps; < 0 = run to the end.
  std::int64_t stop_after_steps = -1;
  /// Polled after every sample: when it asks to stop, the run writes a checkpoint at that sample
  /// and returns unfinished with `interrupted` set (resume_shear continues it bit for bit).
  const StopSignal* stop = nullptr;
};

struct ShearRunResult {
  Json stats;      ///< the stats.json object
  Json summary;    ///< the `--json` summary object
  bool finished = false;
  bool interrupted = false;  ///< stopped by opt.stop; the checkpoint holds the state at the stop
};

/// A fresh replicate of the scene (oscillating-shear keys). Throws InvalidParameter on bad input,
/// NumericalFailure if the engine fails.
ShearRunResult run_shear(const scene::Scene& scene, const ShearRunOptions& opt, ProgressSink* progress = nullptr);

/// `run_commits` entry for the builds that advanced a run before checkpoints recorded them.
inline constexpr const char* kUnrecordedCommit = "unrecorded";

/// Continues the run saved in dir/checkpoint.json (its scene, seed and replicate; threads and
/// stop_after_steps from `opt`, out_dir = dir). A finished run (checkpoint finished, stats.json and
/// summary.json present) returns the results read from its files and rewrites nothing.
ShearRunResult resume_shear(const std::filesystem::path& dir, const ShearRunOptions& opt,
                            ProgressSink* progress = nullptr);

}  // namespace cohbench::dem
