// `cohbench reference list | regenerate` — the one documented way to (re)make reference-data/.
#include <algorithm>
#include <iostream>
#include <regex>

#include "cli/command.h"
#include "core/error.h"
#include "verify/reference.h"

namespace cohbench::cli {

COHBENCH_COMMAND(reference, "reference", "list or regenerate the reference-data files") {
  CommonFlags f;
  OptionParser p("cohbench reference (list | regenerate) [--only REGEX] [--all] [--out DIR] [--json]",
                 "regenerate runs the registered generators and writes <out>/<name>.csv (default\n"
                 "reference-data/) atomically, with provenance (command, commit, date). Long generators\n"
                 "(e.g. the full DEM ensemble) run only with --all.",
                 f, kOptJson | kOptOut);
  std::string action, only;
  bool all = false;
  p.options().add_options()("action", po::value<std::string>(&action), "list | regenerate")(
      "only", po::value<std::string>(&only)->value_name("REGEX"), "generators whose name matches")(
      "all", po::bool_switch(&all), "include long-running generators");
  p.positional("action", 1);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (action != "list" && action != "regenerate")
    throw UsageError("reference needs an action: list | regenerate (got '" + action + "')");
  std::regex re;
  try {
    re = std::regex(only.empty() ? ".*" : only);
  } catch (const std::regex_error&) {
    throw InvalidParameter("--only = '" + only + "': must be a valid regular expression");
  }
  const auto generators = verify::registered_references();
  if (!only.empty() &&
      std::none_of(generators.begin(), generators.end(), [&](const auto& g) { return std::regex_search(g.name, re); }))
    throw InvalidParameter("--only = '" + only + "': matches no reference generator (see `cohbench reference list`)");
  const std::string out = f.out.empty() ? std::string(COHBENCH_SOURCE_DIR) + "/reference-data" : f.out;
  Json j{{"generators", Json::array()}};
  for (const auto& g : verify::registered_references()) {
    if (!std::regex_search(g.name, re)) continue;
    Json e{{"name", g.name}, {"description", g.description}, {"long_running", g.long_running}};
    if (action == "regenerate" && (all || !g.long_running)) {
      TtyProgress prog(progress_wanted(f));
      Table t = g.generate(&prog);
      prog.finish();
      t.stamp_provenance("cohbench reference regenerate --only '^" + g.name + "$'" + (g.long_running ? " --all" : ""));
      const std::string path = out + "/" + g.name + ".csv";
      t.write(path);
      e["written"] = path;
      if (!f.json) std::cout << "wrote " << path << " (" << t.rows.size() << " rows)\n";
    } else if (!f.json) {
      std::cout << g.name << (g.long_running ? " [long]" : "") << "\n    " << g.description << "\n";
    }
    j["generators"].push_back(e);
  }
  if (f.json) print_json(j);
  return kExitOk;
}

}  // namespace cohbench::cli
