// cohbench core — progress reporting seam.
//
// Long library computations take an optional ProgressSink*; the library never prints, the CLI
// supplies a sink that draws a progress line with an ETA on stderr when stderr is a terminal
// (and nothing under --json or when stderr is not a tty).
#pragma once
#include <string_view>

namespace cohbench {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// fraction in [0, 1]; label says what is running. May be called from several threads.
  virtual void update(double fraction, std::string_view label) = 0;
};

/// Calls sink->update if sink is non-null.
inline void report_progress(ProgressSink* sink, double fraction, std::string_view label) {
  if (sink != nullptr) sink->update(fraction, label);
}

}  // namespace cohbench
