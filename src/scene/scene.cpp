#include "scene/scene.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <toml.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace cohbench::scene {
namespace {

const std::vector<std::pair<std::string, std::string>> kScenes = {
    {kShearScene,
     "DEM of oscillating shear flow of cohesive particles (Table 1; Sec. 2.1.1-2.1.2)"},
    {kRiserScene,
     "Unbounded gas-solid riser, continuum and DEM (Table 1 particles, Table 3 gas/geometry; Sec. 2.2)"},
};

std::string type_name(const KeySpec& s) {
  switch (s.type) {
    case ValueType::Real: return "a real number";
    case ValueType::Integer: return "an integer";
    case ValueType::Boolean: return "a boolean (true/false)";
    case ValueType::Choice: {
      std::string out = "one of {";
      for (std::size_t i = 0; i < s.choices.size(); ++i) out += (i ? ", " : "") + s.choices[i];
      return out + "}";
    }
    case ValueType::Text: return "a string";
    case ValueType::RealList: return "a list of real numbers [a, b, ...]";
  }
  throw std::logic_error("unhandled ValueType");
}

/// A real as TOML text that reads back to the same double: format_number's shortest form, except
/// that a value printed as a bare integer of 16+ digits (to_chars picks the fixed form when it is
/// no longer than the scientific one) is written in scientific form — TOML would read the bare
/// digits as an integer, which overflows int64 beyond 9.2e18 and is inexact beyond 2^53.
std::string toml_real(double x) {
  std::string s = format_number(x);
  if (s.find_first_of(".eEn") == std::string::npos && std::fabs(x) >= 1e15) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
    s.assign(buf, res.ptr);
  }
  return s;
}

std::string value_text(const Value& v) {
  struct V {
    std::string operator()(double x) const { return toml_real(x); }
    std::string operator()(std::int64_t x) const { return std::to_string(x); }
    std::string operator()(bool x) const { return x ? "true" : "false"; }
    std::string operator()(const std::string& x) const { return "\"" + x + "\""; }
    std::string operator()(const std::vector<double>& x) const {
      std::string s = "[";
      for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + toml_real(x[i]);
      return s + "]";
    }
  };
  return std::visit(V{}, v);
}

[[noreturn]] void fail(const KeySpec& s, const std::string& val, std::string_view origin,
                       const std::string& what) {
  std::string msg = "scene key " + s.key + " = " + val;
  if (!origin.empty()) msg += " (from " + std::string(origin) + ")";
  msg += ": " + what;
  throw InvalidParameter(msg);
}

std::string range_text(const KeySpec& s) {
  std::string r = "must be in " + s.range.to_string();
  if (!s.unit.empty() && s.unit != "-") r += " " + s.unit;
  return r;
}

/// Validates a value against its spec (type already right).
void check_value(const KeySpec& s, const Value& v, std::string_view origin) {
  switch (s.type) {
    case ValueType::Real: {
      const double x = std::get<double>(v);
      if (!s.range.contains(x)) fail(s, value_text(v), origin, range_text(s));
      break;
    }
    case ValueType::Integer: {
      const auto x = static_cast<double>(std::get<std::int64_t>(v));
      if (!s.range.contains(x)) fail(s, value_text(v), origin, range_text(s));
      break;
    }
    case ValueType::Boolean:
    case ValueType::Text: break;
    case ValueType::Choice: {
      const auto& x = std::get<std::string>(v);
      if (std::find(s.choices.begin(), s.choices.end(), x) == s.choices.end())
        fail(s, value_text(v), origin, "must be " + type_name(s));
      break;
    }
    case ValueType::RealList: {
      const auto& xs = std::get<std::vector<double>>(v);
      if (xs.size() < s.min_length || xs.size() > s.max_length)
        fail(s, value_text(v), origin,
             "must have between " + std::to_string(s.min_length) + " and " + std::to_string(s.max_length) + " elements");
      for (double x : xs)
        if (!s.range.contains(x)) fail(s, value_text(v), origin, "every element " + range_text(s));
      break;
    }
  }
}

