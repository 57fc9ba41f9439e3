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
//   Direct steady solve (--solver steady|auto): the steady state f(z) = 0 of the same right-hand side,
//          found by pseudo-transient continuation (PTC) [KelleyKeyes1998] with switched evolution
//          relaxation (SER) of the pseudo time step, i.e. Newton's method on
//          M (x_new - x)/dt = G(x_new) with dt -> inf as the residual falls, in variables
//          x = (ln z_n,i, u_i, ln theta_i, u_g) so that n_i > 0 and theta_i > 0 by construction.
//          Two rows are replaced by the invariants the transient conserves: sum_i i n_i / N0 = 1
//          (mass) and the total momentum = 0 (the transient starts from rest); without them the
//          Jacobian is singular (one zero eigenvalue per invariant: mass, Galilean shift).
//          Jacobian by forward differences, linear solves by Eigen's partial-pivot LU. A root is
//          accepted only if its residual (RiserRhs::steady_residual) is below residual_tol, it is
//          not the T -> 0 absorbing state, and it is linearly stable on the invariant manifold
//          (generalised eigenvalues of (J, M), Eigen). auto = this, with the integrated transient
//          as a warm start when it fails and as the last fallback (docs/theory-riser.md).
//          [KelleyKeyes1998] C.T. Kelley, D.E. Keyes, SIAM J. Numer. Anal. 35 (1998) 508-523.
//   Outputs: phi_i = i n_i / sum_k k n_k; J_i = rho_s eps_s phi_i u_i [kg/(m^2 s)] (Sec. 3.2);
//          theta_i = T_i/m_i [m^2/s^2]; u_i [m/s] after the shift.
#pragma once
#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "continuum/riser_model.h"
#include "core/progress.h"
#include "core/validate.h"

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
  double momentum_error = 0;           ///< transient: max over checks of |total momentum| / (rho_s eps_s g t)
                                       ///< before the shift [-]; direct: |d(total momentum)/dt| / (rho_s eps_s g)
                                       ///< at the root (the same rate, instantaneous)
  double time_to_steady = 0;           ///< simulated time at which the residual fell below steady_tol [s];
                                       ///< NaN when the direct solve found the state (no simulated time)
  bool steady = false;
  IntegrationStats stats;              ///< direct: steps = PTC-Newton iterations, rejected = shortened pseudo steps,
                                       ///< rhs_evals = all evaluations (Jacobians, warm start included)
  std::vector<double> state;           ///< final scaled state (before the shift)
  // Direct solve (solve_direct / solve_steady with Steady or Auto); defaults for a transient run.
  std::string solver_used = "transient";  ///< "steady", "steady_after_warm_start" or "transient"
  int newton_iterations = 0;           ///< PTC/Newton iterations (all attempts)
  double warm_start_time = 0;          ///< simulated time of the transient warm start [s] (0: none)
  double max_growth_rate = std::numeric_limits<double>::quiet_NaN();  ///< largest Re(lambda) of the linearisation
                                       ///< on the invariant manifold [1/s]; < 0: stable (NaN: not computed)
  std::string fallback_reason;         ///< why a direct attempt was abandoned ("" if none)
  // Cross-check against the transient (SteadyOptions::cross_check)
  bool cross_checked = false;
  double transient_residual = std::numeric_limits<double>::quiet_NaN();  ///< the transient's steady residual
  double cross_check_max_rel_diff_phi = std::numeric_limits<double>::quiet_NaN();  ///< max_i |dphi_i|/phi_i
  double cross_check_rel_diff_total_entrainment = std::numeric_limits<double>::quiet_NaN();
  double cross_check_predicted_rel_diff_phi = std::numeric_limits<double>::quiet_NaN();  ///< J^-1 applied to the
                                       ///< transient's residual: the difference a same-root pair must show
  bool cross_check_same_root = true;   ///< false: the direct solve found another root (the transient's is reported)
};

/// Which path solve_steady takes.
enum class SteadySolver {
  Steady,     ///< direct solve only (PTC-Newton); NumericalFailure if it fails
  Transient,  ///< integration to steady state (the original path)
  Auto,       ///< direct solve; on failure a transient warm start and Newton again; then the full transient
};
/// "steady" | "transient" | "auto"; InvalidParameter naming `what` otherwise.
SteadySolver parse_steady_solver(const std::string& name, const std::string& what = "solver");
const char* to_string(SteadySolver s);

