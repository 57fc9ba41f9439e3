// Reference generators of the continuum closures (closed forms; tolerances are round-off):
//   "drag-bso"             F, F0-F3, w, Re_t, branch over (phi, Re), App. A with ERRATA
//                          (kinetic::bso_drag, as `cohbench eval drag`);
//   "success-factors-eeff" psi_a, psi_b, ln psi_b (Eqs. 18-19, 26), <e_eff> (Eq. 22, pair limit,
//                          closed form incl. the large-z asymptote) over (v_crit, theta_i, theta_j,
//                          dof_i, dof_j) (as `cohbench eval success` / `eval eeff`);
//   "collision-frequency"  omega_ij (Eq. 17, square root restored) (as `eval collision-frequency`);
//   "ia-homogeneous"       Lebowitz g_ij, IA drag coefficients C_ij, N_ij, P_c,ij for a 5-size
//                          mixture at several theta (App. B; kinetic::ia_homogeneous, as `eval ia`).
//
// Tolerances: these are closed forms (sqrt, exp, expm1, Bessel K0/K1, polynomial R-series) whose
// double evaluation is exact to a few ulp; an independent implementation ordering the same
// algebra differently agrees to ~1e-14. Declared rel_tol 1e-12 (1e-10 for <e_eff>: K1 - K0
// cancels by ~2z relative up to z = 40 where the asymptotic series takes over, and for the IA
// terms, whose R-series sums and N_ij's two terms of opposite sign lose ~3 digits; N_ij and C_ij
// also carry an abs floor of 1e-10 times the largest |value| of their case). A misread equation
// changes these values at the percent level.
//
// Regenerate: cohbench reference regenerate --only '^(drag-bso|success-factors-eeff|collision-frequency|ia-homogeneous)$'
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/constants.h"
#include "core/validate.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/drag_bso.h"
#include "kinetic/effective_restitution.h"
#include "kinetic/iddir_arastoopour.h"
#include "kinetic/success_factors.h"
#include "scene/scene.h"
#include "verify/reference.h"

using namespace cohbench;

namespace {
constexpr double kRoundOff = 1e-12;
constexpr double kRoundOffLossy = 1e-10;

/// "a, b, c" (shortest round-trip numbers) for the `# inputs:` lines.
std::string join_numbers(const std::vector<double>& xs) {
  std::string s;
  for (double x : xs) s += (s.empty() ? "" : ", ") + format_number(x);
  return s;
}

/// Short, comma-free names of the four formulas of F (App. A).
const char* branch_name(kinetic::BsoBranch b) {
  switch (b) {
    case kinetic::BsoBranch::DiluteLow: return "dilute-low";    // 1 + 3Re/8
    case kinetic::BsoBranch::DiluteHigh: return "dilute-high";  // F2 + F3 Re, phi <= 0.01
    case kinetic::BsoBranch::DenseLow: return "dense-low";      // F0 + F1 Re^2
    case kinetic::BsoBranch::DenseHigh: return "dense-high";    // F2 + F3 Re, phi > 0.01
  }
  return "?";
}
}  // namespace

