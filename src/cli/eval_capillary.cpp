// `cohbench eval capillary --D METRES` — the capillary bridge (Eqs. 2-7) at one separation.
#include <cmath>
#include <limits>
#include <memory>

#include "cli/command.h"
#include "cohesion/capillary_bridge.h"
#include "cohesion/capillary_surrogates.h"
#include "core/validate.h"

namespace cohbench::cli {

COHBENCH_EVAL_MODEL(capillary, "capillary", "capillary bridge force F(D), Eqs. 2-7 (exact + the scene's surrogate)") {
  CommonFlags f;
  OptionParser p("cohbench eval capillary --D METRES [--scene FILE] [--set key=value ...] [--json]",
                 "Solves the meniscus (Eqs. 4-7, R = asperity radius r_s per ERRATA unless\n"
                 "cohesion.radius_reading = particle) at surface separation D and prints the force\n"
                 "(Eq. 2; plateau F(D_min) for D <= D_min, Eq. 3; 0 beyond rupture), the geometry,\n"
                 "the rupture distance, the cohesive energy and the scene's surrogate (cohesion.surrogate).",
                 f, kOptJson | kOptScene);
  double d = std::numeric_limits<double>::quiet_NaN();
  p.options().add_options()("D", po::value<double>(&d)->value_name("METRES"), "surface separation D [m] (negative = overlap)");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (!vm.count("D")) throw UsageError("eval capillary needs --D METRES");
  require(std::isfinite(d), "--D", format_number(d), "must be a finite separation in metres");
  const scene::Scene sc = load_scene(f, scene::kShearScene);
  const cohesion::CapillaryParams cp = cohesion::capillary_params(sc);
  auto exact = std::make_shared<const cohesion::CapillaryBridge>(cp);
  const auto table = cohesion::CapillaryForceTable::build(
      exact, cohesion::parse_surrogate_kind(sc.choice("cohesion.surrogate")),
      static_cast<int>(sc.integer("cohesion.surrogate_order")));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string regime;
  cohesion::BridgeGeometry g{nan, d, nan, nan, 0.0};
  if (!exact->cohesive() || d > exact->rupture_distance()) {
    regime = "ruptured";
  } else if (d <= exact->min_separation()) {
    regime = "plateau";
    g = exact->solve(exact->min_separation());
  } else {
    regime = "bridge";
    g = exact->solve(d);
  }
  const double force = exact->force(d);
  Json j;
  j["force_N"] = force;
  j["beta_rad"] = g.beta;
  j["a1_m"] = g.a1;
  j["a2_m"] = g.a2;
  j["rupture_distance_m"] = exact->rupture_distance();
  j["cohesive_energy_J"] = exact->cohesive_energy();
  j["separation_m"] = d;
  j["regime"] = regime;
  j["geometry_separation_m"] = regime == "ruptured" ? nan : g.separation;
  j["eq5_residual"] = regime == "ruptured" ? nan : exact->eq5_residual(g);
  j["cohesive"] = exact->cohesive();
  j["min_separation_m"] = exact->min_separation();
  j["plateau_force_N"] = exact->force(exact->min_separation());
  j["rupture_beta_rad"] = exact->rupture_geometry().beta;
  j["rupture_force_N"] = exact->cohesive() ? exact->rupture_geometry().force : 0.0;
  j["laplace_pressure_Pa"] = exact->laplace_pressure();
  j["kelvin_radius_m"] = cohesion::kelvin_radius(cp);
  j["asperity_radius_m"] = exact->asperity_radius();
  j["outer_radius_m"] = exact->outer_radius();
  j["radius_reading"] = cohesion::radius_reading_name(cp.radius_reading);
  j["surrogate"] = cohesion::surrogate_kind_name(table.kind());
  j["surrogate_force_N"] = table.force(d);
  j["surrogate_cohesive_energy_J"] = table.cohesive_energy();
  if (regime == "ruptured")  // no bridge: its geometry is undefined (null)
    require_finite_result(j, "eval capillary", {"beta_rad", "a1_m", "a2_m", "geometry_separation_m", "eq5_residual",
                                                 "rupture_beta_rad"});
  else
    require_finite_result(j, "eval capillary");
  emit(j, f);
  return kExitOk;
}

}  // namespace cohbench::cli
