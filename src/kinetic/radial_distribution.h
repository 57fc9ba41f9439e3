// cohbench kinetic — radial distribution functions at contact.
//
// Model card
//   Models: Carnahan–Starling g0(phi) = (1 - phi/2)/(1 - phi)^3 for one size [CarnahanStarling1969];
//           Lebowitz (Percus–Yevick) mixture contact value as used by Iddir & Arastoopour
//           [IddirArastoopour2005], [Lebowitz1964], [Kellogg2023, App. B]:
//             g_ii = 1/eps_g + 3 d_i xi / (2 eps_g^2),  xi = sum_k eps_k/d_k,
//             g_ij = (d_j g_ii + d_i g_jj) / (2 d_ij) = 1/eps_g + 3 d_i d_j xi /(eps_g^2 (d_i + d_j)),
//           with eps_g = 1 - sum_k eps_k (ERRATA: the printed 1 - eps_i - eps_j is two-phase only).
//   Validity: total solids fraction in [0, 1); neither form diverges at random close packing.
//   Units: volume fractions [-], diameters [m], g [-].
#pragma once
#include <vector>

namespace cohbench::kinetic {

/// Carnahan–Starling contact value (1 - phi/2)/(1 - phi)^3, phi in [0, 1).  [CarnahanStarling1969]
double carnahan_starling_g0(double phi);

/// Lebowitz contact value g_ij for sizes i, j (0-based indices into d, eps); d [m] > 0,
/// eps [-] >= 0 with sum < 1.  [Kellogg2023, App. B]; [IddirArastoopour2005]; [Lebowitz1964]
double lebowitz_g0(const std::vector<double>& d_m, const std::vector<double>& eps, int i, int j);

/// All g_ij of the Lebowitz form (S x S, symmetric).  [Kellogg2023, App. B]
std::vector<std::vector<double>> lebowitz_g0_matrix(const std::vector<double>& d_m, const std::vector<double>& eps);

}  // namespace cohbench::kinetic