COHBENCH_REFERENCE(drag_bso, "drag-bso",
                   "BSO/Hill-Koch-Ladd drag F(phi, Re) and F0-F3, w, Re_t, branch (App. A with ERRATA), both sides of "
                   "phi = 0.01") {
  Table t;
  t.set_meta("description",
             "dimensionless drag F (Stokes = 1) of Kellogg2023 App. A with the ERRATA: F1 = sqrt(2/phi)/40, F2 "
             "numerator 17.89, phi = TOTAL solids fraction, Re radius based with superficial slip. F jumps at phi = 0.01 "
             "by construction: phi = 0.01 exactly is on the dilute branch (phi <= 0.01), the next double above it "
             "(0.010000000000000002) on the dense one; the 'branch' column pins which formula a row uses (dilute-low 1 + 3Re/8, dilute-high and dense-high F2 + F3 Re, dense-low F0 + F1 Re^2). F1 = sqrt(2/phi)/40 up to and including phi = 0.1 (ERRATA); F3 switches at phi >= 0.0953. F0, F1 are "
             "nan where unused (phi <= 0.01). w = exp(-10 (0.4 - phi)/phi) as a formula value");
  const double above = std::nextafter(0.01, 1.0);
  const std::vector<double> phis = {0.0, 0.001, 0.005, 0.0099, 0.01, above, 0.0101, 0.0125, 0.015, 0.02,
                                    0.05, 0.0953, 0.1, 0.2, 0.3, 0.39, 0.4, 0.5, 0.6};
  const std::vector<double> res = {0.0, 0.1, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0};
  t.set_meta("inputs", "phi (TOTAL solids fraction) = " + join_numbers(phis) + " x Re (radius based, superficial "
                       "slip: Re = rho_g (1 - phi) |u_g - u_i| d_i/(2 mu_g)) = " + join_numbers(res) +
                       "; F is dimensionless, so no gas or particle property enters");
  // The model as a re-implementer needs it (App. A with the ERRATA; kinetic/drag_bso.cpp).
  t.set_meta("F", "phi <= 0.01: 1 + 3Re/8 for Re <= Re_t1, F2 + F3 Re for Re > Re_t1; phi > 0.01: F0 + F1 Re^2 "
                  "for Re <= Re_t2, F2 + F3 Re for Re > Re_t2");
  t.set_meta("ties", "Re = Re_t exactly takes the low-Re formula (Re <= Re_t, as App. A prints); phi = 0.01 exactly "
                     "is dilute (phi <= 0.01); phi = 0.1 exactly takes F1 = sqrt(2/phi)/40; phi = 0.0953 and 0.4 "
                     "exactly take the formula written for phi >= 0.0953 and phi >= 0.4");
  t.set_meta("Re_t", "Re_t1 = (F2 - 1)/(3/8 - F3) for phi <= 0.01; Re_t2 = (F3 + sqrt(F3^2 - 4 F1 (F0 - F2)))/(2 F1) "
                     "for phi > 0.01 (column Re_transition)");
  t.set_meta("F0", "phi <= 0.01: unused (nan); 0.01 < phi < 0.4: (1 - w) (1 + 3 sqrt(phi/2) + (135/64) phi ln(phi) + "
                   "17.14 phi)/(1 + 0.681 phi - 8.48 phi^2 + 8.16 phi^3) + w 10 phi/(1 - phi)^3; phi >= 0.4: "
                   "10 phi/(1 - phi)^3");
  t.set_meta("F1", "phi <= 0.01: unused (nan); 0.01 < phi <= 0.1: sqrt(2/phi)/40 (ERRATA; printed sqrt(phi/2)/40); "
                   "phi > 0.1: 0.11 + 0.00051 exp(11.6 phi)");
  t.set_meta("F2", "phi < 0.4: (1 - w) (1 + 3 sqrt(phi/2) + (135/64) phi ln(phi) + 17.89 phi)/(1 + 0.681 phi - 11.03 "
                   "phi^2 + 15.41 phi^3) + w 10 phi/(1 - phi)^3 (ERRATA: 17.89, printed 17.14), with phi ln(phi) = 0 "
                   "at phi = 0 (its limit; F2 = 1 there); phi >= 0.4: 10 phi/(1 - phi)^3");
  t.set_meta("F3", "phi < 0.0953: 0.9351 phi + 0.03667; phi >= 0.0953: 0.0673 + 0.212 phi + 0.0232/(1 - phi)^5");
  t.set_meta("w", "exp(-10 (0.4 - phi)/phi) for phi > 0 and 0 at phi = 0 (its limit); for phi >= 0.4 the column "
                  "holds this formula's value (>= 1), which no formula uses there (F0 = F2 = 10 phi/(1 - phi)^3)");
  t.add_column("phi", "-");
  t.add_column("Re", "-");
  t.add_column("branch", "-");
  t.add_column("F", "-", kRoundOff, 0.0);
  t.add_column("F0", "-", kRoundOff, 0.0);
  t.add_column("F1", "-", kRoundOff, 0.0);
  t.add_column("F2", "-", kRoundOff, 0.0);
  t.add_column("F3", "-", kRoundOff, 0.0);
  t.add_column("w", "-", kRoundOff, 1e-300);
  t.add_column("Re_transition", "-", kRoundOff, 0.0);
  for (double phi : phis)
    for (double re : res) {
      const auto d = kinetic::bso_drag(phi, re);
      t.add_text_row({format_number(phi), format_number(re), branch_name(d.branch), format_number(d.F),
                      format_number(d.F0), format_number(d.F1), format_number(d.F2), format_number(d.F3),
                      format_number(d.w), format_number(d.re_transition)});
    }
  return t;
}

