// V-PBE-006 — hard cases of the riser model:
//  (a) elastic, gas-free, gravity-free mixture with relative motion conserves total (mean +
//      fluctuation) energy and momentum: the drag generation split gives back exactly what
//      the solid–solid drag takes from the mean motion, and N_ij + N_ji = 0 at e = 1;
//  (b) T -> 0: the right-hand side stays finite, psi_a -> 1, psi_b -> 0, <e_eff> -> 0
//      (absorbing state of a cohesive gas); theta large: <e_eff> -> e_int;
//  (c) the stiff start: the explicit dopri5 and the stiff GSL msbdf reach the same steady
//      state from the paper's initial condition.
//
// Run: cohbench verify --filter V-PBE-006
#include <cmath>

#include "continuum/riser_solver.h"
#include "core/table.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::continuum;

namespace {
constexpr double kEnergyTol = 1e-8;   // dopri5 at tolerance 1e-12 over 0.2 s: accumulated local errors
constexpr double kSteadyTol = 1e-4;   // two steppers at rel tol 1e-8, steady residual 1e-6 -> O(1e-5) differences
}

COHBENCH_VERIFICATION_CASE(V_PBE_006, "V-PBE-006", "hard cases: elastic energy conservation, T -> 0, stiff start") {
  CaseResult r;
  const ContinuumInputs sample =
      read_continuum_inputs(std::string(COHBENCH_SOURCE_DIR) + "/reference-data/sample-continuum-inputs.csv", 5);
  // (a) elastic energy conservation, both generation splits
  for (auto split : {DragGenerationSplit::MassWeighted, DragGenerationSplit::Equal}) {
    RiserParams p;
    p.sizes = 3;
    p.eps_s = 0.02;
    p.e_int = 1.0;
    p.gravity = 0;
    p.gas_drag = false;
    p.aggregation = p.breakage = false;
    p.generation_split = split;
    const RiserRhs rhs(p, cohesionless_inputs(3, p.d1));
    const double N0 = rhs.primaries_per_volume();
    Eigen::VectorXd n(3), u(3), th(3);
    n << 0.5 * N0, 0.15 * N0, 0.4 * N0 / 3;
    u << 0.1, -0.05, -0.2;
    th << 1e-3, 4e-4, 2e-3;
    std::vector<double> z = rhs.state_from_primitives(n, u, th, 0.0);
    const double e0 = rhs.total_energy(z.data()), p0 = rhs.total_momentum(z.data());
    {
      // At e = 1 the pair exchanges cancel term by term: sum_i sum_p N_ip = 0 (N_ij + N_ji = 0) and
      // sum_i sum_p C_ip (u_p - u_i) = 0 (Newton's third law), each to rounding of its largest term.
      std::vector<double> dz(z.size());
      RiserTerms terms;
      rhs(z.data(), dz.data(), 0.0, &terms);
      const std::string tg = split == DragGenerationSplit::Equal ? " (equal split)" : " (mass split)";
      r.add(check_le("elastic: |sum_i sum_p N_ip| / sum_i |sum_p N_ip|" + tg,
                     std::abs(terms.collisional.sum()) / std::max(terms.collisional.cwiseAbs().sum(), 1e-300), 1e-12,
                     "N_ij + N_ji = 0 at e = 1 (App. B); rounding of 3 terms"));
      r.add(check_le("elastic: |sum_i F_D,i| / sum_i |F_D,i|" + tg,
                     std::abs(terms.solid_drag.sum()) / std::max(terms.solid_drag.cwiseAbs().sum(), 1e-300), 1e-12,
                     "F_D,ij = -F_D,ji (Newton's third law); rounding of 3 terms"));
    }
    double dt = 1e-6;
    integrate_adaptive(rhs, Stepper::Dopri5, 1e-14, 1e-12, z, 0.0, 0.2, dt);
    const double e1 = rhs.total_energy(z.data());
    const RiserPrimitives q = rhs.primitives(z.data());
    const std::string tag = split == DragGenerationSplit::Equal ? " (equal split)" : " (mass split)";
    r.add(check_le("elastic: |E(0.2 s)/E(0) - 1|" + tag, std::abs(e1 / e0 - 1), kEnergyTol, "stepper tolerance 1e-12"));
    r.add(check_le("elastic: |momentum change| / (rho_s eps_s * 0.1 m/s)" + tag,
                   std::abs(rhs.total_momentum(z.data()) - p0) / (p.rho_s * p.eps_s * 0.1), 1e-10, "exchange in pairs"));
    r.add(check_le("elastic: relative velocity decays (|u1 - u3| after/before)" + tag, std::abs(q.u(0) - q.u(2)) / 0.3, 0.999,
                   "solid-solid drag opposes relative motion (sign choice)"));
  }
  // (b) T -> 0 and T large
  {
    RiserParams p;
    p.eps_s = 0.01;
    const RiserRhs rhs(p, sample);
    Eigen::VectorXd n = Eigen::VectorXd::Constant(5, rhs.primaries_per_volume() / 15.0), u = Eigen::VectorXd::Zero(5);
    for (double th : {1e-14, 1e-10, 1e2}) {
      const Eigen::VectorXd tv = Eigen::VectorXd::Constant(5, th);
      const std::vector<double> z = rhs.state_from_primitives(n, u, tv, 0.0);
      std::vector<double> dz(z.size());
      RiserTerms terms;
      bool finite = true;
      try {
        rhs(z.data(), dz.data(), 0.0, &terms);
      } catch (const NumericalFailure&) {
        finite = false;
      }
      r.add(check_true("rhs finite at theta = " + format_number(th), finite, "closures must not divide by T"));
      if (!finite) continue;
      if (th < 1e-9) {
        r.add(check_le("<e_eff>_11 at theta = " + format_number(th), terms.e_eff(0, 0), 1e-3,
                       "every impact below v_a,crit: e_eff -> 0 (sqrt(pi/8z) asymptote)"));
        r.add(check_le("breakage kernel / collision kernel at theta = " + format_number(th),
                       terms.alpha.maxCoeff() / std::max(terms.beta.maxCoeff(), 1e-300), 1e-12, "psi_b -> 0, psi_a -> 1"));
      } else {
        r.add(check_rel("<e_eff>_11 at theta = 100 m^2/s^2", terms.e_eff(0, 0), p.e_int, 1e-3, 0,
                        "v_a,crit^2/sigma^2 ~ 1e-5: e_eff -> e_int"));
      }
    }
  }
  // (c) stiff start: dopri5 vs msbdf to the steady state
  {
    RiserParams p;
    p.eps_s = 0.0075;
    RiserParams q = p;
    q.stepper = Stepper::Msbdf;
    const RiserResult a = solve_transient(RiserRhs(p, sample));
    const RiserResult b = solve_transient(RiserRhs(q, sample));
    double worst = 0;
    for (int k = 0; k < 5; ++k) worst = std::max(worst, std::abs(a.phi(k) - b.phi(k)) / a.phi(k));
    r.add(check_le("stiff start: max rel. difference phi_i dopri5 vs msbdf", worst, kSteadyTol,
                   "both at rel tol 1e-8 and residual 1e-6"));
    r.add(check_rel("stiff start: total J dopri5 vs msbdf", b.total_entrainment, a.total_entrainment, kSteadyTol, 0,
                    "both at rel tol 1e-8 and residual 1e-6"));
    r.notes.push_back("dopri5: " + std::to_string(a.stats.rhs_evals) + " rhs evals; msbdf: " + std::to_string(b.stats.rhs_evals) +
                      " rhs evals (incl. Jacobians)");
  }
  return r;
}
