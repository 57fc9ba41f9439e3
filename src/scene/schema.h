// cohbench scene — key declarations (the schema).
//
// Each room declares its keys in its own file src/scene/keys_<room>.cpp by defining one
// function `void declare_<room>_keys(Schema&)`, listed in schema.cpp. A key belongs to one or
// more embedded scenes. Cross-key checks are added with Schema::add_check.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/validate.h"

namespace cohbench::scene {

class Scene;

enum class ValueType { Real, Integer, Boolean, Choice, Text, RealList };
using Value = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

struct KeySpec {
  std::string key;                    ///< "section.name"
  ValueType type = ValueType::Real;
  Value default_value;
  std::string unit;                   ///< SI unit, "-" for dimensionless
  std::string doc;                    ///< symbol and meaning, with the paper's reference
  Range range;                        ///< Real, Integer and every RealList element
  std::vector<std::string> choices;   ///< Choice
  std::size_t min_length = 1;         ///< RealList
  std::size_t max_length = 1000;      ///< RealList
  std::vector<std::string> scenes;    ///< embedded scenes that carry this key
};

class Schema {
 public:
  /// The one schema of the program (built on first use from every declare_*_keys).
  static const Schema& instance();

  KeySpec& add(KeySpec spec);
  // Convenience declarations. `scenes` is the list of embedded scenes carrying the key.
  void real(std::string key, double def, std::string unit, Range range, std::string doc,
            std::vector<std::string> scenes);
  void integer(std::string key, std::int64_t def, Range range, std::string doc,
               std::vector<std::string> scenes);
  void boolean(std::string key, bool def, std::string doc, std::vector<std::string> scenes);
  void choice(std::string key, std::string def, std::vector<std::string> choices, std::string doc,
              std::vector<std::string> scenes);
  void real_list(std::string key, std::vector<double> def, std::string unit, Range element_range,
                 std::size_t min_len, std::size_t max_len, std::string doc,
                 std::vector<std::string> scenes);
  /// A cross-key check run by Scene::validate(); throw InvalidParameter on violation.
  void add_check(std::function<void(const Scene&)> check);
  /// The check tau_decide <= tau_settle <= tau_max of a collision tracker's keys (in contact
  /// times; docs/theory-events.md), for the scenes that hold them.
  void add_event_time_check(std::string settle_key, std::string decide_key, std::string max_key);

  const std::vector<KeySpec>& specs() const { return specs_; }
  const KeySpec* find(std::string_view key) const;
  const std::vector<std::function<void(const Scene&)>>& checks() const { return checks_; }

 private:
  std::vector<KeySpec> specs_;
  std::vector<std::function<void(const Scene&)>> checks_;
};

/// Scene names, as used in KeySpec::scenes.
inline constexpr const char* kShearScene = "oscillating-shear";
inline constexpr const char* kRiserScene = "riser";

// One per room; defined in keys_<room>.cpp.
void declare_particle_keys(Schema&);
void declare_cohesion_keys(Schema&);
void declare_contact_keys(Schema&);
void declare_dem_keys(Schema&);
void declare_kinetic_keys(Schema&);
void declare_riser_keys(Schema&);
void declare_extraction_keys(Schema&);

}  // namespace cohbench::scene
