// Scene keys: primary-particle properties (Table 1). Shared by both scenes.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_particle_keys(Schema& s) {
  const std::vector<std::string> both = {kShearScene, kRiserScene};
  s.real("particle.diameter", 64e-6, "m", Range::positive(), "d_1, primary particle diameter (Table 1)", both);
  s.real("particle.density", 2500.0, "kg/m^3", Range::positive(), "rho_s, particle density (Table 1)", both);
  s.real("particle.youngs_modulus", 10e6, "Pa", Range::positive(), "E, Young's modulus (Table 1)", both);
  s.real("particle.poisson_ratio", 0.3, "-", Range::closed_open(0.0, 0.5),
         "nu, Poisson ratio (Table 1)", both);
  s.real("particle.restitution", 0.97, "-", Range::open_closed(0.0, 1.0),
         "e_int, intrinsic coefficient of restitution (Table 1)", both);
}

}  // namespace cohbench::scene
