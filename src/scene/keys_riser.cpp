// Scene keys: gas phase and unbounded riser (Table 3, Sec. 2.2). Owned by src/continuum.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_riser_keys(Schema& s) {
  const std::vector<std::string> riser = {kRiserScene};
  s.real("gas.density", 0.97, "kg/m^3", Range::positive(), "rho_g, gas (air) density (Table 3)", riser);
  s.real("gas.viscosity", 1.8335e-5, "Pa s", Range::positive(), "mu_g, gas (air) viscosity (Table 3)", riser);
  s.real("riser.target_gas_velocity", 0.515, "m/s", Range::non_negative(), "u_g,y, target mean gas velocity (Table 3)", riser);
  s.real("riser.width", 0.3234375e-2, "m", Range::positive(), "W = L, system width and depth (Table 3)", riser);
  s.real("riser.height", 1.4375e-2, "m", Range::positive(), "H, system height (Table 3)", riser);
  s.real("riser.grid_ratio", 2.0, "-", Range::positive(), "dx/d_1, CFD grid size (Table 3)", riser);
  s.real("riser.gravity", 9.81, "m/s^2", Range::non_negative(), "|g|, gravity acting in -y (Sec. 2.2.1)", riser);
  s.real("riser.solids_fraction", 0.01, "-", Range::open(0.0, 0.64), "eps_s, total solid volume fraction of a single run", riser);
  s.real_list("riser.solids_fraction_sweep", {0.0075, 0.01, 0.0125, 0.015, 0.0175, 0.02}, "-", Range::open(0.0, 0.64), 1, 1000,
              "eps_s values of the sweep (Sec. 2.2.1, Fig. 4: 0.0075 to 0.02)", riser);
  s.real("riser.initial_theta", 1e-4, "m^2/s^2", Range::positive(), "T_i/m_i at t = 0 (Sec. 2.2.2)", riser);
}

}  // namespace cohbench::scene
