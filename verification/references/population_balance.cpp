// Reference generators of the population balance and the continuum riser:
//   "pbe-smoluchowski"     constant-kernel aggregation n_k(t) (continuum::smoluchowski_constant_kernel,
//                          the solution V-PBE-002 checks the PBE right-hand side of Eqs. 8-14 against);
//   "pbe-pure-breakage"    breakage by singlet collisions only, n_i(t) (continuum::singlet_breakage_exact,
//                          V-PBE-003);
//   "riser-continuum-sweep" the homogeneous continuum riser (Eqs. 8-28) at every eps_s of the riser
//                          scene's sweep, with the continuum inputs of the paper's full DEM ensemble
//                          (reference-data/full-ensemble-continuum-inputs.csv), by continuum::solve_sweep —
//                          what `cohbench riser-continuum --sweep` runs.
//
// Tolerances: the two PBE solutions are closed forms (round-off ~1e-15), but what a user compares
// against them is a NUMERICAL solution of Eqs. (8)-(14): V-PBE-002/003 reach 1e-7 with dopri5 at
// 1e-12; declared rel_tol 1e-6 (Smoluchowski needs S >= 80 sizes for tau <= 4: the truncated tail
// is < 1e-10; the breakage columns have an abs floor of 1e-9 M). The riser values are a steady
// state reached to continuum.steady_tol = 1e-6. Measured at eps_s = 0.01 (cohbench riser-continuum
// --eps-s 0.01 --set continuum.steady_tol=1e-7): phi_k, theta_k, u_k move by at most 1.4e-6
// relative (phi_2, theta_1) when the stopping residual is tightened tenfold; rel_tol 1e-4 leaves a
// factor ~70 for another integrator and stopping rule that reaches the same steady state.
//
// Regenerate: cohbench reference regenerate --only '^(pbe-smoluchowski|pbe-pure-breakage|riser-continuum-sweep)$'
#include <cmath>
#include <string>
#include <vector>

#include "continuum/inputs_table.h"
#include "continuum/population_balance.h"
#include "continuum/riser_solver.h"
#include "core/validate.h"
#include "scene/scene.h"
#include "verify/reference.h"

using namespace cohbench;

namespace {
constexpr double kPbeRelTol = 1e-6;    // see the file comment
constexpr double kRiserRelTol = 1e-4;  // see the file comment
}  // namespace

COHBENCH_REFERENCE(pbe_smoluchowski, "pbe-smoluchowski",
                   "Smoluchowski constant-kernel aggregation n_k(t), k = 1..8, from monodisperse N0 (PBE Eqs. 8-10 with "
                   "beta_ij = K/(1 + delta_ij))") {
  constexpr double kN0 = 1e10, kK = 1e-11;  // [1/m^3], [m^3/s]
  Table t;
  t.set_meta("description",
             "n_k(t) = N0 (tau/2)^(k-1)/(1 + tau/2)^(k+1), tau = K N0 t (Smoluchowski 1917), the solution of Eqs. 8-10 "
             "without breakage and without truncation, for N0 = " + format_number(kN0) + " 1/m^3 singlets at t = 0 and "
             "the classical kernel K = " + format_number(kK) + " m^3/s, i.e. beta_ij = K/(1 + delta_ij) in the "
             "distinct-event convention (docs/conventions.md). A numerical solution needs S >= 80 sizes (aggregations "
             "past S rebound) and ODE tolerance <= 1e-10 to meet rel_tol");
  t.set_meta("inputs", "N0 = " + format_number(kN0) + " 1/m^3 singlets at t = 0, K = " + format_number(kK) +
                           " m^3/s, tau = K N0 t = 0.25, 0.5, 1, 2, 4, sizes k = 1..8");
  t.add_column("tau", "-");
  t.add_column("t_s", "s");
  t.add_column("k", "-");
  t.add_column("n_k_m3", "1/m^3", kPbeRelTol, 0.0);
  for (double tau : {0.25, 0.5, 1.0, 2.0, 4.0})
    for (int k = 1; k <= 8; ++k) {
      const double ts = tau / (kK * kN0);
      t.add_row({tau, ts, static_cast<double>(k), continuum::smoluchowski_constant_kernel(k, kN0, kK, ts)});
    }
  return t;
}

