// cohbench CLI — what a run folder is, and when a command may write into one.
//
// The one rule for every command that writes a folder (docs/conventions.md, "Run folders"):
//   * a folder that does not exist, is empty, or holds no cohbench run may be written;
//   * a folder that holds the outputs of ANOTHER command (a shear run, a riser-dem run, a figure4,
//     extract, riser-continuum, collide --sweep or verify output) is refused (exit 2, naming the
//     folder and what it holds);
//   * a folder that holds a checkpointed run (shear, riser-dem) of the same command, finished or
//     not, is refused too: an unfinished one is continued with `--resume DIR`, and neither is
//     ever replaced silently;
//   * rerunning a command whose outputs are regenerated from its inputs (extract, riser-continuum,
//     collide --sweep, verify, figure4, which reuses its own DEM runs) into its own folder is allowed;
//   * `--overwrite` lifts the refusal: the previous run's marker files (checkpoint.json, stats.json,
//     summary.json) are removed first, so that the folder never mixes two runs.
// A path that exists and is not a folder is refused (exit 2).
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

namespace cohbench::cli {

enum class RunKind { None, Shear, RiserDem, Figure4, Extract, RiserContinuum, CollideSweep, Verify, UnknownCheckpoint };

/// The command that writes a folder of this kind ("shear", "riser-dem", ...).
std::string_view run_kind_command(RunKind k);

struct RunFolderContents {
  RunKind kind = RunKind::None;
  bool finished = false;       ///< checkpointed kinds: the checkpoint says finished and stats.json, summary.json exist
  std::string description;     ///< "an unfinished shear run (checkpoint.json at t = 0.002 s)"
};

/// What `dir` holds, from its marker files: checkpoint.json (its "format": shear or riser-dem, and
/// "finished"), stats.json (its "format"), figure4.json, extract.json or continuum_inputs.csv,
/// riser_continuum_sweep.csv, collide_sweep.csv, report.md beside case folders (verify).
RunFolderContents inspect_run_folder(const std::filesystem::path& dir);

/// Applies the rule above for `writer` writing into `dir` (named by `option`, e.g. "--out").
/// `resume_hint` is the option that continues an unfinished run of `writer` ("--resume"), empty if
/// the command has none. Throws InvalidParameter (exit 2) when refused; with `overwrite` it removes
/// the previous run's marker files and returns.
void claim_run_folder(const std::filesystem::path& dir, RunKind writer, bool overwrite, std::string_view option = "--out",
                      std::string_view resume_hint = {});

/// The help line of --overwrite (one wording for every command).
inline constexpr const char* kOverwriteHelp =
    "write into DIR even if it holds another run (finished, unfinished or of another command): "
    "its checkpoint.json, stats.json and summary.json are removed first";

/// Quotes `text` for display in a shell command the user may copy ('...' with ' as '\''); used
/// only in messages, never to run anything.
std::string shell_quote_for_display(const std::string& text);

}  // namespace cohbench::cli