COHBENCH_REFERENCE(success_factors_eeff, "success-factors-eeff",
                   "psi_a, psi_b (Eqs. 18-19), <e_eff> (Eq. 22) over (v_crit, theta_i, theta_j, dof), incl. the large-z "
                   "asymptote") {
  constexpr double kEint = 0.97;
  Table t;
  t.set_meta("description",
             "success factors for the impact-speed density of Eq. 26 with sigma2 = 3 theta_i/dof_i + 3 theta_j/dof_j: "
             "psi_a = 1 - exp(-v^2/(2 sigma2)) (Eq. 18), psi_b = exp(-v^2/(2 sigma2)) (Eq. 19, underflows to 0: compare "
             "ln_psi_b), and <e_eff> of Eq. 22 with the pair lower limit (L = v_crit) and e_eff(v) = e_int sqrt(1 - "
             "v_c^2/v^2) (Eqs. 23-25), closed form e_int z e^z [K1(z) - K0(z)], z = v_c^2/(4 sigma2), e_int = " +
                 format_number(kEint) + "; z up to 1e12 covers the large-z asymptote sqrt(pi/(8z))");
  t.add_column("v_crit_m_s", "m/s");
  t.add_column("theta_i_m2_s2", "m^2/s^2");
  t.add_column("dof_i", "-");
  t.add_column("theta_j_m2_s2", "m^2/s^2");
  t.add_column("dof_j", "-");
  t.add_column("sigma2_m2_s2", "m^2/s^2", kRoundOff, 0.0);
  t.add_column("z", "-", kRoundOff, 0.0);
  t.add_column("psi_a", "-", kRoundOff, 0.0);
  t.add_column("psi_b", "-", kRoundOff, 1e-300);
  t.add_column("ln_psi_b", "-", kRoundOff, 0.0);
  t.add_column("e_eff_mean", "-", kRoundOffLossy, 0.0);
  struct Th { double ti; int di; double tj; int dj; };
  const Th temps[] = {{1e-3, 3, 1e-3, 3}, {2.2e-3, 3, 1.0e-3, 5}, {1e-3, 3, 1.8e-4, 6}, {2.2e-5, 6, 1.1e-5, 6}};
  {
    std::string ts;
    for (const auto& th : temps)
      ts += (ts.empty() ? "" : "; ") + format_number(th.ti) + " m^2/s^2, " + std::to_string(th.di) + ", " +
            format_number(th.tj) + " m^2/s^2, " + std::to_string(th.dj);
    t.set_meta("inputs", "(theta_i, dof_i, theta_j, dof_j) = (" + ts + ") x v_crit = 0, 1e-6, 1e-4, 1e-3, 3e-3, 1e-2, "
                         "3e-2, 0.1 m/s and the v_crit = sqrt(4 sigma2 z) that give z = 39, 40, 41, 1e3, 1e6, 1e12 "
                         "(rows sorted by v_crit within each temperature case); e_int = " + format_number(kEint));
  }
  for (const auto& th : temps) {
    const double s2 = kinetic::relative_velocity_variance(th.ti, th.di, th.tj, th.dj);
    std::vector<double> vs = {0.0, 1e-6, 1e-4, 1e-3, 3e-3, 1e-2, 3e-2, 0.1};
    for (double z : {39.0, 40.0, 41.0, 1e3, 1e6, 1e12}) vs.push_back(std::sqrt(4.0 * s2 * z));  // around and past kEeffAsymptoticZ
    std::sort(vs.begin(), vs.end());
    for (double v : vs)
      t.add_row({v, th.ti, static_cast<double>(th.di), th.tj, static_cast<double>(th.dj), s2, kinetic::eeff_z(v, s2),
                 kinetic::psi_agglomeration(v, s2), kinetic::psi_breakage(v, s2), kinetic::log_psi_breakage(v, s2),
                 kinetic::mean_e_eff(v, s2, kEint)});
  }
  return t;
}

