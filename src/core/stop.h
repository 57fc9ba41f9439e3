// cohbench core — cooperative stop seam.
//
// A long computation that checkpoints takes an optional `const StopSignal*` and polls it between
// steps; when it answers true, the computation finishes the step in progress, writes a checkpoint
// and returns unfinished (its result says `interrupted`). The CLI answers from a flag that its
// SIGINT/SIGTERM handler sets (src/cli/interrupt.h); the library installs no signal handlers and
// never prints.
#pragma once

namespace cohbench {

class StopSignal {
 public:
  virtual ~StopSignal() = default;
  virtual bool stop_requested() const = 0;
};

/// True when `stop` is non-null and asks to stop.
inline bool stop_requested(const StopSignal* stop) { return stop != nullptr && stop->stop_requested(); }

}  // namespace cohbench
