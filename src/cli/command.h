// cohbench CLI — subcommand registry and shared option handling.
//
// The CLI is the only code that prints. Each subcommand lives in src/cli/cmd_<name>.cpp and
// registers itself with COHBENCH_COMMAND; `eval` models register with COHBENCH_EVAL_MODEL
// (src/cli/eval_<model>.cpp). Exit codes: 0 success, 1 a verification/comparison failed,
// 2 bad input (UsageError or InvalidParameter), 3 a numerical or I/O failure.
#pragma once
#include <boost/program_options.hpp>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/progress.h"
#include "core/rng.h"
#include "scene/scene.h"

namespace cohbench::cli {

namespace po = boost::program_options;

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitRuntime = 3;

/// Bad command line (unknown option, missing value): exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using Args = std::vector<std::string>;

struct Command {
  std::string name;
  std::string summary;
  std::function<int(const Args&)> run;  ///< args exclude the program and command name
};
bool register_command(Command c);
const std::vector<Command>& commands();

/// Options every command may offer. Which ones a command offers is chosen with the flags below.
struct CommonFlags {
  bool json = false;
  bool quick = false;
  std::string out;
  std::uint64_t seed = kDefaultSeed;
  std::string scene_file;
  std::vector<std::string> sets;
  bool help = false;
};
enum CommonOption : unsigned {
  kOptJson = 1u, kOptOut = 2u, kOptSeed = 4u, kOptQuick = 8u, kOptScene = 16u,
  kOptAll = 31u,
};

/// Builds and parses a command's options. `usage` is the synopsis line ("cohbench eval capillary
/// --D METRES [options]"), `description` a paragraph for --help.
class OptionParser {
 public:
  OptionParser(std::string usage, std::string description, CommonFlags& flags, unsigned common);
  po::options_description& options() { return specific_; }
  /// Adds a positional argument name (repeatable = -1 max count).
  void positional(const std::string& name, int max_count);
  /// Parses; throws UsageError on unknown options. Returns false if --help was given (help printed).
  bool parse(const Args& args, po::variables_map& vm);
  std::string help() const;

 private:
  std::string usage_, description_;
  CommonFlags& flags_;
  po::options_description specific_{"Options"};
  po::options_description common_{"Common options"};
  po::positional_options_description pos_;
};

/// The scene for a command: --scene file (if any) over the embedded default, then --set.
scene::Scene load_scene(const CommonFlags& flags, const std::string& default_scene);

/// Checks the value of a numeric option that sets the scene key `key` against that key's declared
/// range and unit (src/scene/keys_*.cpp), so that the CLI and the scene accept the same values; the
/// message names the option: "--oscillations = -1: must be in [1, inf)". Throws InvalidParameter
/// (exit 2). For a RealList key the range is that of every element.
void require_key_range(std::string_view option, double value, std::string_view key);

/// Parses an unsigned 64-bit integer option value (decimal digits only: boost's own conversion
/// would wrap "-1" to 2^64 - 1); throws InvalidParameter naming the option, the value and the range.
std::uint64_t parse_uint64_option(std::string_view option, const std::string& text);

/// A --threads N option: N in [0, hardware threads] (0 = the default), hardware threads from
/// std::thread::hardware_concurrency(); more threads than the machine has would only slow the run
/// down, so they are refused (InvalidParameter naming the option, the value and the range).
void require_threads_option(std::string_view option, int threads);

/// A path option written into JSON outputs must be valid UTF-8 (JSON text is UTF-8): refused
/// before any work otherwise (InvalidParameter naming the option).
void require_utf8_path(std::string_view option, const std::string& path);

/// The pair options of the kinetic eval models, checked with the ranges of
/// kinetic::relative_velocity_variance: --theta-i, --theta-j in [0, inf) m^2/s^2, --dof-i, --dof-j in (0, inf).
void require_pair_theta_options(double theta_i, double theta_j, double dof_i, double dof_j);

/// Prints one JSON object on stdout (indent 2).
void print_json(const Json& j);
/// Human output of a flat JSON object: "key = value" lines (nested values printed compactly).
void print_human(const Json& j);
/// print_json or print_human depending on flags.json.
void emit(const Json& j, const CommonFlags& flags);
/// A computed result must be finite: throws NumericalFailure (exit 3) naming the first number in
/// `j` (nested keys as "a.b[2]") that is infinite or NaN (JSON would print it as null), e.g. an
/// overflow of double precision, unless its top-level key is in `may_be_null` (quantities that are
/// not defined at this input, documented as null in the command's help). `what` names the command.
void require_finite_result(const Json& j, std::string_view what, std::initializer_list<std::string_view> may_be_null = {});

/// A progress sink drawing "label  45%  ETA 1m20s" on stderr when stderr is a terminal and
/// --json is off; silent otherwise.
class TtyProgress : public ProgressSink {
 public:
  explicit TtyProgress(bool enabled);
  ~TtyProgress() override;
  void update(double fraction, std::string_view label) override;
  void finish();
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
  double start_;
  double last_draw_ = -1;
  bool drawn_ = false;
};
/// True when stderr is a terminal and !json.
bool progress_wanted(const CommonFlags& flags);
/// True when --set KEY=... was given (a command's --quick defaults then yield to the user's value).
bool key_set_by_user(const CommonFlags& flags, const std::string& key);

/// Closest candidate by edit distance (for "did you mean"); "" if none is close.
std::string closest(const std::string& word, const std::vector<std::string>& candidates);

// ---- eval models -----------------------------------------------------------
struct EvalModel {
  std::string name;
  std::string summary;
  std::function<int(const Args&)> run;  ///< args after "eval NAME"
};
bool register_eval_model(EvalModel m);
const std::vector<EvalModel>& eval_models();

}  // namespace cohbench::cli

#define COHBENCH_CLI_CAT2(a, b) a##b
#define COHBENCH_CLI_CAT(a, b) COHBENCH_CLI_CAT2(a, b)
/// COHBENCH_COMMAND(verify, "verify", "run the verification suite") { ... return code; }  (args: `args`)
#define COHBENCH_COMMAND(SYMBOL, NAME, SUMMARY)                                                       \
  static int COHBENCH_CLI_CAT(cmd_, SYMBOL)(const ::cohbench::cli::Args& args);                       \
  [[maybe_unused]] static const bool COHBENCH_CLI_CAT(cmd_registered_, SYMBOL) =                      \
      ::cohbench::cli::register_command({NAME, SUMMARY, &COHBENCH_CLI_CAT(cmd_, SYMBOL)});             \
  static int COHBENCH_CLI_CAT(cmd_, SYMBOL)(const ::cohbench::cli::Args& args)
/// COHBENCH_EVAL_MODEL(capillary, "capillary", "capillary bridge force, Eqs. 2-7") { ... }  (args: `args`)
#define COHBENCH_EVAL_MODEL(SYMBOL, NAME, SUMMARY)                                                    \
  static int COHBENCH_CLI_CAT(eval_, SYMBOL)(const ::cohbench::cli::Args& args);                      \
  [[maybe_unused]] static const bool COHBENCH_CLI_CAT(eval_registered_, SYMBOL) =                     \
      ::cohbench::cli::register_eval_model({NAME, SUMMARY, &COHBENCH_CLI_CAT(eval_, SYMBOL)});         \
  static int COHBENCH_CLI_CAT(eval_, SYMBOL)(const ::cohbench::cli::Args& args)
