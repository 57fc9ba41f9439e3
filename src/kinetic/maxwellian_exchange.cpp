#include "kinetic/maxwellian_exchange.h"

#include <cmath>

#include "core/constants.h"
#include "core/validate.h"

namespace cohbench::kinetic {

namespace {
constexpr double kTwoThirds = 2.0 / 3.0;  // (pi/2) hemisphere moment x (4/3) linearisation / pi
}

double maxwellian_drag_coefficient(const IaSpecies& i, const IaSpecies& j, double g, double e) {
  validate(i, 0);
  validate(j, 1);
  require_in_range("g_ij", g, Range::positive());
  require_in_range("e_ij", e, Range::closed(0.0, 1.0));
  const double m0 = i.m + j.m, mu = i.m * j.m / m0, d = 0.5 * (i.d + j.d);
  const double s = i.T / i.m + j.T / j.m;  // per-component variance of v_i - v_j [m^2/s^2]
  // F_i = -(1+e) mu n_i n_j d^2 g (pi/2) <|w| w>, <|w| w> = (4/3) sqrt(8 s/pi) (u_i - u_j) to first order
  return (1.0 + e) * mu * i.n * j.n * d * d * g * kTwoThirds * std::sqrt(8.0 * constants::kPi * s);
}

double maxwellian_energy_exchange(const IaSpecies& i, const IaSpecies& j, double g, double e) {
  validate(i, 0);
  validate(j, 1);
  require_in_range("g_ij", g, Range::positive());
  require_in_range("e_ij", e, Range::closed(0.0, 1.0));
  const double m0 = i.m + j.m, mu = i.m * j.m / m0, d = 0.5 * (i.d + j.d);
  const double s = i.T / i.m + j.T / j.m;
  // <Delta E_i> = -mu (w.k)^2 [(1+e) alpha + (1-e^2) m_j/(2 m0)], alpha = (T_i - T_j)/(m0 s);
  // rate moment int (w.k)^3 dk = (pi/2)|w|^3, <|w|^3> = 8 sqrt(2/pi) s^{3/2}.
  const double alpha = (i.T - j.T) / (m0 * s);
  const double bracket = (1.0 + e) * alpha + (1.0 - e) * (1.0 + e) * j.m / (2.0 * m0);
  return -4.0 * std::sqrt(2.0 * constants::kPi) * i.n * j.n * d * d * g * mu * s * std::sqrt(s) * bracket;
}

}  // namespace cohbench::kinetic
