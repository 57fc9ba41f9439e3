// cohbench coupling — a particle's own disturbance of the gas, as the coupled grid scheme sees it.
//
// Model card
//   Name: steady self-response of the point-particle coupling (the "undisturbed velocity"
//     correction of two-way coupled Euler-Lagrange models: Horwitz & Mani 2016; Ireland &
//     Desjardins 2017; Balachandar, Liu & Lakhote 2019; here computed exactly for this grid,
//     filter and scheme instead of fitted).
//   What it is: a particle that feels the drag F_p pushes the gas with -F_p (Eq. 31's reaction,
//     deposited by filter.h); gathering the gas velocity with the same kernel it sees, in steady
//     state, its own disturbance u_self = -M F_p. M is the steady response of the linearised, discretised
//     gas momentum equation (MAC grid, central advection, projection; src/gas/gas_solver.h) to
//     a point force that moves with the particle through gas that slips past it at U along y:
//       M_aa(U) = (1/V) sum_{k != 0} T(k)^2 Ghat(k)^2 cos^2(k_a h_a/2) (1 - d_a^2/|d|^2)
//                  * eps mu |d|^2 / (eps^2 (mu^2 |d|^4 + rho^2 U^2 w(k)^2)),
//     the real part of the projected Oseen resolvent P/(eps (mu |d|^2 + i rho U w)) (the
//     imaginary part is odd in k and sums to zero), with T(k) = prod_b sinc^3(k_b h_b/2) the
//     quadratic B-spline (triangular-shaped cloud) transform, Ghat the filter symbol, cos(k_a h_a/2) the face/cell averages,
//     d_b = 2 sin(k_b h_b/2)/h_b the MAC gradient symbol, w = f_g sin(k_y h_y)/h_y + (1 - f_g) k_y
//     the advection symbol in the frame of the run (f_g = the share of the slip carried by the gas
//     moving over the grid; the rest is the particle moving: a continuous translation), and eps
//     the mean gas fraction. The sum runs over every wavenumber of the periodic box, so M holds
//     the particle's periodic images too: a single particle then sees the undisturbed gas of an
//     isolated sphere (the App. A drag at phi -> 0).
//   Use: u_undisturbed = u_gathered + M(|slip|) F_p (diagonal; off-diagonal terms vanish by the box's
//     mirror symmetry for U along y). For a slip not along y the tabulated M(|slip|) is used as is
//     (docs/theory-riser-dem.md says how large that error is).
//   Screening (Brinkman 1947): among other particles the disturbance is damped by their drag on
//     the gas. Averaged over uniformly random neighbours of number density n with drag coefficient
//     beta, the gas feels -n beta K^2 u (K = T Ghat cos(k_a h_a/2) the transfer symbol), which
//     adds n beta K_a^2 to the real part of the resolvent's denominator:
//       Re 1/(A + i B), A = eps mu |d|^2 + n beta K_a^2, B = eps rho U w.
//     Without it the correction over-corrects in a suspension: a frozen array at eps_s = 0.02 drew
//     2 % more drag than App. A (the Brinkman length sqrt(mu/(n beta)) ~ 1.2 d there is shorter
//     than the filter); a single particle (n = 1/V) is unaffected.
//   Validity: steady, linear (small disturbance: |M F| / |slip| ~ 0.15 at sigma = 3 d), constant
//     eps. Aliasing terms are O(exp(-2 pi^2 sigma^2 / h^2)).
//   Units: SI; M in (m/s)/N.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "coupling/filter.h"

namespace cohbench::coupling {

struct SelfResponseParams {
  double viscosity_pa_s = 1.8335e-5;  ///< mu_g [Pa s]
  double density_kg_m3 = 0.97;        ///< rho_g [kg/m^3]
  double gas_fraction = 1.0;          ///< mean eps_g [-], in (0, 1]
  double gas_share = 0.0;             ///< f_g [-], in [0, 1]
  double max_slip_m_s = 2.0;          ///< table range [m/s], > 0 (clamped beyond)
  /// n beta [kg/(m^3 s)] of the other particles at slip U [m/s] (Brinkman screening); empty = none.
  std::function<double(double)> screening;
  int points = 65;                    ///< table points, >= 2
};

class SelfResponse {
 public:
  SelfResponse(const GridFilter& filter, const SelfResponseParams& p);
  /// Diagonal of M [(m/s)/N] at slip speed U [m/s] along y (linear interpolation in the table).
  std::array<double, 3> at(double slip_m_s) const;
  /// The mode sum itself at U (no table): for tests and the table's error.
  std::array<double, 3> exact(double slip_m_s) const;
  const SelfResponseParams& params() const { return p_; }

 private:
  SelfResponseParams p_;
  std::vector<double> lam_, omega_;                // per mode |d|^2, w
  std::array<std::vector<double>, 3> amp_;         // per mode T^2 G^2 cos^2 (1 - d_a^2/|d|^2) / V
  std::array<std::vector<double>, 3> kern_;        // per mode T^2 G^2 cos^2 (the screening symbol K_a^2)
  std::vector<std::array<double, 3>> table_;
  double du_ = 0;
};

}  // namespace cohbench::coupling
