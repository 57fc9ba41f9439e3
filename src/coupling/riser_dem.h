// cohbench coupling — the DEM of the unbounded riser with two-way gas coupling.
//
// Model card
//   Name: CFD-DEM of a fully periodic gas-solid riser (Kellogg et al. 2023, Sec. 2.2.1 and 2.2.3,
//     Eqs. 29-31, Table 3, App. A), the DEM the paper compares its continuum with (Fig. 4).
//   Particles (Eq. 29): m dv/dt = F_coh + F_cont + m g + F_drag - V_p grad P, the contact and
//     cohesion laws of the shear DEM (src/dem/system.h, its pair loop unchanged) and the rest
//     through the engine's per-particle external-force hook:
//       F_drag = 3 pi mu_g d (1 - phi)^2 F(phi, Re) (u_g - v)   (App. A, src/kinetic/drag_bso.h,
//                the same code the continuum uses), Re = rho_g (1 - phi) |u_g - v| d / (2 mu_g);
//       grad P = G + grad p': G = the uniform mean gradient that balances the weight of the whole
//                system (gas + solids) per unit volume, so the mixture does not accelerate (the
//                continuum's Delta P / H), p' the periodic part of the gas pressure.
//   Gas (Eqs. 30-31): src/gas/gas_solver.h on the box's periodic MAC grid (cells of
//     riser.grid_ratio d_1), driven by G, with eps_g = 1 - (deposited solids fraction) and the
//     drag reaction deposited as its momentum source.
//   Coupling (filter.h, self_response.h; docs/theory-riser-dem.md): one gas step per M coupling
//     intervals of K DEM steps (M = riser.intervals_per_gas_step, default 1), M K dt <= the gas
//     stable step (and, with riser.gas_drag_courant > 0 (default 1), M K dt lambda_max <= that
//     number, lambda_max the largest drag relaxation rate of the gas). At the start of an interval the gas
//     velocity and solids fraction are gathered at the particles with the filtered kernel and
//     frozen for the interval; the drag coefficient beta_i is evaluated once per interval, the
//     drag force beta_i (u_i - v_i) every DEM step. The pressure gradient is gathered at the start
//     of the gas step and frozen over its M intervals. The particle's own steady disturbance is
//     removed (u_i = gathered + M(|slip|) F_i, F_i the mean drag of the previous gas step, the one
//     the gas received) and its own volume is removed from the gathered phi. At the end of each
//     interval its drag impulse is deposited (with the stencils it was gathered with); after the
//     M-th, the new solids fraction is deposited and the gas advanced one step of M K dt with
//     d eps_g/dt = (new - old)/(M K dt).
//   Conservation (to round-off): gas volume; particle volume on the grid; mixture momentum —
//     the drag impulse is the same on both sides, G and gravity balance exactly, and the particles
//     receive the pressure impulse -dt sum_faces grad p' eps_s,f V_cell of the gas step just taken
//     (over the next interval, scaled by the ratio of the two interval lengths), which cancels the
//     gas's -dt sum eps_g,f grad p' V_cell because eps_g,f + eps_s,f = 1 and grad p' is periodic.
//   phi in App. A: riser.drag_fraction = local (the filtered solids fraction at the particle,
//     own volume removed; default) or mean (the box's eps_s, as the homogeneous continuum). At the
//     sweep point eps_s = 0.01 the local value straddles App. A's branch switch; the two choices
//     bracket the effect (docs/theory-riser-dem.md, "The phi = 0.01 branch").
//   Frame: computed in the frame of zero mixture momentum; reported velocities are shifted so
//     that the mean gas velocity is riser.target_gas_velocity (0.515 m/s, Table 3), as the
//     continuum does (src/continuum/riser_solver.cpp).
//   Agglomerates: connected components of the bond graph (the shear DEM's union-find,
//     src/dem/observe_snapshot.h); per size i = 1..S and above S: phi_i (fraction of primary
//     particles), u_i (mean vertical centre-of-mass velocity), slip u_g - u_i, theta_i (mean of
//     |V - <V>_i|^2 / 3 over the size's agglomerates, per unit mass), J_i = rho_s eps_s phi_i u_i.
//   Units: SI throughout.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/json.h"
#include "core/json_read.h"
#include "core/progress.h"
#include "core/stop.h"
#include "core/rng.h"
#include "coupling/riser_collisions.h"
#include "dem/system.h"
#include "gas/gas_solver.h"
#include "scene/scene.h"

