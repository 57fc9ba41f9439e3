// Scene keys: capillary cohesion (Eqs. 2-7, Table 1, Table 2). Owned by src/cohesion.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_cohesion_keys(Schema& s) {
  const std::vector<std::string> both = {kShearScene, kRiserScene};
  s.boolean("cohesion.enabled", true, "capillary cohesion on/off (Eq. 1: F_coh)", both);
  s.real("cohesion.surface_tension", 72e-3, "N/m", Range::positive(), "sigma, surface tension of water (Table 1)", both);
  // RH -> 1 makes dp -> 0 (unbounded meniscus), RH -> 0 makes it vanish (Eq. 4). The valid range
  // [1e-6, 0.99] is decided in src/cohesion/capillary_bridge.h (kRelativeHumidityMin/Max) and
  // docs/theory-capillary.md.
  s.real("cohesion.relative_humidity", 0.1, "-", Range::closed(1e-6, 0.99), "RH, relative humidity (Table 1, Eq. 4)", both);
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
  s.choice("cohesion.surrogate", "sqrt-chebyshev", {"sqrt-chebyshev", "polynomial5", "exact"},
           "F(D) used by the DEM: Chebyshev in sqrt(D_r - D) (default, see benchmarks/results/"
           "particle_capillary_surrogates.md), the paper's 5th-order polynomial, or the exact root solve",
           both);
  s.integer("cohesion.surrogate_order", 12, Range::closed(2, 64),
            "Chebyshev degree of the sqrt-chebyshev surrogate", both);
}

}  // namespace cohbench::scene
