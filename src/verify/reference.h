// cohbench verify — reference-data generators.
//
// Each file in reference-data/ is produced by one registered generator; regenerating is one
// command (`cohbench reference regenerate [--only NAME]`), never hand-editing. A generator
// returns a Table whose columns carry units and the tolerances `cohbench compare` applies.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "core/table.h"

namespace cohbench::verify {

struct ReferenceGenerator {
  std::string name;         ///< file stem: reference-data/<name>.csv
  std::string description;
  bool long_running = false;///< true: regenerated only with --all (e.g. the full DEM ensemble)
  std::function<Table(ProgressSink*)> generate;
};

bool register_reference(ReferenceGenerator g);
std::vector<ReferenceGenerator> registered_references();

}  // namespace cohbench::verify

#define COHBENCH_REFERENCE_CAT2(a, b) a##b
#define COHBENCH_REFERENCE_CAT(a, b) COHBENCH_REFERENCE_CAT2(a, b)
/// Registers a reference generator: COHBENCH_REFERENCE(scene_derived, "scene-derived", "...") { return table; }
#define COHBENCH_REFERENCE(SYMBOL, NAME, DESCRIPTION)                                                   \
  static ::cohbench::Table COHBENCH_REFERENCE_CAT(gen_, SYMBOL)(::cohbench::ProgressSink * progress);   \
  [[maybe_unused]] static const bool COHBENCH_REFERENCE_CAT(ref_registered_, SYMBOL) =                  \
      ::cohbench::verify::register_reference({NAME, DESCRIPTION, false, &COHBENCH_REFERENCE_CAT(gen_, SYMBOL)}); \
  static ::cohbench::Table COHBENCH_REFERENCE_CAT(gen_, SYMBOL)([[maybe_unused]] ::cohbench::ProgressSink * progress)

/// The same for a long-running generator (regenerated only with `--all`).
#define COHBENCH_REFERENCE_LONG(SYMBOL, NAME, DESCRIPTION)                                              \
  static ::cohbench::Table COHBENCH_REFERENCE_CAT(gen_, SYMBOL)(::cohbench::ProgressSink * progress);   \
  [[maybe_unused]] static const bool COHBENCH_REFERENCE_CAT(ref_registered_, SYMBOL) =                  \
      ::cohbench::verify::register_reference({NAME, DESCRIPTION, true, &COHBENCH_REFERENCE_CAT(gen_, SYMBOL)}); \
  static ::cohbench::Table COHBENCH_REFERENCE_CAT(gen_, SYMBOL)([[maybe_unused]] ::cohbench::ProgressSink * progress)