COHBENCH_REFERENCE(collision_frequency, "collision-frequency",
                   "collision frequency omega_ij (Eq. 17, square root restored) and kernel omega/(n_i n_j) for size pairs "
                   "at several theta") {
  const auto sc = scene::Scene::embedded(scene::kRiserScene);
  const double d1 = sc.real("particle.diameter");
  Table t;
  t.set_meta("description",
             "omega_ij = n_i n_j d_ij^2 g0 sqrt(8 pi sigma2) / (1 + delta_ij) [1/(m^3 s)] (Kellogg2023 Eq. 17 with the "
             "square root restored, ERRATA; distinct events, so like pairs carry 1/2), sigma2 = 3 theta_i/dof_i + 3 "
             "theta_j/dof_j, dof = 3, 5, 6 for sizes 1, 2, >= 3; d_ij = (d_i + d_j)/2 with d_k = d_1 k^(1/3), d_1 = " +
                 format_number(d1) + " m; g0 given per row");
  t.add_column("i", "-");
  t.add_column("j", "-");
  t.add_column("n_i_m3", "1/m^3");
  t.add_column("n_j_m3", "1/m^3");
  t.add_column("d_ij_m", "m");
  t.add_column("g0", "-");
  t.add_column("theta_i_m2_s2", "m^2/s^2");
  t.add_column("theta_j_m2_s2", "m^2/s^2");
  t.add_column("sigma2_m2_s2", "m^2/s^2", kRoundOff, 0.0);
  t.add_column("omega_m3_s", "1/(m^3 s)", kRoundOff, 0.0);
  t.add_column("kernel_m3_s", "m^3/s", kRoundOff, 0.0);
  const double n[] = {4.5e11, 4.8e9, 3.0e8, 1.0e8, 6.2e7};
  t.set_meta("inputs", "pairs i <= j <= 5 x theta = 1e-4, 1e-3, 1e-2 m^2/s^2 with theta_k = theta/k; n_k = " +
                           join_numbers({n[0], n[1], n[2], n[3], n[4]}) + " 1/m^3 (k = 1..5); g0 = 1.05; d_1 = " +
                           format_number(d1) + " m (riser scene); dof = 3, 5, 6 for sizes 1, 2, >= 3");
  for (double theta : {1e-4, 1e-3, 1e-2})
    for (int i = 1; i <= 5; ++i)
      for (int j = i; j <= 5; ++j) {
        const double th_i = theta / i, th_j = theta / j;  // a non-equipartition example: theta_k = theta / k
        const double s2 = kinetic::relative_velocity_variance(th_i, kinetic::dof_for_size(i), th_j, kinetic::dof_for_size(j));
        const double dij = 0.5 * d1 * (std::cbrt(static_cast<double>(i)) + std::cbrt(static_cast<double>(j)));
        const double g0 = 1.05;
        const bool like = i == j;
        t.add_row({double(i), double(j), n[i - 1], n[j - 1], dij, g0, th_i, th_j, s2,
                   kinetic::collision_frequency(n[i - 1], n[j - 1], dij, g0, s2, like),
                   kinetic::collision_kernel(dij, g0, s2, like)});
      }
  return t;
}

