// cohbench CLI — SIGINT/SIGTERM for checkpointing commands (see interrupt.h).
#include "cli/interrupt.h"

#include <csignal>
#include <iostream>

namespace cohbench::cli {

namespace {
volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_old_int {}, g_old_term {};

void on_stop_signal(int sig) { g_signal = sig; }  // async-signal-safe: one store
}  // namespace

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART | SA_RESETHAND;  // a second signal gets the default action
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

bool InterruptGuard::stop_requested() const { return g_signal != 0; }
int InterruptGuard::signal_number() const { return static_cast<int>(g_signal); }
int InterruptGuard::exit_code() const { return 128 + signal_number(); }

int report_interrupted(const InterruptGuard& guard, const std::filesystem::path& dir, const std::string& resume_command) {
  const char* name = guard.signal_number() == SIGTERM ? "SIGTERM" : "SIGINT";
  std::cerr << "interrupted by " << name << ": the run is saved in " << (dir / "checkpoint.json").string()
            << "; continue it with `" << resume_command << "`\n";
  return guard.exit_code();
}

}  // namespace cohbench::cli
