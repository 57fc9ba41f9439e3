// cohbench gas — incompressible gas with a variable volume fraction on the periodic riser grid.
//
// Model card
//   Name: finite-volume projection solver for the gas phase of the DEM riser (Kellogg et al.
//     2023, Sec. 2.2.3, Eqs. (30)-(31)), fully periodic, staggered (MAC) grid (grid.h).
//   References: [Kellogg2023, Eqs. (30), (31)]; [AndersonJackson1967] (the volume-averaged
//     equations, "model A": the gas carries eps_g grad p); [Harlow1965] (MAC); [Chorin1968]
//     (projection); [Morinishi1998] (conservative central advection); [ShuOsher1988] (SSP-RK2);
//     [LeMoin1991] (intermediate stages corrected with the previous pressure instead of projected).
//   Equations as implemented (docs/theory-gas.md explains each choice):
//     continuity, Eq. (30) with constant rho_g:      d eps/dt + div(eps u) = 0
//     momentum, Eq. (31) in conservative form:
//       d(rho eps u)/dt + div(rho eps u u) = - eps grad p' - eps G + div(tau) + eps rho g + S
//       tau = eps mu (grad u + grad u^T - (2/3) (div u) I)
//     p' is the periodic part of the gas pressure; the total pressure is P = p' + G.x, G the
//     imposed mean pressure gradient [Pa/m] (the riser's -(Delta P/H) e_y, Sec. 2.2.1), applied as
//     a uniform body force -eps G. g is the gravity vector [m/s^2] (riser: (0, -9.81, 0)); the
//     printed "- eps_g rho_g g" of Eq. (31) with g = -9.81 e_y would push the gas up by its own
//     weight (ERRATA, "gravity on the gas"): the gas here is pulled down. The printed viscous
//     term -div(mu_g grad u_g) has the opposite sign of a viscous stress and no eps_g; tau is the
//     stress of MFiX (which ran the paper's DEM), with which a uniform eps_g factors out and the
//     shear-wave decay rate is nu k^2 for any uniform eps_g. S [N/m^3] is the momentum source per
//     face supplied by the caller (the drag reaction -sum F_drag,g,i of Eq. (31), per volume).
//   Discretisation: eps, d eps/dt, p' at cell centres; u_a and S_a on the a-faces; eps on a face =
//     mean of its two cells, on an edge = mean of its four cells; second-order central fluxes of
//     momentum (rho eps_f u) and stress, written as flux differences so that advection and
//     viscosity conserve the total momentum to round-off.
//   Time stepping (one step of size dt from t to t + dt): eps^{n+1} = eps^n + dt r with the
//     caller's r = d eps/dt per cell (linear in time within a step); explicit predictor, then the
//     projection u = u* - (dt/rho) grad phi with div(eps_f^{n+1} grad phi) = (rho/dt)
//     (div(eps_f^{n+1} u*) + r), so that div(eps_f^{n+1} u^{n+1}) = -r (the discrete Eq. (30)) to
//     the solver tolerance. Euler: one stage (first order in time); Heun (SSP-RK2, default): two
//     projected stages, the pressure being p' = phi_1/2 + phi_2: second order in time for u while
//     eps_g is constant in time; with eps_g(t) the discrete continuity above is a backward-Euler
//     form of Eq. (30) and the time order of u is 1 (V-GAS-001 measures both). HeunIncremental:
//     Heun with one pressure solve per step [LeMoin1991]: the first stage is not projected but
//     corrected with the previous step's pressure, u1 = u* - (dt/rho) grad p'^n, the second stage is
//     projected as in Heun and p'^{n+1} = p'^n/2 + phi_2 (the step's pressure impulse is again
//     dt eps_f grad p'^{n+1}); u^{n+1} meets the discrete Eq. (30) as in Heun, u1 only to O(dt^2).
//     The pressure solve (pressure_poisson.h) handles the periodic null space.
//   Stable step (stable_dt): min of the advective limit cfl / sum_a (max|u_a|/h_a), the viscous
//     limit viscous_safety / (2 (4/3) nu r_eps sum_a 1/h_a^2) (4/3 for the normal stress, r_eps =
//     max eps / min eps bounds the variable-coefficient diffusivity) and the central-advection
//     limit of central advection, viscous_safety * 2 nu / U^2 (Euler) or viscous_safety *
//     (8 nu / (U^4 sum_a 1/h_a^2))^(1/3) (Heun), U^2 = sum_a max u_a^2; nu = mu/rho.
//   Sign convention: axes x, y, z; gravity acts in -y in the riser. Units: SI throughout.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/json_read.h"
#include "gas/grid.h"
#include "gas/pressure_poisson.h"