COHBENCH_REFERENCE(ia_homogeneous, "ia-homogeneous",
                   "Iddir-Arastoopour homogeneous terms g_ij, drag coefficients C_ij, N_ij, P_c,ij for a 5-size mixture "
                   "at several theta (App. B)") {
  const auto sc = scene::Scene::embedded(scene::kRiserScene);
  const double d1 = sc.real("particle.diameter"), rho = sc.real("particle.density");
  constexpr double kE = 0.97;
  const double eps[] = {0.006, 0.002, 0.001, 0.0006, 0.0004};  // total 0.01
  struct Case { std::string name; std::vector<double> theta; };
  const std::vector<Case> cases = {
      {"equal-1e-4", {1e-4, 1e-4, 1e-4, 1e-4, 1e-4}},
      {"equal-1e-3", {1e-3, 1e-3, 1e-3, 1e-3, 1e-3}},
      {"equal-1e-2", {1e-2, 1e-2, 1e-2, 1e-2, 1e-2}},
      {"ensemble", {2.2e-3, 1.0e-3, 1.8e-4, 2.2e-5, 1.1e-5}},  // the full ensemble's theta_by_size, rounded
  };
  Table t;
  t.set_meta("description",
             "gradient-free Iddir & Arastoopour closures (Kellogg2023 App. B, as printed: R-series truncated after B^4; "
             "ERRATA: P_c carries d_ij^3, g_ij Lebowitz with eps_g = 1 - sum eps_k) for sizes k = 1..5: d_k = d_1 "
             "k^(1/3), d_1 = " + format_number(d1) + " m, m_k = rho pi d_k^3/6, rho = " + format_number(rho) +
                 " kg/m^3, eps_k = 0.006 0.002 0.001 0.0006 0.0004, n_k = eps_k/(pi d_k^3/6), T_k = m_k theta_k [J], "
                 "e_ij = " + format_number(kE) + " for every pair. F_D,ij = C_ij (v_j - v_i); N_ij the fluctuation-energy "
                 "source of size i from j [W/m^3]; x = B^2/(A D) the series parameter");
  {
    std::string cs;
    for (const auto& c : cases) cs += (cs.empty() ? "" : "; ") + c.name + ": theta_k = " + join_numbers(c.theta);
    t.set_meta("inputs", "sizes k = 1..5: d_1 = " + format_number(d1) + " m, d_k = d_1 k^(1/3), rho = " +
                             format_number(rho) + " kg/m^3, eps_k = " + join_numbers({eps[0], eps[1], eps[2], eps[3], eps[4]}) +
                             ", e_ij = " + format_number(kE) + "; cases (theta_k in m^2/s^2): " + cs);
  }
  t.add_column("case", "-");
  t.add_column("i", "-");
  t.add_column("j", "-");
  t.add_column("theta_i_m2_s2", "m^2/s^2");
  t.add_column("theta_j_m2_s2", "m^2/s^2");
  t.add_column("g_ij", "-", kRoundOff, 0.0);
  t.add_column("x_ij", "-", kRoundOffLossy, 1e-14);
  t.add_column("C_ij_kg_m3_s", "kg/(m^3 s)", kRoundOffLossy, 0.0);
  t.add_column("N_ij_W_m3", "W/m^3", kRoundOffLossy, 0.0);
  t.add_column("P_c_ij_Pa", "Pa", kRoundOffLossy, 0.0);
  t.add_column("P_k_i_Pa", "Pa", kRoundOff, 0.0);
  double n_floor = 0.0, c_floor = 0.0;
  for (const auto& c : cases) {
    std::vector<kinetic::IaSpecies> sp(5);
    for (int k = 0; k < 5; ++k) {
      const double d = d1 * std::cbrt(k + 1.0), vol = constants::kPi * d * d * d / 6.0;
      sp[k] = {d, rho * vol, eps[k] / vol, rho * vol * c.theta[k]};
    }
    const auto h = kinetic::ia_homogeneous(sp, std::vector<std::vector<double>>(5, std::vector<double>(5, kE)));
    double nmax = 0.0, cmax = 0.0;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        nmax = std::max(nmax, std::abs(h.N[i][j]));
        cmax = std::max(cmax, std::abs(h.drag_coefficient[i][j]));
      }
    // One abs floor per column (the format has one): 1e-10 of the smallest case's largest value.
    n_floor = n_floor == 0.0 ? 1e-10 * nmax : std::min(n_floor, 1e-10 * nmax);
    c_floor = c_floor == 0.0 ? 1e-10 * cmax : std::min(c_floor, 1e-10 * cmax);
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        t.add_text_row({c.name, std::to_string(i + 1), std::to_string(j + 1), format_number(c.theta[i]),
                        format_number(c.theta[j]), format_number(h.g0[i][j]), format_number(h.truncation_x[i][j]),
                        format_number(h.drag_coefficient[i][j]), format_number(h.N[i][j]),
                        format_number(h.collisional_pressure[i][j]), format_number(h.kinetic_pressure[i])});
  }
  for (auto& col : t.columns) {
    if (col.name == "N_ij_W_m3") col.abs_tol = n_floor;
    if (col.name == "C_ij_kg_m3_s") col.abs_tol = c_floor;
  }
  return t;
}
