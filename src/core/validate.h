// cohbench core — range checks with uniform error messages.
//
// Every Params struct's validate() and every scene key uses these, so that a message always reads
//   "<Owner>.<field> = <value>: must be in (lo, hi) <unit>"
#pragma once
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "core/error.h"

namespace cohbench {

/// An interval with open or closed ends; infinite ends allowed.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_closed = false;  ///< true: [lo, ...; false: (lo, ...
  bool hi_closed = false;

  static constexpr double inf = std::numeric_limits<double>::infinity();
  static Range positive() { return {0.0, inf, false, false}; }          ///< (0, inf)
  static Range non_negative() { return {0.0, inf, true, false}; }       ///< [0, inf)
  static Range open(double a, double b) { return {a, b, false, false}; }
  static Range closed(double a, double b) { return {a, b, true, true}; }
  static Range closed_open(double a, double b) { return {a, b, true, false}; }
  static Range open_closed(double a, double b) { return {a, b, false, true}; }
  static Range at_least(double a) { return {a, inf, true, false}; }

  bool contains(double x) const {
    if (!std::isfinite(x) && !(std::isinf(x) && ((x > 0 && hi == inf && hi_closed) ||
                                                   (x < 0 && lo == -inf && lo_closed))))
      return false;
    const bool lo_ok = lo_closed ? x >= lo : x > lo;
    const bool hi_ok = hi_closed ? x <= hi : x < hi;
    return lo_ok && hi_ok;
  }
  std::string to_string() const;  ///< "(0, 1)", "[0, inf)", ...
};

/// "1.5e-06" style shortest round-trip formatting of a double (for messages).
std::string format_number(double x);

/// Throws InvalidParameter "<name> = <value>: must be in <range> <unit>" unless range holds value.
void require_in_range(std::string_view name, double value, const Range& range,
                      std::string_view unit = "");

/// Throws InvalidParameter "<name> = <value>: <requirement>" unless cond.
void require(bool cond, std::string_view name, std::string_view value_text,
             std::string_view requirement);

}  // namespace cohbench