bool parse_real(std::string_view text, double& out) {
  std::string t(text);
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
  std::size_t b = 0;
  while (b < t.size() && std::isspace(static_cast<unsigned char>(t[b]))) ++b;
  t = t.substr(b);
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

/// TOML documents must be valid UTF-8 without control characters other than tab, LF and CR
/// (TOML 1.0, "Spec"). Checked before parsing: besides giving a clear message with the line, this
/// keeps malformed bytes away from toml11 3.7, whose literal-string parser reads past the end of
/// its buffer on invalid UTF-8 (found by fuzz/fuzz_scene.cpp).
void require_toml_text(std::string_view text, std::string_view origin) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    auto bad = [&](const char* what) {
      throw InvalidParameter("scene file " + std::string(origin) + ":" + std::to_string(line) + ": byte " +
                             std::to_string(i + 1) + " is " + what + " (a TOML file must be UTF-8 text)");
    };
    if (c == '\n') ++line;
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) bad("a control character");
      ++i;
      continue;
    }
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if ((c & 0xE0) == 0xC0) { len = 2; cp = c & 0x1F; }
    else if ((c & 0xF0) == 0xE0) { len = 3; cp = c & 0x0F; }
    else if ((c & 0xF8) == 0xF0) { len = 4; cp = c & 0x07; }
    else bad("not valid UTF-8");
    if (i + len > text.size()) bad("a truncated UTF-8 sequence");
    for (std::size_t k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      if ((cc & 0xC0) != 0x80) bad("not valid UTF-8");
      cp = (cp << 6) | (cc & 0x3F);
    }
    const std::uint32_t min_cp = len == 2 ? 0x80 : len == 3 ? 0x800 : 0x10000;
    if (cp < min_cp || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) bad("not valid UTF-8");
    i += len;
  }
}

toml::value parse_toml_document(std::string_view text, std::string_view origin) {
  require_toml_text(text, origin);
  try {
    std::istringstream in{std::string(text)};
    return toml::parse(in, std::string(origin));
  } catch (const toml::exception& e) {
    const auto line = e.location().line();
    throw InvalidParameter("scene file " + std::string(origin) + (line > 0 ? ":" + std::to_string(line) : "") +
                           ": malformed TOML: " + std::string(e.what()));
  } catch (const std::exception& e) {
    throw InvalidParameter("scene file " + std::string(origin) + ": malformed TOML: " + std::string(e.what()));
  }
}

}  // namespace

