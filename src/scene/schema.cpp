#include "scene/schema.h"

#include "core/error.h"
#include "core/validate.h"
#include "scene/scene.h"

namespace cohbench::scene {

const Schema& Schema::instance() {
  static const Schema schema = [] {
    Schema s;
    declare_particle_keys(s);
    declare_cohesion_keys(s);
    declare_contact_keys(s);
    declare_dem_keys(s);
    declare_kinetic_keys(s);
    declare_riser_keys(s);
    declare_extraction_keys(s);
    return s;
  }();
  return schema;
}

KeySpec& Schema::add(KeySpec spec) {
  if (find(spec.key) != nullptr) throw std::logic_error("scene key declared twice: " + spec.key);
  if (spec.key.find('.') == std::string::npos)
    throw std::logic_error("scene key must be section.name: " + spec.key);
  specs_.push_back(std::move(spec));
  return specs_.back();
}

void Schema::real(std::string key, double def, std::string unit, Range range, std::string doc,
                  std::vector<std::string> scenes) {
  KeySpec k;
  k.key = std::move(key);
  k.type = ValueType::Real;
  k.default_value = def;
  k.unit = std::move(unit);
  k.range = range;
  k.doc = std::move(doc);
  k.scenes = std::move(scenes);
  add(std::move(k));
}

void Schema::integer(std::string key, std::int64_t def, Range range, std::string doc,
                     std::vector<std::string> scenes) {
  KeySpec k;
  k.key = std::move(key);
  k.type = ValueType::Integer;
  k.default_value = def;
  k.unit = "-";
  k.range = range;
  k.doc = std::move(doc);
  k.scenes = std::move(scenes);
  add(std::move(k));
}

void Schema::boolean(std::string key, bool def, std::string doc, std::vector<std::string> scenes) {
  KeySpec k;
  k.key = std::move(key);
  k.type = ValueType::Boolean;
  k.default_value = def;
  k.unit = "-";
  k.doc = std::move(doc);
  k.scenes = std::move(scenes);
  add(std::move(k));
}

void Schema::choice(std::string key, std::string def, std::vector<std::string> choices,
                    std::string doc, std::vector<std::string> scenes) {
  KeySpec k;
  k.key = std::move(key);
  k.type = ValueType::Choice;
  k.default_value = std::move(def);
  k.unit = "-";
  k.choices = std::move(choices);
  k.doc = std::move(doc);
  k.scenes = std::move(scenes);
  add(std::move(k));
}

void Schema::real_list(std::string key, std::vector<double> def, std::string unit,
                       Range element_range, std::size_t min_len, std::size_t max_len,
                       std::string doc, std::vector<std::string> scenes) {
  KeySpec k;
  k.key = std::move(key);
  k.type = ValueType::RealList;
  k.default_value = std::move(def);
  k.unit = std::move(unit);
  k.range = element_range;
  k.min_length = min_len;
  k.max_length = max_len;
  k.doc = std::move(doc);
  k.scenes = std::move(scenes);
  add(std::move(k));
}

void Schema::add_check(std::function<void(const Scene&)> check) { checks_.push_back(std::move(check)); }

void Schema::add_event_time_check(std::string settle_key, std::string decide_key, std::string max_key) {
  add_check([settle_key, decide_key, max_key](const Scene& sc) {
    if (!sc.has(max_key)) return;
    const double mx = sc.real(max_key), st = sc.real(settle_key), de = sc.real(decide_key);
    if (de > st)
      throw InvalidParameter("scene key " + decide_key + " = " + format_number(de) + ": must be <= " + settle_key + " = " +
                             format_number(st));
    if (mx < st)
      throw InvalidParameter("scene key " + max_key + " = " + format_number(mx) + ": must be >= " + settle_key + " = " +
                             format_number(st));
  });
}

const KeySpec* Schema::find(std::string_view key) const {
  for (const auto& s : specs_)
    if (s.key == key) return &s;
  return nullptr;
}

}  // namespace cohbench::scene