namespace cohbench::coupling {

enum class DragFraction { Local, Mean };

/// Everything a riser run needs, resolved from the riser scene. SI units.
struct RiserDemSpec {
  std::array<double, 3> box_m{};      ///< W, H, W [m] (riser.width, riser.height)
  double diameter_m = 64e-6;          ///< d_1 [m]
  double density_kg_m3 = 2500.0;      ///< rho_s [kg/m^3]
  double solids_fraction = 0.01;      ///< eps_s of the box [-] (N pi d^3 / (6 V) after rounding N)
  int particles = 0;                  ///< N
  double gravity_m_s2 = 9.81;         ///< |g| [m/s^2], acting in -y
  double target_gas_velocity_m_s = 0.515;
  double filter_width_m = 0.0;        ///< sigma [m]
  bool self_correction = true;
  DragFraction drag_fraction = DragFraction::Local;
  bool frozen = false;                ///< particles held fixed (the frozen-array verification)
  double duration_s = 1.0;
  double averaging_start_s = 0.5;
  double output_interval_s = 1e-3;
  double checkpoint_interval_s = 0.05;
  double gas_step_fraction = 0.9;     ///< M K dt <= this * the gas stable step
  int intervals_per_gas_step = 1;     ///< M: coupling intervals (of K DEM steps) per gas step, >= 1
  double gas_drag_courant = 1.0;      ///< M K dt <= this / lambda_max (the drag Courant limit); 0 = none
  int sizes = 5;                      ///< S
  int summary_blocks = 10;
  gas::GridSpec grid;
  gas::GasParams gas;
  dem::DemConfig dem;
  bool collision_tracking = false;    ///< riser.collision_tracking (observers only)
  RiserCollisionSpec collisions;      ///< its sampling and definition (filled whether on or not)
};

/// The spec of the scene (riser scene keys); particles > 0 overrides the eps_s-derived count.
/// Throws InvalidParameter.
RiserDemSpec riser_dem_spec(const scene::Scene& s, int particles_override = 0);

/// The slip [m/s] of a homogeneous suspension at solids fraction phi in [0, 0.64) under the run's
/// force balance, 3 pi mu d (1 - phi)^2 F(phi, Re(s)) s = V_p (rho_s - rho_g) g V_g / V (App. A;
/// GSL Brent): the steady momentum balance (Eq. 20) of the continuum with singlets only; phi = 0
/// is the isolated sphere's terminal slip. A function of the spec alone.
double homogeneous_slip(const RiserDemSpec& spec, double phi);

/// One sample of the observers.
struct RiserSample {
  double t_s = 0;
  std::vector<double> phi, flux, theta, slip, u;  ///< per size 1..S (flux J_i [kg/(m^2 s)], u_i reported frame)
  double phi_above = 0, flux_total = 0, u_gas = 0;  ///< u_gas: computed frame [m/s]; flux_total = sum_i<=S J_i
  double flux_above = 0;                    ///< J of the particles in agglomerates above S [kg/(m^2 s)]
  double flux_all = 0;                      ///< rho_s eps_s <v_y> over all particles, reported frame [kg/(m^2 s)]
  std::array<double, 3> theta_axes{};       ///< theta_x, theta_y, theta_z of the particles [m^2/s^2]
  // Structure (docs/theory-figure4.md, "What the continuum assumes"), on bins of 4 x 4 x 4 gas cells:
  double dispersion_index = 0;              ///< var(count per bin) / mean(count per bin) (1: uniform random)
  double axial_rms_over_poisson = 0;        ///< rms of phi(y)/phi - 1 over y-slabs of 4 cells / its Poisson value
  double theta_global = 0;                  ///< sum |v - <v>|^2 / (3 (N - 1)) over all particles [m^2/s^2]
  double theta_local = 0;                   ///< the same about each bin's own mean velocity (pooled) [m^2/s^2]
  double momentum_balance = 0;              ///< |P_gas + P_s + pending|_y / (|P_gas| + |P_s|)_y [-]
  double momentum_total_y = 0;              ///< P_gas + P_s + pending, y [kg m/s]
  double gas_mass_error = 0;                ///< |m_g - m_g0| / m_g0 [-]
  double kinetic_energy_solids = 0, kinetic_energy_gas = 0;  ///< computed frame [J]
  double drag_power = 0;                    ///< sum beta |u_i - v|^2 [W] (dissipated by drag)
  int dem_steps_per_gas_step = 0;
  // The gas step (docs/theory-riser-dem.md, "The gas step"): the last one taken and the limits of
  // the next (gas::StableSteps; infinite where a limit does not apply), and the largest drag
  // relaxation rate of the gas, max over cells of B_c / (rho_g eps_g,c) with B = G T^T beta / V_cell
  // the deposited drag coefficients [kg/(m^3 s)] (what the explicit drag source does to the gas
  // velocity per second; times gas_dt_s it is the step's drag Courant number). NaN before a step.
  double gas_dt_s = 0;
  double gas_dt_advective_s = 0, gas_dt_viscous_s = 0, gas_dt_central_s = 0;
  double gas_drag_rate_max_1_s = 0;
};

/// The coupled system: a DEM engine (rectangular periodic box, rate 0) plus the gas.
class RiserDem {
 public:
  RiserDem(const RiserDemSpec& spec, std::vector<dem::Particle> particles);
  RiserDem(const RiserDem&) = delete;
  RiserDem& operator=(const RiserDem&) = delete;