/// Options of the direct solve. Symbols as in docs/theory-riser.md "Direct steady solve".
struct SteadyOptions {
  SteadySolver solver = SteadySolver::Auto;
  double residual_tol = 1e-10;         ///< accept when RiserRhs::steady_residual < this (0, 1)
  int max_iterations = 200;            ///< PTC/Newton iterations per attempt [1, 100000]
  int stall_iterations = 40;           ///< give up when the residual has not reached a new minimum in this
                                       ///< many iterations [1, 100000] (a stalled pseudo-transient)
  double initial_pseudo_dt = 1e-2;     ///< first pseudo time step [s] > 0 (inf: plain Newton)
  int jacobian_reuse = 4;              ///< a finite-difference Jacobian serves at most this many iterations [1, 1000]
  double jacobian_refresh_ratio = 0.5; ///< ... and is renewed after a step with R_new/R_old above this (0, inf]
  double max_residual_growth = Range::inf;  ///< reject a step whose residual grows by more than this factor (1, inf]
  bool shorten_long_steps = true;      ///< true: a step beyond max_log_step shortens dt (down to 1e-8 x the first dt,
                                       ///< then it is damped); false: the step is damped
  double max_log_step = 2.0;           ///< largest change of ln n_i, ln theta_i in one iteration > 0
  double empty_seed = 1e-2;            ///< phi_i given to sizes that start empty (phi_i < 1e-14; log variables need > 0) (0, 0.01]
  double absorbing_theta_ratio = 1e-6; ///< a root with theta_bar < this x initial_theta is the T -> 0
                                       ///< absorbing state and is rejected (0, 1)
  double warm_start_residual = 1e-3;   ///< auto: the transient warm start runs until its residual is below this (0, 1)
  bool require_stable = true;          ///< reject roots with max_growth_rate >= 0
  bool cross_check = false;            ///< also integrate the transient and compare (slow; for checks)
  std::vector<double> initial_guess;   ///< scaled state to start from; empty: the paper's initial state
};
/// Throws InvalidParameter naming the field, value and range.
void validate(const SteadyOptions& o);

/// The direct solve alone, from opts.initial_guess or the paper's initial state: PTC-Newton
/// (see the model card). Throws NumericalFailure naming eps_s, the iteration count, the residual
/// and the reason (no convergence, absorbing T -> 0 state, unstable root).
RiserResult solve_direct(const RiserRhs& rhs, const SteadyOptions& opts = {});

/// Integrates the riser from the paper's initial state to a steady state (params().stepper etc.).
/// Throws NumericalFailure naming eps_s and the residual if no steady state is reached by max_time.
RiserResult solve_transient(const RiserRhs& rhs, ProgressSink* progress = nullptr);

/// The steady state by the path opts.solver selects (default auto). With opts.cross_check the
/// transient is integrated as well and compared; if the two are not the same root the transient's
/// result is returned with cross_check_same_root = false.
RiserResult solve_steady(const RiserRhs& rhs, const SteadyOptions& opts = {}, ProgressSink* progress = nullptr);

/// Same as solve_steady(rhs, SteadyOptions{}, progress) (the signature from before the direct solve,
/// whose path was the transient; it is auto now).
RiserResult solve_steady(const RiserRhs& rhs, ProgressSink* progress);

/// The sweep over eps_s (each run independent).
std::vector<RiserResult> solve_sweep(const RiserParams& params, const ContinuumInputs& inputs,
                                     const std::vector<double>& eps_values, const SteadyOptions& opts = {},
                                     ProgressSink* progress = nullptr);
/// Same as solve_sweep(params, inputs, eps_values, SteadyOptions{}, progress).
std::vector<RiserResult> solve_sweep(const RiserParams& params, const ContinuumInputs& inputs,
                                     const std::vector<double>& eps_values, ProgressSink* progress);

/// Post-processing of a state into outputs (shift, fluxes); exposed for tests.
RiserResult outputs_from_state(const RiserRhs& rhs, const std::vector<double>& z);

}  // namespace cohbench::continuum
