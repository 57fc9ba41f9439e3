// cohbench kinetic — gas-free closure options read from a scene (keys closures.*, declared in
// src/scene/keys_kinetic.cpp) or from CLI text.
//
// Model card
//   Options, not physics: which reading of Eq. (22)'s lower limit [Kellogg2023, Eq. (22)] and how
//   the App. B R-series are summed [Kellogg2023, App. B] (see iddir_arastoopour.h).
//   Units: none.
#pragma once
#include <string_view>

#include "kinetic/effective_restitution.h"
#include "kinetic/iddir_arastoopour.h"

namespace cohbench::scene {
class Scene;
}

namespace cohbench::kinetic {

/// Parses "printed" | "printed-r1-rule" | "exact" | "terms:N" (N in [1, 200]); throws InvalidParameter
/// naming `what` otherwise.  [Kellogg2023, App. B]
RSeriesOptions parse_r_series(std::string_view text, std::string_view what = "closures.r_series");

/// The closure options of a scene.
struct ClosureOptions {
  int sizes = 5;                                        ///< S (closures.sizes)
  EeffLowerLimit eeff_lower_limit = EeffLowerLimit::Pair;  ///< closures.eeff_lower_limit
  RSeriesOptions r_series;                              ///< closures.r_series
};
/// Reads closures.sizes, closures.eeff_lower_limit and closures.r_series.
ClosureOptions closure_options(const scene::Scene& sc);

}  // namespace cohbench::kinetic
