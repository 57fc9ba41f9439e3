// cohbench dem — engine-side constants of the pair law and the time-step rule (internal header).
//
// The force laws themselves live in src/contact/hertz.h (Table 2) and src/cohesion (Eqs. 2-7);
// this header only names the engine's own numerical constants.
#pragma once

namespace cohbench::dem {

/// Smallest accepted number of steps per Hertz contact time (dt <= t_c/10) unless
/// dem.allow_underresolved_dt: below it a head-on contact is not resolved.
inline constexpr double kMinStepsPerContact = 10.0;
/// Safety factor on the Verlet-list rebuild bound (covers the O(dt) error of accumulating the
/// path length and strain with the step's start values).
inline constexpr double kRebuildSafety = 1.01;
/// Default standard deviation of the random velocity part, as a fraction of gamma_dot_0 d.
inline constexpr double kInitialRandomFraction = 0.01;
/// Default standard deviation of the random velocity part when the initial rate is 0 [m/s].
inline constexpr double kInitialRandomSpeedAtRest = 0.01;

/// Below this many particles the loops run on one thread (fork/join costs more than the work;
/// the result is the same either way: every particle's sum has a fixed order).
inline constexpr int kParallelMinParticles = 1024;

}  // namespace cohbench::dem