COHBENCH_REFERENCE(pbe_pure_breakage, "pbe-pure-breakage",
                   "pure breakage by singlet collisions (alpha_1j = alpha, Eqs. 11-12, 14), S = 5: the logistic "
                   "solution n_i(t)") {
  constexpr double kAlpha = 1e-11;  // [m^3/s]
  Eigen::VectorXd n0(5);
  n0 << 0.2e10, 0.15e10, 0.1e10, 0.05e10, 0.08e10;  // [1/m^3]
  const double M = continuum::primary_number_density(n0);
  Table t;
  t.set_meta("description",
             "S = 5 sizes, no aggregation, breakage kernel alpha_1j = alpha_j1 = " + format_number(kAlpha) +
                 " m^3/s for j >= 2 (every other alpha = 0), fragments all singlets (Eq. 14): n_1(t) = M/(1 + (M/n_1(0) "
                 "- 1) exp(-alpha M t)), n_i(t) = n_i(0) M/(n_1(0) exp(alpha M t) + M - n_1(0)), M = sum i n_i = " +
                 format_number(M) + " 1/m^3 (docs/theory-riser.md)");
  t.set_meta("n0_m3", "0.2e10 0.15e10 0.1e10 0.05e10 0.08e10");
  t.set_meta("inputs", "S = 5, alpha = " + format_number(kAlpha) + " m^3/s (alpha_1j, j >= 2), n_i(0) = " +
                           format_number(n0(0)) + ", " + format_number(n0(1)) + ", " + format_number(n0(2)) + ", " +
                           format_number(n0(3)) + ", " + format_number(n0(4)) +
                           " 1/m^3, alpha M t = 0, 0.1, 0.5, 1, 2, 5, 10, 40");
  t.add_column("alpha_M_t", "-");
  t.add_column("t_s", "s");
  for (int k = 1; k <= 5; ++k) t.add_column("n_" + std::to_string(k) + "_m3", "1/m^3", kPbeRelTol, 1e-9 * M);
  for (double amt : {0.0, 0.1, 0.5, 1.0, 2.0, 5.0, 10.0, 40.0}) {
    const double ts = amt / (kAlpha * M);
    const Eigen::VectorXd n = continuum::singlet_breakage_exact(n0, kAlpha, ts);
    t.add_row({amt, ts, n(0), n(1), n(2), n(3), n(4)});
  }
  return t;
}

COHBENCH_REFERENCE(riser_continuum_sweep, "riser-continuum-sweep",
                   "continuum riser steady states phi_i, J_i, theta_i, u_i per eps_s (Fig. 4 continuum curves) with the "
                   "full-ensemble continuum inputs") {
  const std::string inputs_rel = "reference-data/full-ensemble-continuum-inputs.csv";
  const scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  const continuum::RiserParams params = continuum::riser_params(sc);
  const Table inputs_table = Table::read(std::string(COHBENCH_SOURCE_DIR) + "/" + inputs_rel);
  const continuum::ContinuumInputs in = continuum::parse_continuum_inputs(inputs_table, params.sizes, inputs_rel);
  const auto eps_values = sc.reals("riser.solids_fraction_sweep");
  const auto rs = continuum::solve_sweep(params, in, eps_values, progress);
  const int S = params.sizes;
  Table t;
  t.set_meta("description",
             "homogeneous continuum riser (Kellogg2023 Eqs. 8-28, the embedded riser scene) integrated from all singlets "
             "at rest to a steady state, velocities shifted so that u_g = riser.target_gas_velocity; phi_k = fraction "
             "of primaries in size k, J_k entrainment flux, theta_k = T_k/m_k, u_k the size's mean velocity (shifted)");
  t.set_meta("inputs", inputs_rel + " (generated " + inputs_table.meta_value("date") + ", commit " +
                           inputs_table.meta_value("commit") + "; columns i, j, v_a_crit_m_s, v_b_crit_m_s, d_coll_m)");
  t.set_meta("stepper", continuum::to_string(params.stepper));
  t.add_column("eps_s", "-");
  for (int k = 1; k <= S; ++k) t.add_column("phi_" + std::to_string(k), "-", kRiserRelTol, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("J_" + std::to_string(k) + "_kg_m2_s", "kg/(m^2 s)", kRiserRelTol, 1e-10);
  t.add_column("J_total_kg_m2_s", "kg/(m^2 s)", kRiserRelTol, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("theta_" + std::to_string(k) + "_m2_s2", "m^2/s^2", kRiserRelTol, 1e-14);
  for (int k = 1; k <= S; ++k) t.add_column("u_" + std::to_string(k) + "_m_s", "m/s", kRiserRelTol, 1e-10);
  for (const auto& r : rs) {
    std::vector<double> row{r.eps_s};
    for (int k = 0; k < S; ++k) row.push_back(r.phi(k));
    for (int k = 0; k < S; ++k) row.push_back(r.entrainment(k));
    row.push_back(r.total_entrainment);
    for (int k = 0; k < S; ++k) row.push_back(r.theta(k));
    for (int k = 0; k < S; ++k) row.push_back(r.u(k));
    t.add_row(row);
  }
  return t;
}
