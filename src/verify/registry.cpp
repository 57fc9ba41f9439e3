#include "verify/registry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace cohbench::verify {
namespace {
std::vector<Case>& storage() {
  static std::vector<Case> cases;
  return cases;
}
std::mutex& storage_mutex() {
  static std::mutex m;
  return m;
}
Check make(std::string what, std::string kind, double m, double r, double err, double tol,
           std::string reason, bool ok) {
  Check c;
  c.what = std::move(what);
  c.kind = std::move(kind);
  c.measured = m;
  c.reference = r;
  c.error = err;
  c.tolerance = tol;
  c.reason = std::move(reason);
  c.passed = ok;
  return c;
}
}  // namespace

const char* depth_name(Depth d) {
  switch (d) {
    case Depth::Quick: return "quick";
    case Depth::Default: return "default";
    case Depth::Full: return "full";
  }
  throw std::logic_error("unhandled Depth");
}

double Check::ratio() const {
  if (!std::isfinite(error)) return std::numeric_limits<double>::infinity();
  if (tolerance > 0) return error / tolerance;
  return error > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

Check check_rel(std::string what, double m, double r, double rel_tol, double abs_floor, std::string reason) {
  const double diff = std::fabs(m - r);
  const double allowed = std::max(rel_tol * std::fabs(r), abs_floor);
  const double err = r != 0 ? diff / std::fabs(r) : diff;
  const double tol = r != 0 ? allowed / std::fabs(r) : allowed;
  const bool ok = std::isfinite(m) && diff <= allowed;
  return make(std::move(what), "rel", m, r, std::isfinite(m) ? err : HUGE_VAL, tol, std::move(reason), ok);
}

Check check_abs(std::string what, double m, double r, double abs_tol, std::string reason) {
  const double diff = std::fabs(m - r);
  const bool ok = std::isfinite(m) && diff <= abs_tol;
  return make(std::move(what), "abs", m, r, std::isfinite(m) ? diff : HUGE_VAL, abs_tol, std::move(reason), ok);
}

Check check_order(std::string what, double observed, double expected, double tol, std::string reason) {
  const double diff = std::fabs(observed - expected);
  const bool ok = std::isfinite(observed) && diff <= tol;
  return make(std::move(what), "order", observed, expected, std::isfinite(observed) ? diff : HUGE_VAL, tol,
              std::move(reason), ok);
}

Check check_le(std::string what, double m, double bound, std::string reason) {
  const bool ok = std::isfinite(m) && m <= bound;
  // error/tolerance ratio: m/bound for positive bounds, so the row shows how close it came.
  const double err = std::isfinite(m) ? std::fabs(m) : HUGE_VAL;
  return make(std::move(what), "bound", m, bound, ok ? std::min(err, std::fabs(bound)) : HUGE_VAL,
              std::fabs(bound), std::move(reason), ok);
}

Check check_ge(std::string what, double m, double bound, std::string reason) {
  const bool ok = std::isfinite(m) && m >= bound;
  return make(std::move(what), "bound>=", m, bound, ok ? 0.0 : HUGE_VAL, std::fabs(bound), std::move(reason), ok);
}

Check check_true(std::string what, bool ok, std::string reason) {
  return make(std::move(what), "bool", ok ? 1.0 : 0.0, 1.0, ok ? 0.0 : HUGE_VAL, 0.0, std::move(reason), ok);
}

bool CaseResult::passed() const {
  if (checks.empty()) return false;  // a case that checks nothing is not a verification case
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.passed; });
}

const Check* CaseResult::worst() const {
  const Check* w = nullptr;
  for (const auto& c : checks) {
    if (w == nullptr) { w = &c; continue; }
    if (w->passed && !c.passed) { w = &c; continue; }
    if (w->passed == c.passed && c.ratio() > w->ratio()) w = &c;
  }
  return w;
}

bool register_case(Case c) {
  // __FILE__ may be relative to the build directory (Ninja with a build tree inside the source
  // tree gives "../../verification/..."): anchor the case folder at the source directory.
  const auto pos = c.source_dir.rfind("verification/");
  if (pos != std::string::npos) c.source_dir = std::string(COHBENCH_SOURCE_DIR) + "/" + c.source_dir.substr(pos);
  std::lock_guard<std::mutex> lock(storage_mutex());
  for (const auto& e : storage())
    if (e.id == c.id) throw std::logic_error("verification case registered twice: " + c.id);
  storage().push_back(std::move(c));
  return true;
}

std::vector<Case> registered_cases() {
  std::lock_guard<std::mutex> lock(storage_mutex());
  auto out = storage();
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.id < b.id; });
  return out;
}

}  // namespace cohbench::verify
