// cohbench continuum — time integration of the homogeneous riser (Boost.Odeint) and the
// steady-state driver.
//
// Model card
//   Method: explicit fixed-step Euler (order 1) and RK4 (order 4) for order studies; adaptive,
//          error-controlled Dormand–Prince 5(4) and Cash–Karp 5(4) (Boost.Odeint); the stiff-capable
//          variable-order BDF of GSL (gsl_odeiv2_step_msbdf) with a forward-difference Jacobian.
//          (Boost 1.74's rosenbrock4 is built on ublas, which does not compile under C++20.)
//          [Ahnert2011] Boost.Odeint; [GSL] odeiv2; [HairerWanner1996] for stiff methods.
//   Steady state: integrated from the paper's initial state (all singlets, zero mean velocity,
//          T_i/m_i = 1e-4 m^2/s^2, Sec. 2.2.2) in chunks of check_interval; steady at the first
//          check where RiserRhs::steady_residual < steady_tol (docs/theory-riser.md "Steady
//          state"), never at a fixed end time. Then every velocity is shifted by the same amount
//          so that u_g = target_gas_velocity (0.515 m/s, Table 3): the model is Galilean invariant
//          and the periodic system has no fixed frame (Sec. 2.2.2).
//   Outputs: phi_i = i n_i / sum_k k n_k; J_i = rho_s eps_s phi_i u_i [kg/(m^2 s)] (Sec. 3.2);
//          theta_i = T_i/m_i [m^2/s^2]; u_i [m/s] after the shift.
#pragma once
#include <Eigen/Dense>
#include <vector>

#include "continuum/riser_model.h"
#include "core/progress.h"

namespace cohbench::continuum {

struct IntegrationStats {
  long steps = 0;            ///< accepted steps
  long rejected = 0;         ///< rejected trial steps (controlled steppers)
  long rhs_evals = 0;        ///< right-hand-side evaluations (including those of Jacobians)
  long jacobian_evals = 0;   ///< Jacobian evaluations (msbdf)
};

/// Fixed-step integration of z from t0 to t1 in `steps` equal steps (Euler or Rk4).
/// [Ahnert2011] euler, runge_kutta4
IntegrationStats integrate_fixed(const RiserRhs& rhs, Stepper stepper, std::vector<double>& z, double t0, double t1,
                                 long steps);

/// Adaptive integration from t0 to t1 (Dopri5, CashKarp54, Msbdf) with the given
/// tolerances; dt is the trial step in and the last step out. Throws NumericalFailure if the
/// step size underflows or the state becomes non-finite.  [Ahnert2011] integrate_adaptive
IntegrationStats integrate_adaptive(const RiserRhs& rhs, Stepper stepper, double abs_tol, double rel_tol,
                                    std::vector<double>& z, double t0, double t1, double& dt);

/// One steady-state result (the JSON contract of `cohbench riser-continuum`).
struct RiserResult {
  double eps_s = 0;
  Eigen::VectorXd phi;                 ///< fraction of primaries in size i [-]
  Eigen::VectorXd entrainment;         ///< J_i [kg/(m^2 s)]
  double total_entrainment = 0;        ///< sum_i J_i [kg/(m^2 s)]
  Eigen::VectorXd theta;               ///< T_i/m_i [m^2/s^2]
  Eigen::VectorXd u;                   ///< u_i after the frame shift [m/s]
  Eigen::VectorXd e_eff;               ///< <e_eff>_ii at steady state [-]
  double u_gas = 0;                    ///< u_g after the shift [m/s]
  double frame_shift = 0;              ///< velocity added to every phase [m/s]
  double steady_residual = 0;          ///< residual at the reported state
  double mass_conservation_error = 0;  ///< |sum_i i n_i / N0 - 1|
  double momentum_error = 0;           ///< |total momentum| / (rho_s eps_s g t) before the shift [-]
  double time_to_steady = 0;           ///< simulated time at which the residual fell below steady_tol [s]
  bool steady = false;
  IntegrationStats stats;
  std::vector<double> state;           ///< final scaled state (before the shift)
};

/// Integrates the riser from the paper's initial state to a steady state (params().stepper etc.).
/// Throws NumericalFailure naming eps_s and the residual if no steady state is reached by max_time.
RiserResult solve_steady(const RiserRhs& rhs, ProgressSink* progress = nullptr);

/// The sweep over eps_s (each run independent).
std::vector<RiserResult> solve_sweep(const RiserParams& params, const ContinuumInputs& inputs,
                                     const std::vector<double>& eps_values, ProgressSink* progress = nullptr);

/// Post-processing of a state into outputs (shift, fluxes); exposed for tests.
RiserResult outputs_from_state(const RiserRhs& rhs, const std::vector<double>& z);

}  // namespace cohbench::continuum
