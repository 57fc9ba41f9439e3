// cohbench CLI — what a run folder is, and when a command may write into one (see run_folder.h).
#include "cli/run_folder.h"

#include <cctype>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json.h"
#include "dem/checkpoint.h"

namespace cohbench::cli {

namespace fs = std::filesystem;

std::string_view run_kind_command(RunKind k) {
  switch (k) {
    case RunKind::Shear: return "shear";
    case RunKind::RiserDem: return "riser-dem";
    case RunKind::Figure4: return "figure4";
    case RunKind::Extract: return "extract";
    case RunKind::RiserContinuum: return "riser-continuum";
    case RunKind::CollideSweep: return "collide --sweep";
    case RunKind::Verify: return "verify";
    case RunKind::UnknownCheckpoint: return "?";
    case RunKind::None: break;
  }
  return "";
}

namespace {

bool exists_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

/// The "format" of a JSON file, "" when it is unreadable or has none.
std::string json_format(const fs::path& p, bool* finished = nullptr) {
  try {
    const Json j = Json::parse(read_file(p));
    if (finished != nullptr) *finished = j.is_object() && j.value("finished", false);
    return j.is_object() ? j.value("format", std::string()) : std::string();
  } catch (const std::exception&) {
    return "";
  }
}

RunKind kind_of_format(const std::string& format) {
  if (format.rfind("cohbench-shear-", 0) == 0) return RunKind::Shear;
  if (format.rfind("cohbench-riser-dem-", 0) == 0) return RunKind::RiserDem;
  return RunKind::None;
}

}  // namespace

RunFolderContents inspect_run_folder(const fs::path& dir) {
  RunFolderContents c;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return c;
  const fs::path cp = dir / dem::kCheckpointFile, stats = dir / "stats.json", summary = dir / "summary.json";
  if (exists_file(cp)) {
    bool fin = false;
    const std::string format = json_format(cp, &fin);
    c.kind = kind_of_format(format);
    c.finished = fin && exists_file(stats) && exists_file(summary);
    if (c.kind == RunKind::None) {
      c.kind = RunKind::UnknownCheckpoint;
      c.description = "a checkpoint.json that is not a shear or riser-dem checkpoint" +
                      (format.empty() ? std::string(" (unreadable or without a format)") : " (format " + format + ")");
      return c;
    }
    c.description = std::string(c.finished ? "a finished " : "an unfinished ") + std::string(run_kind_command(c.kind)) +
                    " run (checkpoint.json" + (c.finished ? ", stats.json, summary.json)" : ")");
    return c;
  }
  if (exists_file(stats)) {  // a run whose checkpoint was removed: still another command's outputs
    const RunKind k = kind_of_format(json_format(stats));
    if (k != RunKind::None) {
      c.kind = k;
      c.finished = true;
      c.description = "the outputs of a " + std::string(run_kind_command(k)) + " run (stats.json)";
      return c;
    }
  }
  const auto marked = [&](RunKind k, const char* file) {
    if (!exists_file(dir / file)) return false;
    c.kind = k;
    c.finished = true;
    c.description = "the outputs of `cohbench " + std::string(run_kind_command(k)) + "` (" + file + ")";
    return true;
  };
  if (marked(RunKind::Figure4, "figure4.json") || marked(RunKind::Extract, "extract.json") ||
      marked(RunKind::Extract, "continuum_inputs.csv") || marked(RunKind::RiserContinuum, "riser_continuum_sweep.csv") ||
      marked(RunKind::CollideSweep, "collide_sweep.csv"))
    return c;
  if (exists_file(dir / "report.md")) {  // verify: report.md beside case folders holding checks.csv
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_directory() && exists_file(e.path() / "checks.csv")) {
        c.kind = RunKind::Verify;
        c.finished = true;
        c.description = "the outputs of `cohbench verify` (report.md)";
        return c;
      }
  }
  return c;
}

void claim_run_folder(const fs::path& dir, RunKind writer, bool overwrite, std::string_view option,
                      std::string_view resume_hint) {
  std::error_code ec;
  const std::string name = dir.string();
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InvalidParameter(std::string(option) + " = " + name + ": exists and is not a folder");
  const RunFolderContents c = inspect_run_folder(dir);
  if (c.kind == RunKind::None) return;
  const bool checkpointed_writer = writer == RunKind::Shear || writer == RunKind::RiserDem;
  if (c.kind == writer && !checkpointed_writer) return;  // regenerated outputs of the same command
  if (overwrite) {
    for (const char* f : {dem::kCheckpointFile, "stats.json", "summary.json"}) fs::remove(dir / f, ec);
    return;
  }
  std::string msg = std::string(option) + " = " + name + ": the folder holds " + c.description + "; ";
  if (c.kind == writer && !c.finished && !resume_hint.empty())
    msg += "continue it with `cohbench " + std::string(run_kind_command(writer)) + " " + std::string(resume_hint) + " " +
           shell_quote_for_display(name) + "`, or pass --overwrite to start a new run there";
  else
    msg += "give another folder, or pass --overwrite to replace it";
  throw InvalidParameter(msg);
}

std::string shell_quote_for_display(const std::string& text) {
  bool plain = !text.empty();
  for (char ch : text)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '/' || ch == '.' || ch == '_' || ch == '-' || ch == '+' ||
          ch == ':' || ch == ','))
      plain = false;
  if (plain) return text;
  std::string q = "'";
  for (char ch : text) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

}  // namespace cohbench::cli
