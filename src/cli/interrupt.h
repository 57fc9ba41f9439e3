// cohbench CLI — SIGINT/SIGTERM for checkpointing commands.
//
// While an InterruptGuard lives, the first SIGINT or SIGTERM only sets a flag (a volatile
// sig_atomic_t); the library polls it through the StopSignal seam (src/core/progress.h), finishes
// the step in progress, writes a checkpoint and returns. The handler then reverts to the default,
// so a second signal ends the process at once (the checkpoints are written atomically, so the last
// one stays whole). The command prints where the checkpoint is and how to resume, and exits
// 128 + the signal number: 130 for SIGINT, 143 for SIGTERM.
#pragma once
#include <filesystem>
#include <string>

#include "core/progress.h"
#include "core/stop.h"

namespace cohbench::cli {

class InterruptGuard : public StopSignal {
 public:
  InterruptGuard();
  ~InterruptGuard() override;
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  bool stop_requested() const override;
  /// The signal received (SIGINT or SIGTERM), 0 if none.
  int signal_number() const;
  /// 128 + the signal number.
  int exit_code() const;
};

/// Prints (stderr) "interrupted by SIGINT: the run is saved in DIR/checkpoint.json (... s simulated);
/// continue it with `RESUME`" and returns the exit code (130 or 143).
int report_interrupted(const InterruptGuard& guard, const std::filesystem::path& dir, const std::string& resume_command);

}  // namespace cohbench::cli
