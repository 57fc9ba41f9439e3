// cohbench CLI — starting external programs (gnuplot) without a shell.
//
// This is the only place in cohbench that starts another program. A program is run from an
// argument vector with fork/execv: no command line is ever built from user text, so paths with
// quotes, spaces, `$( )`, newlines or non-ASCII bytes reach the program unchanged. The working
// directory is set in the child, so the parent's never changes.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cohbench::cli {

/// The executable `name` found on PATH (each PATH entry tried in order, as a shell would), or an
/// empty path when there is none. A name that contains '/' is returned as given if executable.
std::filesystem::path find_program(std::string_view name);

/// Runs `program` (a path, e.g. from find_program) with the arguments `args` (argv[1..]), in the
/// working directory `cwd` (empty: the caller's), stdin from /dev/null, stdout and stderr written to
/// `log` (replaced; empty: /dev/null; a relative path is the caller's). Waits for it. Returns its exit status; 128 + N when signal N ended it;
/// -1 when it could not be started (fork failed, or the child could not chdir/open/exec: status 127).
int run_program(const std::filesystem::path& program, const std::vector<std::string>& args,
                const std::filesystem::path& cwd, const std::filesystem::path& log = {});

/// gnuplot on PATH (empty when it is not installed).
const std::filesystem::path& gnuplot_program();

/// Runs `gnuplot SCRIPT` in `dir` (the script name relative to it), output to `log` (empty:
/// /dev/null). True when gnuplot is installed and exited 0.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& script, const std::filesystem::path& log = {},
                 const std::vector<std::string>& before_script = {});

}  // namespace cohbench::cli
