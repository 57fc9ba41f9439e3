// Scene keys: capillary cohesion (Eqs. 2-7, Table 1, Table 2). Owned by src/cohesion.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_cohesion_keys(Schema& s) {
  const std::vector<std::string> both = {kShearScene, kRiserScene};
  s.boolean("cohesion.enabled", true, "capillary cohesion on/off (Eq. 1: F_coh)", both);
  s.real("cohesion.surface_tension", 72e-3, "N/m", Range::positive(), "sigma, surface tension of water (Table 1)", both);
  // RH in (0, 1): RH -> 1 makes dp -> 0 (unbounded meniscus), RH -> 0 makes it vanish (Eq. 4).
  s.real("cohesion.relative_humidity", 0.1, "-", Range::open(0.0, 1.0), "RH, relative humidity (Table 1, Eq. 4)", both);
  s.real("cohesion.temperature", 300.0, "K", Range::positive(), "T, thermodynamic temperature (Table 1, Eq. 4)", both);
  s.real("cohesion.liquid_molar_density", 5.56e4, "mol/m^3", Range::positive(),
         "rho_l bar, molar density of water (Table 1, Eq. 4)", both);
  s.real("cohesion.gas_constant", 8.314, "J/(mol K)", Range::positive(), "R_g, ideal gas constant (Table 1, Eq. 4)", both);
  s.real("cohesion.asperity_wavelength", 369e-9, "m", Range::positive(), "lambda_s, small-scale wavelength (Table 1)", both);
  s.real("cohesion.asperity_rms", 2.411e-9, "m", Range::positive(), "rms_s, small-scale roughness (Table 1)", both);
  s.real("cohesion.asperity_constant", 1.817, "-", Range::positive(), "k_1, asperity geometric constant (Table 1, Table 2)", both);
  s.real("cohesion.min_separation", 0.15e-9, "m", Range::positive(), "D_min, minimum separation distance (Table 1, Eq. 3)", both);
  s.choice("cohesion.radius_reading", "asperity", {"asperity", "particle"},
           "R in Eqs. 6-7: asperity radius r_s (ERRATA) or particle radius (labelled comparison only)", both);
}

}  // namespace cohbench::scene
