// `cohbench scene list | show NAME` — the embedded scenes and their effective values.
#include <iostream>

#include "cli/command.h"

namespace cohbench::cli {
namespace {

int scene_list(const Args& args) {
  CommonFlags f;
  OptionParser p("cohbench scene list [--json]", "List the embedded scenes.", f, kOptJson);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  Json j = Json::object();
  Json arr = Json::array();
  for (const auto& [n, d] : scene::embedded_scenes()) arr.push_back({{"name", n}, {"description", d}});
  j["scenes"] = arr;
  if (f.json) {
    print_json(j);
  } else {
    for (const auto& [n, d] : scene::embedded_scenes()) std::cout << n << "\n    " << d << "\n";
  }
  return kExitOk;
}

int scene_show(const Args& args) {
  CommonFlags f;
  OptionParser p("cohbench scene show NAME [--scene FILE.toml] [--set KEY=VALUE ...] [--json]",
                 "Print the effective scene (embedded defaults, then the file, then --set) as TOML,\n"
                 "with each key's unit and allowed range. The output can be edited and loaded with --scene.",
                 f, kOptJson | kOptScene);
  std::string name;
  p.options().add_options()("name", po::value<std::string>(&name), "scene name (positional)");
  p.positional("name", 1);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (name.empty() && f.scene_file.empty()) throw UsageError("scene show needs a NAME (see `cohbench scene list`)");
  if (name.empty()) name = scene::kShearScene;  // the file names its own base scene
  const scene::Scene sc = load_scene(f, name);
  if (f.json) {
    Json j = Json::object();
    j["scene"] = sc.name();
    Json keys = Json::object();
    for (const auto& k : sc.keys()) {
      const auto& v = sc.value(k);
      std::visit([&](const auto& x) { keys[k] = x; }, v);
    }
    j["keys"] = keys;
    print_json(j);
  } else {
    std::cout << sc.to_toml();
  }
  return kExitOk;
}

}  // namespace

COHBENCH_COMMAND(scene, "scene", "list the embedded scenes, show one as TOML (scene list | scene show NAME)") {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "Usage: cohbench scene list [--json]\n"
                 "       cohbench scene show NAME [--scene FILE.toml] [--set KEY=VALUE ...] [--json]\n\n"
                 "Scenes hold the paper's parameters as embedded defaults (Tables 1 and 3).\n";
    return args.empty() ? kExitBadInput : kExitOk;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "list") return scene_list(rest);
  if (args[0] == "show") return scene_show(rest);
  const std::string hint = closest(args[0], {"list", "show"});
  throw UsageError("unknown scene subcommand '" + args[0] + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                   " (see `cohbench scene --help`)");
}

}  // namespace cohbench::cli
