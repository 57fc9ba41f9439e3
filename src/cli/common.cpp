#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <thread>

#include "cli/command.h"
#include "core/error.h"
#include "core/validate.h"
#include "scene/schema.h"

namespace cohbench::cli {
namespace {
std::vector<Command>& command_storage() {
  static std::vector<Command> c;
  return c;
}
std::vector<EvalModel>& eval_storage() {
  static std::vector<EvalModel> m;
  return m;
}
double now_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

bool register_command(Command c) {
  command_storage().push_back(std::move(c));
  std::sort(command_storage().begin(), command_storage().end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  return true;
}
const std::vector<Command>& commands() { return command_storage(); }

bool register_eval_model(EvalModel m) {
  eval_storage().push_back(std::move(m));
  std::sort(eval_storage().begin(), eval_storage().end(),
            [](const EvalModel& a, const EvalModel& b) { return a.name < b.name; });
  return true;
}
const std::vector<EvalModel>& eval_models() { return eval_storage(); }

OptionParser::OptionParser(std::string usage, std::string description, CommonFlags& flags, unsigned common)
    : usage_(std::move(usage)), description_(std::move(description)), flags_(flags) {
  auto add = common_.add_options();
  add("help,h", po::bool_switch(&flags_.help), "print this help and exit");
  if (common & kOptJson) add("json", po::bool_switch(&flags_.json), "print one machine-readable JSON object on stdout");
  // An empty --out or --scene would read as "not given" (commands test .empty()): refused instead.
  const auto non_empty = [](const char* option, const char* what) {
    return [option, what](const std::string& v) { require(!v.empty(), option, "(empty)", what); };
  };
  if (common & kOptOut)
    add("out",
        po::value<std::string>(&flags_.out)->value_name("DIR")->notifier([non_empty](const std::string& v) {
          non_empty("--out", "must name a directory")(v);
          require_utf8_path("--out", v);
        }),
        "directory for output files");
  if (common & kOptSeed)
    add("seed",
        po::value<std::string>()->value_name("S")->notifier(
            [&seed = flags_.seed](const std::string& text) { seed = parse_uint64_option("--seed", text); }),
        "random seed (64-bit unsigned integer)");
  if (common & kOptQuick) add("quick", po::bool_switch(&flags_.quick), "reduced, fast variant (CI)");
  if (common & kOptScene) {
    add("scene",
        po::value<std::string>(&flags_.scene_file)->value_name("FILE.toml")->notifier(non_empty("--scene", "must name a TOML file")),
        "load a scene file (TOML) over the embedded defaults");
    add("set", po::value<std::vector<std::string>>(&flags_.sets)->composing()->value_name("KEY=VALUE"),
        "override one scene key (repeatable); `cohbench scene show NAME` lists the keys");
  }
}

void OptionParser::positional(const std::string& name, int max_count) { pos_.add(name.c_str(), max_count); }

bool OptionParser::parse(const Args& args, po::variables_map& vm) {
  po::options_description all;
  all.add(specific_).add(common_);
  try {
    const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    po::store(po::command_line_parser(args).options(all).positional(pos_).style(style).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(std::string(e.what()) + " (see `" + usage_.substr(0, usage_.find(" [")) + " --help`)");
  }
  if (flags_.help) {
    std::cout << help();
    return false;
  }
  return true;
}

std::string OptionParser::help() const {
  std::ostringstream os;
  os << "Usage: " << usage_ << "\n\n" << description_ << "\n\n";
  if (!specific_.options().empty()) os << specific_ << "\n";
  os << common_ << "\nExit codes: 0 success, 1 a check failed, 2 bad input, 3 numerical or I/O failure.\n";
  return os.str();
}

scene::Scene load_scene(const CommonFlags& flags, const std::string& default_scene) {
  return scene::load_scene(default_scene, flags.scene_file, flags.sets);
}

void require_key_range(std::string_view option, double value, std::string_view key) {
  const scene::KeySpec* spec = scene::Schema::instance().find(key);
  if (spec == nullptr) throw std::logic_error("require_key_range: no scene key " + std::string(key));
  require_in_range(option, value, spec->range, spec->unit == "-" ? "" : spec->unit);
}

std::uint64_t parse_uint64_option(std::string_view option, const std::string& text) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  // from_chars takes no sign, no blanks and no "0x": exactly the decimal digits of a value in range.
  if (text.empty() || ec != std::errc() || ptr != end)
    require(false, option, text.empty() ? "(empty)" : text, "must be an integer in [0, 18446744073709551615]");
  return v;
}

void require_threads_option(std::string_view option, int threads) {
  const unsigned hw = std::thread::hardware_concurrency();
  const int max_threads = hw == 0 ? 4096 : static_cast<int>(hw);
  require_in_range(option, threads, Range::at_least(0));
  if (threads > max_threads)  // refused, not capped: the user asked for something the machine cannot give
    require_in_range(option, threads, Range::closed(0, max_threads),
                     "(0 = default; at most the " + std::to_string(max_threads) + " hardware threads of this machine)");
}

void require_utf8_path(std::string_view option, const std::string& path) {
  // Well-formed UTF-8 (RFC 3629): no overlong forms, no surrogates, nothing above U+10FFFF.
  const auto* s = reinterpret_cast<const unsigned char*>(path.data());
  const std::size_t n = path.size();
  bool ok = true;
  for (std::size_t i = 0; i < n && ok;) {
    const unsigned c = s[i];
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;
    if (c < 0x80) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c >= 0xE0 && c <= 0xEF) { len = 3; if (c == 0xE0) lo = 0xA0; if (c == 0xED) hi = 0x9F; }
    else if (c >= 0xF0 && c <= 0xF4) { len = 4; if (c == 0xF0) lo = 0x90; if (c == 0xF4) hi = 0x8F; }
    else { ok = false; break; }
    if (i + len > n) { ok = false; break; }
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned b = s[i + k];
      if (b < (k == 1 ? lo : 0x80u) || b > (k == 1 ? hi : 0xBFu)) ok = false;
    }
    i += len;
  }
  if (!ok) throw InvalidParameter(std::string(option) + ": the path is not valid UTF-8 (the JSON outputs record it, and JSON text is UTF-8)");
}

void require_pair_theta_options(double theta_i, double theta_j, double dof_i, double dof_j) {
  require_in_range("--theta-i", theta_i, Range::non_negative(), "m^2/s^2");
  require_in_range("--theta-j", theta_j, Range::non_negative(), "m^2/s^2");
  require_in_range("--dof-i", dof_i, Range::positive());
  require_in_range("--dof-j", dof_j, Range::positive());
}

void print_json(const Json& j) { std::cout << j.dump(2) << std::endl; }

void print_human(const Json& j) {
  if (!j.is_object()) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::size_t w = 0;
  for (auto it = j.begin(); it != j.end(); ++it) w = std::max(w, it.key().size());
  for (auto it = j.begin(); it != j.end(); ++it) {
    std::cout << it.key() << std::string(w - it.key().size(), ' ') << " = ";
    if (it->is_string()) std::cout << it->get<std::string>();
    else std::cout << it->dump();
    std::cout << "\n";
  }
}

namespace {
void check_finite(const Json& j, const std::string& name, std::string_view what) {
  if (j.is_number_float()) {
    const double x = j.get<double>();
    if (!std::isfinite(x))
      throw NumericalFailure(std::string(what) + ": " + name + " = " + format_number(x) +
                             " is not a finite number (the inputs overflow double precision or leave the "
                             "model's domain); no result is printed");
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) check_finite(*it, name.empty() ? it.key() : name + "." + it.key(), what);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_finite(j[i], name + "[" + std::to_string(i) + "]", what);
  }
}
}  // namespace

