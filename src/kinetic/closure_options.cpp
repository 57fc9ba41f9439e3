#include "kinetic/closure_options.h"

#include <string>

#include "core/error.h"
#include "scene/scene.h"

namespace cohbench::kinetic {

RSeriesOptions parse_r_series(std::string_view text, std::string_view what) {
  RSeriesOptions o;
  if (text == "printed") {
    o.mode = RSeriesMode::Printed;
  } else if (text == "printed-r1-rule") {
    o.mode = RSeriesMode::PrintedR1Rule;
  } else if (text == "exact") {
    o.mode = RSeriesMode::Exact;
  } else if (text.substr(0, 6) == "terms:") {
    o.mode = RSeriesMode::Terms;
    const std::string n(text.substr(6));
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(n, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != n.size() || v < 1 || v > 200)
      throw InvalidParameter(std::string(what) + " = '" + std::string(text) + "': N in terms:N must be an integer in [1, 200]");
    o.terms = v;
  } else {
    throw InvalidParameter(std::string(what) + " = '" + std::string(text) +
                           "': must be one of printed, printed-r1-rule, exact, terms:N");
  }
  return o;
}

ClosureOptions closure_options(const scene::Scene& sc) {
  ClosureOptions c;
  c.sizes = static_cast<int>(sc.integer("closures.sizes"));
  c.eeff_lower_limit = parse_eeff_lower_limit(sc.choice("closures.eeff_lower_limit"));
  c.r_series = parse_r_series(sc.choice("closures.r_series"));
  return c;
}

}  // namespace cohbench::kinetic