Value parse_value(const KeySpec& s, std::string_view raw, std::string_view origin) {
  const std::string text = trim(raw);
  switch (s.type) {
    case ValueType::Real: {
      double x = 0;
      if (!parse_real(text, x)) fail(s, "'" + text + "'", origin, "must be " + type_name(s));
      return x;
    }
    case ValueType::Integer: {
      double x = 0;
      if (!parse_real(text, x) || x != std::floor(x) || std::fabs(x) > 9.0e15)
        fail(s, "'" + text + "'", origin, "must be " + type_name(s));
      return static_cast<std::int64_t>(x);
    }
    case ValueType::Boolean: {
      if (text == "true" || text == "on" || text == "yes" || text == "1") return true;
      if (text == "false" || text == "off" || text == "no" || text == "0") return false;
      fail(s, "'" + text + "'", origin, "must be " + type_name(s));
    }
    case ValueType::Choice:
    case ValueType::Text: {
      std::string t = text;
      if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
      return t;
    }
    case ValueType::RealList: {
      std::string t = text;
      if (!t.empty() && t.front() == '[') {
        if (t.back() != ']') fail(s, "'" + text + "'", origin, "must be " + type_name(s));
        t = t.substr(1, t.size() - 2);
      }
      std::vector<double> xs;
      if (trim(t).empty()) return xs;
      std::size_t start = 0;
      while (true) {
        const auto comma = t.find(',', start);
        const std::string item = t.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        double x = 0;
        if (!parse_real(item, x)) fail(s, "'" + text + "'", origin, "must be " + type_name(s));
        xs.push_back(x);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      return xs;
    }
  }
  throw std::logic_error("unhandled ValueType");
}

Scene Scene::embedded(std::string_view name) {
  bool known = false;
  for (const auto& [n, d] : kScenes) known = known || n == name;
  if (!known) {
    std::string list;
    for (const auto& [n, d] : kScenes) list += (list.empty() ? "" : ", ") + n;
    throw InvalidParameter("scene '" + std::string(name) + "': unknown (known scenes: " + list + ")");
  }
  Scene sc;
  sc.name_ = std::string(name);
  for (const auto& s : Schema::instance().specs()) {
    if (std::find(s.scenes.begin(), s.scenes.end(), name) == s.scenes.end()) continue;
    sc.specs_.push_back(&s);
    sc.values_.emplace(s.key, s.default_value);
  }
  return sc;
}

bool Scene::has(std::string_view key) const { return values_.find(key) != values_.end(); }

const KeySpec& Scene::spec(std::string_view key) const {
  for (const auto* s : specs_)
    if (s->key == key) return *s;
  throw InvalidParameter("scene key " + std::string(key) + ": not part of scene '" + name_ + "'");
}

const Value& Scene::value(std::string_view key) const {
  const auto it = values_.find(key);
  if (it == values_.end())
    throw InvalidParameter("scene key " + std::string(key) + ": not part of scene '" + name_ + "'");
  return it->second;
}

double Scene::real(std::string_view key) const {
  const Value& v = value(key);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::get<double>(v);
}
std::int64_t Scene::integer(std::string_view key) const { return std::get<std::int64_t>(value(key)); }
bool Scene::boolean(std::string_view key) const { return std::get<bool>(value(key)); }
const std::string& Scene::choice(std::string_view key) const { return std::get<std::string>(value(key)); }
const std::vector<double>& Scene::reals(std::string_view key) const {
  return std::get<std::vector<double>>(value(key));
}

void Scene::set(std::string_view key, const Value& v, std::string_view origin) {
  const auto it = values_.find(key);
  if (it == values_.end()) {
    // Suggest keys sharing the last component or the section.
    std::string hint;
    const std::string k(key);
    const auto dot = k.rfind('.');
    const std::string tail = dot == std::string::npos ? k : k.substr(dot + 1);
    for (const auto* s : specs_)
      if (s->key.size() >= tail.size() && s->key.compare(s->key.size() - tail.size(), tail.size(), tail) == 0)
        hint += (hint.empty() ? "" : ", ") + s->key;
    std::string msg = "scene key " + k;
    if (!origin.empty()) msg += " (from " + std::string(origin) + ")";
    msg += ": unknown key for scene '" + name_ + "'";
    msg += hint.empty() ? " (`cohbench scene show " + name_ + "` lists the keys)" : "; did you mean " + hint + "?";
    throw InvalidParameter(msg);
  }
  const KeySpec& s = spec(key);
  Value val = v;
  // Accept an integer for a real key and a real with integral value for an integer key.
  if (s.type == ValueType::Real && std::holds_alternative<std::int64_t>(val))
    val = static_cast<double>(std::get<std::int64_t>(val));
  if (s.type == ValueType::Integer && std::holds_alternative<double>(val)) {
    const double x = std::get<double>(val);
    if (x != std::floor(x) || std::fabs(x) > 9.0e15) fail(s, value_text(val), origin, "must be " + type_name(s));
    val = static_cast<std::int64_t>(x);
  }
  const bool type_ok = (s.type == ValueType::Real && std::holds_alternative<double>(val)) ||
                       (s.type == ValueType::Integer && std::holds_alternative<std::int64_t>(val)) ||
                       (s.type == ValueType::Boolean && std::holds_alternative<bool>(val)) ||
                       ((s.type == ValueType::Choice || s.type == ValueType::Text) &&
                        std::holds_alternative<std::string>(val)) ||
                       (s.type == ValueType::RealList && std::holds_alternative<std::vector<double>>(val));
  if (!type_ok) fail(s, value_text(val), origin, "must be " + type_name(s));
  check_value(s, val, origin);
  it->second = std::move(val);
}

void Scene::set_from_assignment(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InvalidParameter("--set '" + std::string(assignment) + "': must have the form key=value");
  const std::string key = trim(assignment.substr(0, eq));
  if (!has(key)) set(key, Value{0.0}, "--set");  // throws "unknown key" with hints
  set(key, parse_value(spec(key), assignment.substr(eq + 1), "--set"), "--set");
}

void Scene::apply_toml(std::string_view text, std::string_view origin) {
  const toml::value doc = parse_toml_document(text, origin);
  auto where = [&](const toml::value& v) {
    return std::string(origin) + ":" + std::to_string(v.location().line());
  };
  if (!doc.is_table()) throw InvalidParameter("scene file " + std::string(origin) + ": top level must be a table");
  for (const auto& [section, body] : doc.as_table()) {
    if (section == "scene") {
      if (!body.is_string() || body.as_string().str != name_)
        throw InvalidParameter("scene file " + where(body) + ": scene = " + toml::format(body) +
                               " does not match the scene being loaded ('" + name_ + "')");
      continue;
    }
    if (!body.is_table())
      throw InvalidParameter("scene file " + where(body) + ": '" + section +
                             "' must be a [section] table of keys (e.g. [particle])");
    for (const auto& [name, v] : body.as_table()) {
      const std::string key = section + "." + name;
      const std::string org = where(v);
      if (!has(key)) set(key, Value{0.0}, org);  // throws unknown-key error with line
      const KeySpec& s = spec(key);
      Value val;
      if (v.is_floating()) val = static_cast<double>(v.as_floating());
      else if (v.is_integer()) val = static_cast<std::int64_t>(v.as_integer());
      else if (v.is_boolean()) val = v.as_boolean();
      else if (v.is_string()) val = v.as_string().str;
      else if (v.is_array()) {
        std::vector<double> xs;
        for (const auto& e : v.as_array()) {
          if (e.is_floating()) xs.push_back(e.as_floating());
          else if (e.is_integer()) xs.push_back(static_cast<double>(e.as_integer()));
          else fail(s, toml::format(v), org, "must be " + type_name(s));
        }
        val = xs;
      } else {
        fail(s, toml::format(v), org, "must be " + type_name(s));
      }
      set(key, val, org);
    }
  }
}

void Scene::apply_toml_file(const std::filesystem::path& path) { apply_toml(read_file(path), path.string()); }

void Scene::validate() const {
  for (const auto& check : Schema::instance().checks()) check(*this);
}

std::vector<std::string> Scene::keys() const {
  std::vector<std::string> out;
  for (const auto* s : specs_) out.push_back(s->key);
  return out;
}

std::string Scene::to_toml() const {
  std::ostringstream os;
  os << "# cohbench scene (effective values; SI units)\n";
  os << "scene = \"" << name_ << "\"\n";
  std::string section;
  for (const auto* s : specs_) {
    const auto dot = s->key.find('.');
    const std::string sec = s->key.substr(0, dot);
    if (sec != section) {
      section = sec;
      os << "\n[" << section << "]\n";
    }
    os << "# " << s->doc;
    if (!s->unit.empty() && s->unit != "-") os << " [" << s->unit << "]";
    if (s->type == ValueType::Real || s->type == ValueType::Integer || s->type == ValueType::RealList)
      os << " range " << s->range.to_string();
    if (s->type == ValueType::Choice) os << " " << type_name(*s);
    os << "\n" << s->key.substr(dot + 1) << " = " << value_text(values_.at(s->key)) << "\n";
  }
  return os.str();
}

std::vector<std::pair<std::string, std::string>> embedded_scenes() { return kScenes; }

Scene load_scene(std::string_view default_name, const std::filesystem::path& file,
                 const std::vector<std::string>& assignments) {
  std::string base(default_name);
  std::string text;
  if (!file.empty()) {
    text = read_file(file);
    // Peek at a top-level `scene = "..."` to choose the base scene.
    const toml::value doc = parse_toml_document(text, file.string());
    if (doc.is_table() && doc.contains("scene")) {
      const auto& s = doc.at("scene");
      if (!s.is_string())
        throw InvalidParameter("scene file " + file.string() + ":" + std::to_string(s.location().line()) +
                               ": scene must be a string naming an embedded scene");
      base = s.as_string().str;
    }
  }
  Scene sc = Scene::embedded(base);
  if (!file.empty()) sc.apply_toml(text, file.string());
  for (const auto& a : assignments) sc.set_from_assignment(a);
  sc.validate();
  return sc;
}

}  // namespace cohbench::scene