void require_finite_result(const Json& j, std::string_view what, std::initializer_list<std::string_view> may_be_null) {
  if (!j.is_object()) return check_finite(j, "result", what);
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(may_be_null.begin(), may_be_null.end(), it.key()) != may_be_null.end()) continue;
    check_finite(*it, it.key(), what);
  }
}

void emit(const Json& j, const CommonFlags& flags) {
  if (flags.json) print_json(j);
  else print_human(j);
}

bool key_set_by_user(const CommonFlags& f, const std::string& key) {
  for (const auto& s : f.sets)
    if (s.rfind(key + "=", 0) == 0) return true;
  return false;
}

bool progress_wanted(const CommonFlags& flags) { return !flags.json && ::isatty(STDERR_FILENO) == 1; }

TtyProgress::TtyProgress(bool enabled) : enabled_(enabled), start_(now_seconds()) {}
TtyProgress::~TtyProgress() { finish(); }

void TtyProgress::update(double fraction, std::string_view label) {
  if (!enabled_) return;
  const double t = now_seconds();
  if (t - last_draw_ < 0.2 && fraction < 1.0) return;
  last_draw_ = t;
  const double elapsed = t - start_;
  fraction = std::clamp(fraction, 0.0, 1.0);
  std::string eta = "--";
  if (fraction > 1e-3) {
    const double rem = elapsed * (1.0 - fraction) / fraction;
    const int m = static_cast<int>(rem / 60), s = static_cast<int>(std::fmod(rem, 60.0));
    eta = (m > 0 ? std::to_string(m) + "m" : "") + std::to_string(s) + "s";
  }
  std::fprintf(stderr, "\r\033[K%.*s  %5.1f%%  ETA %s", static_cast<int>(std::min<std::size_t>(label.size(), 50)),
               label.data(), 100.0 * fraction, eta.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void TtyProgress::finish() {
  if (enabled_ && drawn_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
  }
}

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    std::vector<std::size_t> prev(c.size() + 1), cur(c.size() + 1);
    for (std::size_t j = 0; j <= c.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= word.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= c.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (word[i - 1] == c[j - 1] ? 0 : 1)});
      std::swap(prev, cur);
    }
    if (prev[c.size()] < best_d) {
      best_d = prev[c.size()];
      best = c;
    }
  }
  return best_d <= std::max<std::size_t>(2, word.size() / 3) ? best : "";
}

}  // namespace cohbench::cli
