// cohbench scene — the typed, range-checked parameter set every command runs from.
//
// A scene is a named set of keys "section.key" (e.g. "particle.youngs_modulus"), each with a
// type, an SI unit, a default (the paper's value) and an allowed range or set of choices. The
// embedded scenes are `oscillating-shear` (Table 1) and `riser` (Table 1 + Table 3). A scene can
// be loaded from TOML (`--scene FILE.toml`, optionally naming its base scene with a top-level
// `scene = "riser"`) and overridden key by key (`--set key=value`). Every value is validated on
// entry: an unknown key, a wrong type or an out-of-range value throws InvalidParameter naming
// the key, the value, where it came from (file:line or --set) and the allowed range or form.
//
// Keys are declared per room in src/scene/keys_<room>.cpp (see schema.h); this file knows no
// physics.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "scene/schema.h"

namespace cohbench::scene {

class Scene {
 public:
  /// The embedded scene `name` with its defaults; throws InvalidParameter listing the known names.
  static Scene embedded(std::string_view name);

  const std::string& name() const { return name_; }
  bool has(std::string_view key) const;

  double real(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  const std::string& choice(std::string_view key) const;  ///< Choice and Text keys
  const std::vector<double>& reals(std::string_view key) const;
  const Value& value(std::string_view key) const;
  const KeySpec& spec(std::string_view key) const;

  /// Validated assignment; `origin` is used in the error message ("--set", "file.toml:12").
  void set(std::string_view key, const Value& v, std::string_view origin = "code");
  /// Parses "key=value" (as given to --set) according to the key's type and sets it.
  void set_from_assignment(std::string_view assignment);
  /// Applies a TOML document (sections = tables). Unknown keys and type errors name the line.
  void apply_toml(std::string_view text, std::string_view origin);
  void apply_toml_file(const std::filesystem::path& path);
  /// Checks relations between keys (e.g. equal lengths of protocol lists); throws InvalidParameter.
  void validate() const;

  /// The effective scene as TOML (with units and ranges as comments); re-loadable.
  std::string to_toml() const;
  /// Keys in declaration order.
  std::vector<std::string> keys() const;

 private:
  std::string name_;
  std::vector<const KeySpec*> specs_;              // declaration order
  std::map<std::string, Value, std::less<>> values_;
};

/// Names of the embedded scenes with a one-line description each.
std::vector<std::pair<std::string, std::string>> embedded_scenes();

/// Loads a scene for a command: the file's `scene = "..."` (or default_name) as the base, the file
/// applied on top, then each --set assignment, then validate(). `file` may be empty.
Scene load_scene(std::string_view default_name, const std::filesystem::path& file,
                 const std::vector<std::string>& assignments);

/// Parses a value in --set syntax for the spec's type (exposed for the fuzzer and tests).
Value parse_value(const KeySpec& spec, std::string_view text, std::string_view origin);

}  // namespace cohbench::scene
