// cohbench — command-line entry point. Dispatches `cohbench <command> [options]` to the
// registered commands (src/cli/cmd_*.cpp) and maps exceptions to exit codes.
#include <exception>
#include <iostream>

#include "cli/command.h"
#include "core/error.h"
#include "core/table.h"

namespace {

void print_usage() {
  std::cout << "Usage: cohbench <command> [options]\n\n"
               "cohbench is a verification test-bench for the physics of moderately cohesive particle\n"
               "flows (Kellogg, Liu & Hrenya, Processes 2023, 11, 2553).\n\nCommands:\n";
  for (const auto& c : cohbench::cli::commands()) {
    std::cout << "  " << c.name << std::string(c.name.size() < 18 ? 18 - c.name.size() : 1, ' ') << c.summary << "\n";
  }
  std::cout << "\n`cohbench <command> --help` describes each command.\n"
               "Exit codes: 0 success, 1 a check failed, 2 bad input, 3 numerical or I/O failure.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cohbench::cli;
  std::ios::sync_with_stdio(true);
  if (argc < 2) {
    print_usage();
    return kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage();
    return kExitOk;
  }
  if (name == "--version") {
    std::cout << "cohbench 0.1.0 (commit " << cohbench::build_commit() << ")\n";
    return kExitOk;
  }
  const Command* cmd = nullptr;
  std::vector<std::string> names;
  for (const auto& c : commands()) {
    names.push_back(c.name);
    if (c.name == name) cmd = &c;
  }
  if (cmd == nullptr) {
    const std::string hint = closest(name, names);
    std::cerr << "cohbench: unknown command '" << name << "'"
              << (hint.empty() ? "" : "; did you mean '" + hint + "'?") << " (see `cohbench --help`)\n";
    return kExitBadInput;
  }
  Args args(argv + 2, argv + argc);
  try {
    return cmd->run(args);
  } catch (const UsageError& e) {
    std::cerr << "cohbench " << name << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const cohbench::InvalidParameter& e) {
    std::cerr << "cohbench " << name << ": invalid input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const cohbench::NumericalFailure& e) {
    std::cerr << "cohbench " << name << ": numerical failure: " << e.what() << "\n";
    return kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "cohbench " << name << ": error: " << e.what() << "\n";
    return kExitRuntime;
  }
}
