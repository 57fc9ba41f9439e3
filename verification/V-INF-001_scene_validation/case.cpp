// V-INF-001 — scene validation: every embedded scene loads and round-trips through TOML, every
// out-of-range value is rejected naming its key, and the paper's Table 1 / Table 3 values are
// the embedded defaults.
//
// Run: cohbench verify --filter V-INF-001
// Expected: all checks hold (no tolerance: these are exact properties).
#include <cmath>

#include "core/error.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {

/// Returns true if applying `assignment` throws InvalidParameter whose message names `key`.
bool rejected_naming(const std::string& scene_name, const std::string& assignment, const std::string& key) {
  scene::Scene sc = scene::Scene::embedded(scene_name);
  try {
    sc.set_from_assignment(assignment);
    sc.validate();
  } catch (const InvalidParameter& e) {
    return std::string(e.what()).find(key) != std::string::npos;
  }
  return false;
}

}  // namespace

COHBENCH_VERIFICATION_CASE(V_INF_001, "V-INF-001", "scenes: paper defaults, round trip, range checks") {
  CaseResult r;
  // 1. Paper values are the embedded defaults (Table 1, Table 3).
  const auto shear = scene::Scene::embedded(scene::kShearScene);
  const auto riser = scene::Scene::embedded(scene::kRiserScene);
  r.add(check_rel("Table 1 E [Pa]", shear.real("particle.youngs_modulus"), 10e6, 0, 0, "exact default"));
  r.add(check_rel("Table 1 d_1 [m]", shear.real("particle.diameter"), 64e-6, 0, 0, "exact default"));
  r.add(check_rel("Table 3 mu_g [Pa s]", riser.real("gas.viscosity"), 1.8335e-5, 0, 0, "exact default"));
  r.add(check_rel("Table 3 u_g [m/s]", riser.real("riser.target_gas_velocity"), 0.515, 0, 0, "exact default"));
  // Table 1: N = 471 at eps_s = 0.1 and L/d = 13.51 must be consistent: N pi/6 / (L/d)^3 = eps_s.
  const double n = static_cast<double>(shear.integer("dem.particles"));
  const double l = shear.real("dem.box_length_over_diameter");
  r.add(check_rel("Table 1 consistency N*pi/6/(L/d)^3 = eps_s", n * M_PI / 6.0 / (l * l * l),
                  shear.real("shear.solids_fraction"), 2e-3, 0, "L/d printed to 4 digits"));

  // 2. Round trip: show -> load gives the same values.
  for (const auto* sc : {&shear, &riser}) {
    scene::Scene back = scene::Scene::embedded(sc->name());
    back.apply_toml(sc->to_toml(), "round-trip");
    bool same = true;
    for (const auto& k : sc->keys()) same = same && back.value(k) == sc->value(k);
    r.add(check_true("TOML round trip of " + sc->name(), same, "to_toml() must reload to identical values"));
  }
  // 3. Rejections name the key.
  r.add(check_true("negative modulus rejected", rejected_naming(scene::kShearScene, "particle.youngs_modulus=-1",
                                                                 "particle.youngs_modulus"), "range (0, inf)"));
  r.add(check_true("RH = 1 rejected", rejected_naming(scene::kShearScene, "cohesion.relative_humidity=1",
                                                      "cohesion.relative_humidity"), "range (0, 1)"));
  r.add(check_true("eps_s = 0.64 rejected", rejected_naming(scene::kRiserScene, "riser.solids_fraction=0.64",
                                                            "riser.solids_fraction"), "range (0, 0.64)"));
  r.add(check_true("unknown key rejected", rejected_naming(scene::kShearScene, "particle.youngs_modulu=1",
                                                           "particle.youngs_modulu"), "no silent typos"));
  r.add(check_true("mismatched protocol lists rejected",
                   rejected_naming(scene::kShearScene, "shear.durations=[1,1,1]", "shear.rates"), "cross-key check"));
  // 4. Malformed TOML names the line.
  bool line_named = false;
  try {
    scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
    sc.apply_toml("[particle]\ndiameter = 1e-4\ndensity = = 3\n", "bad.toml");
  } catch (const InvalidParameter& e) {
    line_named = std::string(e.what()).find("bad.toml") != std::string::npos &&
                 std::string(e.what()).find('3') != std::string::npos;
  }
  r.add(check_true("malformed TOML reports file and line", line_named, "errors with line numbers"));
  bool unknown_line = false;
  try {
    scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
    sc.apply_toml("[particle]\n\ndensty = 3000\n", "typo.toml");
  } catch (const InvalidParameter& e) {
    unknown_line = std::string(e.what()).find("typo.toml:3") != std::string::npos;
  }
  r.add(check_true("unknown key in file reports its line", unknown_line, "errors with line numbers"));
  return r;
}
