#include "core/validate.h"

#include <charconv>
#include <cstdio>

namespace cohbench {

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string Range::to_string() const {
  std::string s;
  s += lo_closed ? '[' : '(';
  s += format_number(lo);
  s += ", ";
  s += format_number(hi);
  s += hi_closed ? ']' : ')';
  return s;
}

void require_in_range(std::string_view name, double value, const Range& range,
                      std::string_view unit) {
  if (range.contains(value)) return;
  std::string msg(name);
  msg += " = " + format_number(value) + ": must be in " + range.to_string();
  if (!unit.empty()) {
    msg += ' ';
    msg += unit;
  }
  throw InvalidParameter(msg);
}

void require(bool cond, std::string_view name, std::string_view value_text,
             std::string_view requirement) {
  if (cond) return;
  std::string msg(name);
  msg += " = ";
  msg += value_text;
  msg += ": ";
  msg += requirement;
  throw InvalidParameter(msg);
}

}  // namespace cohbench