  /// A uniform gas velocity [m/s] (initial condition; e.g. the one that makes the mixture
  /// momentum zero when the particles start moving).
  void set_uniform_gas_velocity(const std::array<double, 3>& u_m_s);
  /// An observer called after every DEM step whose count is a multiple of `every` (>= 1). It
  /// reads the system and must not change it (the collision observer, riser_collisions.h).
  using StepObserver = std::function<void(const dem::DemSystem&)>;
  void set_step_observer(StepObserver f, std::int64_t every);
  /// One gas step: M coupling intervals of K DEM steps each, then the gas step. Throws NumericalFailure.
  void advance();
  double time() const { return gas_.time(); }  ///< the gas clock [s] (frozen particles do not step)
  const dem::DemSystem& system() const { return *sys_; }
  const gas::GasSolver& gas() const { return gas_; }
  const RiserDemSpec& spec() const { return spec_; }
  /// The observers' sample of the current state.
  RiserSample sample() const;
  /// Mean drag force per particle over the last interval [N] and its App. A prediction at the
  /// box's eps_s and the mean interstitial slip (frozen-array check).
  std::array<double, 2> mean_drag_y() const;
  /// The isolated-sphere terminal slip of App. A's drag under this run's forces [m/s]:
  /// 3 pi mu d F(0, Re(s)) s = V_p (rho_s - rho_g) g V_g / V (GSL Brent root).
  double isolated_terminal_slip() const { return coupling::homogeneous_slip(spec_, 0.0); }
  double homogeneous_slip(double phi) const { return coupling::homogeneous_slip(spec_, phi); }
  /// Mean interstitial gas velocity (gas momentum / gas mass) [m/s], computed frame.
  std::array<double, 3> mean_gas_velocity() const;
  std::int64_t dem_steps() const { return sys_->steps(); }
  std::int64_t gas_steps() const { return gas_.steps(); }
  double gas_seconds() const { return gas_s_; }
  std::int64_t pressure_iterations() const { return cg_total_; }  ///< CG iterations summed over the gas steps
  int max_pressure_iterations() const { return cg_max_; }         ///< of one gas step
  double coupling_seconds() const { return coupling_s_; }

  Json state() const;
  void restore(const JsonIn& j);

 private:
  void gather();    // start of a gas step: filter the gas fields, gather_particles(), the pressure gradient
  void gather_particles();   // start of an interval: per-particle u_i, phi_i, beta_i from the filtered fields
  void deposit_drag(double dt_g);  // end of an interval: its drag reaction onto the gas source
  void finish(double dt_g);  // end of the gas step's intervals: eps_g rate and one gas step
  /// lambda_max = max over cells of B_c / (rho_g eps_g,c) [1/s], B = G T^T beta / V_cell deposited
  /// with the transfer's current stencils; NaN when beta or the stencils are not set.
  double drag_rate_max() const;

  RiserDemSpec spec_;
  std::unique_ptr<dem::DemSystem> sys_;
  gas::GasSolver gas_;
  struct Impl;
  std::shared_ptr<Impl> impl_;  // coupling state (kernels, per-particle arrays)
  double gas_s_ = 0, coupling_s_ = 0;
  std::int64_t cg_total_ = 0;
  int cg_max_ = 0;
  StepObserver observer_;
  std::int64_t observe_every_ = 1;
};

struct RiserDemOptions {
  std::uint64_t seed = kDefaultSeed;
  int replicate = 0;
  std::filesystem::path out_dir;
  int threads = 0;
  int particles_override = 0;
  /// Testing seam: stop (as if killed) after the first checkpoint at or after this time [s]; < 0 = off.
  double stop_after_s = -1;
  double snapshot_interval_s = 0;  ///< > 0: particle (extended XYZ) and gas (VTK) snapshots
  /// Polled after every gas step: when it asks to stop, the run writes a checkpoint at that step
  /// and returns unfinished with `interrupted` set (resume_riser_dem continues it bit for bit).
  const StopSignal* stop = nullptr;
};

struct RiserDemResult {
  Json stats, summary;
  bool finished = false;
  bool interrupted = false;  ///< stopped by opt.stop; the checkpoint holds the state at the stop
};

/// A fresh run of the riser scene (random non-overlapping positions, particles and gas at rest).
RiserDemResult run_riser_dem(const scene::Scene& s, const RiserDemOptions& opt, ProgressSink* progress = nullptr);
/// Continues the run in dir from its checkpoint, bit for bit.
RiserDemResult resume_riser_dem(const std::filesystem::path& dir, const RiserDemOptions& opt,
                                ProgressSink* progress = nullptr);

inline constexpr const char* kRiserCheckpointFormat = "cohbench-riser-dem-checkpoint/1";

}  // namespace cohbench::coupling