namespace cohbench::gas {

/// Euler: one projected stage. Heun (SSP-RK2): two projected stages. HeunIncremental: Heun whose
/// first stage is corrected with the previous step's pressure gradient instead of a projection
/// (one pressure solve per step; [LeMoin1991]).
enum class TimeScheme { Euler, Heun, HeunIncremental };
const char* to_string(TimeScheme s);
TimeScheme time_scheme_from_string(const std::string& s);  // throws InvalidParameter

/// What set_eps keeps when eps_g is replaced: the face velocity u (momentum rho eps_f u changes
/// with eps_f) or the face momentum rho eps_f u (u is rescaled).
enum class EpsUpdate { KeepVelocity, KeepMomentum };

/// Physical and numerical parameters of the gas. SI units.
struct GasParams {
  double density = 0.97;             ///< rho_g [kg/m^3], > 0 (Table 3)
  double viscosity = 1.8335e-5;      ///< mu_g [Pa s], > 0 (Table 3)
  Vec3 gravity{0.0, -9.81, 0.0};     ///< g [m/s^2], finite (Sec. 2.2.1: -9.81 in y)
  Vec3 mean_pressure_gradient{0.0, 0.0, 0.0};  ///< G = grad of the mean pressure [Pa/m], finite
  double cfl = 0.5;                  ///< advective Courant number [-], in (0, 1]
  double viscous_safety = 0.5;       ///< fraction of the explicit viscous limits [-], in (0, 1]
  TimeScheme scheme = TimeScheme::Heun;
  Preconditioner preconditioner = Preconditioner::Fft;
  double pressure_tolerance = 1e-10;  ///< CG relative residual [-], in (0, 1e-2]
  int pressure_max_iterations = 2000;  ///< [-], >= 1
};
void validate(const GasParams& p);  // throws InvalidParameter

using FaceField = std::array<std::vector<double>, 3>;  ///< one array per axis, grid.size() values each

/// Diagnostics of one step.
struct StepStats {
  double dt = 0;                          ///< [s]
  int pressure_iterations = 0;            ///< CG iterations summed over the stages
  double pressure_residual = 0;           ///< largest relative CG residual of the stages
  double removed_mean = 0;                ///< largest |mean of the Poisson RHS| removed (rho/dt units)
  Vec3 pressure_impulse{};                ///< -dt int eps_f grad p' dV [N s]
  Vec3 external_impulse{};                ///< dt int (eps_f (rho g - G) + S) dV [N s] (stage-weighted)
};

/// The three limits whose minimum is stable_dt() [s] (infinity where a limit does not apply).
struct StableSteps {
  double advective = 0;          ///< cfl / sum_a (max|u_a|/h_a)
  double viscous = 0;            ///< viscous_safety / (2 (4/3) nu r_eps sum_a 1/h_a^2)
  double central_advection = 0;  ///< the central-advection limit of the time scheme
  double min() const;
};

/// Diagnostics of advance(): the sub-steps it took.
struct AdvanceStats {
  int substeps = 0;
  int pressure_iterations = 0;  ///< summed
  int max_pressure_iterations = 0;  ///< of one step
  Vec3 pressure_impulse{};      ///< summed [N s]
  Vec3 external_impulse{};      ///< summed [N s]
};

class GasSolver {
 public:
  /// Gas at rest, eps_g = 1, d eps/dt = 0, S = 0, p' = 0, t = 0. Validates both arguments.
  /// Movable, not copyable (use state()/restore() to duplicate a solver).
  GasSolver(const GridSpec& grid, const GasParams& params);

  const PeriodicGrid& grid() const { return grid_; }
  const GasParams& params() const { return params_; }
  double time() const { return time_s_; }  ///< [s]
  long steps() const { return steps_; }

  // ---- inputs (the coupling sets these before advance) -------------------------------------
  /// eps_g per cell, each in (0, 1]; grid.size() values.
  void set_eps(const std::vector<double>& eps, EpsUpdate keep = EpsUpdate::KeepVelocity);
  /// d eps_g/dt per cell [1/s], finite; its volume sum must vanish (a periodic box keeps its gas
  /// volume): |sum r| <= kRateMeanTol sum |r|. Held until replaced; eps moves with it in step().
  void set_eps_rate(const std::vector<double>& deps_dt);
  /// Momentum source S on the faces [N/m^3] (force per box volume on the gas); held until replaced.
  void set_momentum_source(const FaceField& s);
  /// In-place access to S_a for depositing; zero_momentum_source() clears all three.
  std::vector<double>& momentum_source(int axis);
  void zero_momentum_source();
  /// A time-dependent source S(t) [N/m^3] called at each stage time (verification forcing);
  /// replaces the stored field while set. Not part of state(). An empty function unsets it.
  using SourceFunction = std::function<void(double t_s, FaceField& s)>;
  void set_source_function(SourceFunction f) { source_fn_ = std::move(f); }
  /// Face velocities u_a [m/s] (initial condition); not projected until the next step.
  void set_velocity(const FaceField& u);
  void set_mean_pressure_gradient(const Vec3& g_pa_m);

