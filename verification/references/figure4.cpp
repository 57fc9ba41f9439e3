// Reference generators (long-running): Figure 4 of the paper at full depth — the DEM riser at each
// eps_s of the riser scene's sweep on the Table 3 box for riser.duration (1 s), and the continuum
// riser at the same eps_s with the shipped ensemble inputs table.
//
// figure4-dem calls figure4::run (the code path of `cohbench figure4 --full --out DIR`); the DEM runs live
// in DIR = $COHBENCH_FIGURE4_DIR (default <source tree>/runs/figure4-full): each is run, resumed from its
// checkpoint, or reused when finished, so a rerun costs nothing. figure4-continuum is the
// continuum side alone (figure4::continuum_side, the same solve as inside figure4::run): seconds.
// $COHBENCH_FIGURE4_DEPTH = quick | default | full (default full) picks another depth for trials;
// the table says which (meta figure4_depth). Cost: hours on 2 cores (docs/theory-figure4.md).
//
// Run: cohbench reference regenerate --all --only '^figure4-'
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "figure4/figure4.h"
#include "scene/scene.h"
#include "verify/reference.h"

using namespace cohbench;

namespace {
figure4::Result figure4_reference(ProgressSink* progress) {
  const char* dir = std::getenv("COHBENCH_FIGURE4_DIR");
  const char* depth = std::getenv("COHBENCH_FIGURE4_DEPTH");
  const std::string d = depth != nullptr && *depth != '\0' ? depth : "full";
  figure4::Options o;
  if (d == "quick")
    o.depth = figure4::Depth::Quick;
  else if (d == "default")
    o.depth = figure4::Depth::Default;
  else if (d == "full")
    o.depth = figure4::Depth::Full;
  else
    throw InvalidParameter("COHBENCH_FIGURE4_DEPTH = " + d + ": must be quick, default or full");
  // default: the source tree's runs/ (as `verify --full` uses), so that CTest, which runs in the
  // build tree, reuses the sweep there instead of starting another one
  o.out_dir = dir != nullptr && *dir != '\0' ? std::filesystem::path(dir)
                                              : std::filesystem::path(COHBENCH_SOURCE_DIR) / "runs" / ("figure4-" + d);
  o.explain = false;
  o.plots = false;
  return figure4::run(scene::Scene::embedded(scene::kRiserScene), o, {}, progress);
}
}  // namespace

COHBENCH_REFERENCE_LONG(figure4_dem, "figure4-dem",
                        "Figure 4, DEM side: phi_i, J_i, J_total with 95 % intervals per eps_s of the riser sweep "
                        "(Table 3 box, 1 s per eps_s; hours: one eps_s per core)") {
  const auto r = figure4_reference(progress);
  Table t = figure4::dem_table(r);
  t.set_meta("inputs", "reference-data/full-ensemble-continuum-inputs.csv");  // named relative to the source tree
  return t;
}

COHBENCH_REFERENCE(figure4_continuum, "figure4-continuum",
                   "Figure 4, continuum side: phi_i, J_i, J_total per eps_s of the riser sweep with the shipped ensemble "
                   "inputs table (the lines of figure4 --full; seconds)") {
  // the path of figure4::run's continuum side; the inputs named relative to the source tree
  Table t = figure4::continuum_table(figure4::continuum_side(scene::Scene::embedded(scene::kRiserScene)));
  t.set_meta("inputs", "reference-data/full-ensemble-continuum-inputs.csv");
  return t;
}
