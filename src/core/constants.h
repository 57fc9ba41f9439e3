// cohbench core — physical and mathematical constants (SI).
#pragma once
#include <numbers>

namespace cohbench::constants {
inline constexpr double kPi = std::numbers::pi;
/// Standard gravity magnitude [m/s^2]; the paper uses g = -9.81 m/s^2 in the y direction (Sec. 2.2.1).
inline constexpr double kGravity = 9.81;
}  // namespace cohbench::constants
