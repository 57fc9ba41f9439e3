// `cohbench eval MODEL [options]` — evaluate one registered model at a point.
// Models register in src/cli/eval_<model>.cpp with COHBENCH_EVAL_MODEL.
#include <iostream>

#include "cli/command.h"

namespace cohbench::cli {

COHBENCH_COMMAND(eval, "eval", "evaluate one model at a point (eval --list shows the models)") {
  const bool list = !args.empty() && (args[0] == "--list" || args[0] == "list");
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || list) {
    bool json = false;
    for (const auto& a : args) json = json || a == "--json";
    if (list && json) {
      Json arr = Json::array();
      for (const auto& m : eval_models()) arr.push_back({{"name", m.name}, {"summary", m.summary}});
      print_json(Json{{"models", arr}});
      return kExitOk;
    }
    if (!list)
      std::cout << "Usage: cohbench eval MODEL [options]   (cohbench eval MODEL --help for its options)\n"
                   "       cohbench eval --list [--json]\n\nModels:\n";
    for (const auto& m : eval_models())
      std::cout << "  " << m.name << std::string(m.name.size() < 22 ? 22 - m.name.size() : 1, ' ') << m.summary << "\n";
    return args.empty() ? kExitBadInput : kExitOk;
  }
  std::vector<std::string> names;
  for (const auto& m : eval_models()) {
    names.push_back(m.name);
    if (m.name == args[0]) return m.run(Args(args.begin() + 1, args.end()));
  }
  const std::string hint = closest(args[0], names);
  throw UsageError("unknown model '" + args[0] + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                   " (see `cohbench eval --list`)");
}

}  // namespace cohbench::cli