  // ---- time stepping -------------------------------------------------------------------------
  /// The largest stable step for the current state [s] (see the model card).
  double stable_dt() const { return stable_steps().min(); }
  /// Each limit of stable_dt() for the current state [s] (which one binds).
  StableSteps stable_steps() const;
  /// One step of dt [s] > 0 (not checked against stable_dt). [Kellogg2023, Eqs. (30), (31)]
  StepStats step(double dt);
  /// Advances by dt_total [s] > 0 in n = ceil(remaining / stable_dt) equal sub-steps (re-evaluated
  /// after each sub-step, so a growing velocity shortens the remaining ones).
  AdvanceStats advance(double dt_total);

  // ---- outputs -------------------------------------------------------------------------------
  const std::vector<double>& velocity(int axis) const { return u_[static_cast<std::size_t>(axis)]; }  ///< u_a on a-faces [m/s]
  const std::vector<double>& eps() const { return eps_; }                          ///< per cell [-]
  const std::vector<double>& eps_face(int axis) const { return eps_f_[static_cast<std::size_t>(axis)]; }
  const std::vector<double>& eps_rate() const { return rate_; }                     ///< [1/s]
  const std::vector<double>& pressure() const { return p_; }  ///< p' per cell, zero mean [Pa]
  /// grad p' on a-faces (p'_c - p'_{c-e_a})/h_a [Pa/m], periodic (no jump: p' is periodic).
  const std::vector<double>& pressure_gradient(int axis) const { return gp_[static_cast<std::size_t>(axis)]; }
  Vec3 cell_velocity(std::size_t c) const;  ///< mean of the two faces per axis [m/s]
  /// Trilinear, periodic interpolation at a point [m] (any point; wrapped into the box).
  Vec3 velocity_at(const Vec3& x_m) const;   ///< u_g [m/s]
  double eps_at(const Vec3& x_m) const;      ///< eps_g [-]
  /// Total pressure gradient grad P = grad p' + G [Pa/m] at a point: the periodic part from the
  /// face gradients (which never see the jump G_a L_a of P at a periodic face), plus G.
  Vec3 pressure_gradient_at(const Vec3& x_m) const;
  /// Total pressure P = p' + G.x [Pa] with x wrapped into [0, L): it jumps by G_a L_a across a
  /// periodic face, so never difference it across one (use pressure_gradient_at).
  double pressure_at(const Vec3& x_m) const;
  Vec3 total_momentum() const;   ///< sum over a-faces of rho eps_f u_a V_cell [kg m/s]
  double total_mass() const;     ///< sum over cells of rho eps V_cell [kg]
  /// max over cells of |(eps^{n+1} - eps^n)/dt + div(eps_f^{n+1} u^{n+1})| of the last step [1/s]
  /// (as eps^{n+1} - eps^n = dt r: max |r + div(eps_f u)|).
  double continuity_residual() const;
  /// div(eps_f u) per cell [1/s].
  std::vector<double> mass_flux_divergence() const;

  // ---- checkpoints ---------------------------------------------------------------------------
  /// Every mutable field (time, eps, rate, u, S, p', the pressure solver's warm starts); with
  /// restore() a run continues bit for bit. The grid and params must match on restore.
  Json state() const;
  void restore(const JsonIn& state);

  static constexpr double kRateMeanTol = 1e-9;  ///< round-off of a deposited, volume-conserving rate

 private:
  /// The explicit right-hand side R_a of the momentum balance on every face [N/m^3] at time t
  /// with velocity u and fractions eps (cells) / eps_f (faces). Returns int (eps_f (rho g - G) + S) dV.
  Vec3 momentum_rhs(const FaceField& u, const std::vector<double>& eps, const FaceField& eps_f, double t,
                    FaceField& r);
  /// Projects u in place onto div(eps_f u) = -rate; phi is the warm start and the result.
  PoissonStats project(FaceField& u, double dt, std::vector<double>& phi);
  void face_fractions(const std::vector<double>& eps, FaceField& eps_f) const;
  void update_pressure_gradient();

  PeriodicGrid grid_;
  GasParams params_;
  std::unique_ptr<PressurePoisson> poisson_;  // on the heap, so that GasSolver is movable
  double time_s_ = 0;
  long steps_ = 0;
  std::vector<double> eps_, rate_, p_, phi1_, phi2_;
  FaceField u_, eps_f_, src_, gp_;
  SourceFunction source_fn_;
  // work arrays
  FaceField r0_, r1_, m0_, u1_, src_work_;
  std::vector<double> eps_new_, div_, work_;
  FaceField eps_f_new_;
};

}  // namespace cohbench::gas
