// cohbench kinetic — exact collisional momentum and energy exchange between two Maxwellian
// size classes of inelastic hard spheres (the "exact-Maxwellian" variant of the IA F_D and N).
//
// Model card
//   Model: for sizes i, j with Maxwellian velocity distributions (per-component variances
//          theta_i = T_i/m_i, theta_j = T_j/m_j), mean slip small compared with sqrt(theta_i + theta_j),
//          collision rate density n_i n_j d_ij^2 g_ij (g.k) Theta(g.k), restitution e:
//            F_D,ij = C_ij (v_j - v_i),  C_ij = (1 + e) mu n_i n_j d^2 g (2/3) sqrt(8 pi s),
//            N_ij = -4 sqrt(2 pi) n_i n_j d^2 g mu s^{3/2} [(1 + e)(T_i - T_j)/(m0 s) + (1 - e^2) m_j/(2 m0)],
//          mu = m_i m_j/m0, m0 = m_i + m_j, s = theta_i + theta_j. Derivation: docs/theory-kinetic.md §7.
//          One size: C -> (IA) x 4/3, N -> -gamma of Lun et al. (1984) (same as IA).
//   Reference: [Kellogg2023, App. B] comparison (ERRATA: the IA drag is 3/4 of this at equal T);
//          [JenkinsMancini1987] for the structure of the two-temperature exchange.
//   Units: SI; T [J], m [kg], n [1/m^3], d [m]; C [kg/(m^3 s)], N [W/m^3].
#pragma once
#include "kinetic/iddir_arastoopour.h"

namespace cohbench::kinetic {

/// Exact two-Maxwellian drag coefficient C_ij [kg/(m^3 s)] (linear in the slip).
/// [Kellogg2023, App. B] exact-Maxwellian variant
double maxwellian_drag_coefficient(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij);

/// Exact two-Maxwellian energy exchange N_ij [W/m^3] at zero slip.
/// [Kellogg2023, App. B] exact-Maxwellian variant
double maxwellian_energy_exchange(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij);

}  // namespace cohbench::kinetic
