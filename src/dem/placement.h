// cohbench dem — the densest packing random_particles (src/dem/setup.cpp) places.
#pragma once

namespace cohbench::dem {

/// Random sequential addition of equal spheres jams near a solids fraction of 0.38; the initial
/// placement refuses N pi d^3 / (6 V_box) at or above this bound, well before the jam [-].
inline constexpr double kMaxPlacementSolidsFraction = 0.35;

}  // namespace cohbench::dem
