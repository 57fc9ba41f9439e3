// Scene keys: gas phase and unbounded riser (Table 3, Sec. 2.2), and the numerics and open model
// choices of the homogeneous continuum riser (continuum.*). Owned by src/continuum; every
// choice is explained in docs/theory-riser.md.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_riser_keys(Schema& s) {
  const std::vector<std::string> riser = {kRiserScene};
  s.real("gas.density", 0.97, "kg/m^3", Range::positive(), "rho_g, gas (air) density (Table 3)", riser);
  s.real("gas.viscosity", 1.8335e-5, "Pa s", Range::positive(), "mu_g, gas (air) viscosity (Table 3)", riser);
  s.real("riser.target_gas_velocity", 0.515, "m/s", Range::non_negative(), "u_g,y, target mean gas velocity (Table 3)", riser);
  s.real("riser.width", 0.3234375e-2, "m", Range::positive(), "W = L, system width and depth (Table 3)", riser);
  s.real("riser.height", 1.4375e-2, "m", Range::positive(), "H, system height (Table 3)", riser);
  s.real("riser.grid_ratio", 2.0, "-", Range::positive(), "dx/d_1, CFD grid size (Table 3)", riser);
  s.real("riser.gravity", 9.81, "m/s^2", Range::non_negative(), "|g|, gravity acting in -y (Sec. 2.2.1)", riser);
  s.real("riser.solids_fraction", 0.01, "-", Range::open(0.0, 0.64), "eps_s, total solid volume fraction of a single run", riser);
  s.real_list("riser.solids_fraction_sweep", {0.0075, 0.01, 0.0125, 0.015, 0.0175, 0.02}, "-", Range::open(0.0, 0.64), 1, 1000,
              "eps_s values of the sweep (Sec. 2.2.1, Fig. 4: 0.0075 to 0.02)", riser);
  s.real("riser.initial_theta", 1e-4, "m^2/s^2", Range::positive(), "T_i/m_i at t = 0 (Sec. 2.2.2)", riser);

  // ---- DEM riser with two-way gas coupling (src/coupling/riser_dem.h, docs/theory-riser-dem.md) ----
  s.real("riser.filter_width_over_diameter", 3.0, "-", Range::closed(0.0, 100.0),
         "sigma/d_1: standard deviation of the Gaussian coupling filter (0 = cloud-in-cell only)", riser);
  s.boolean("riser.self_correction", true,
            "remove each particle's own steady disturbance from the gathered gas velocity (self_response.h)", riser);
  s.choice("riser.drag_fraction", "local", {"local", "mean"},
           "phi in App. A's drag: the filtered solids fraction at the particle (own volume removed) or the box's eps_s",
           riser);
  s.boolean("riser.frozen_particles", false, "hold the particles fixed (frozen-array verification)", riser);
  s.real("riser.duration", 1.0, "s", Range::open_closed(0.0, 1000.0), "simulated time of a DEM riser run", riser);
  s.real("riser.averaging_start", 0.5, "s", Range::non_negative(),
         "start of the averaging window of the DEM riser summary (window = [this, riser.duration])", riser);
  s.real("riser.output_interval", 1e-3, "s", Range::open_closed(0.0, 10.0), "DEM riser time-series interval", riser);
  s.real("riser.checkpoint_interval", 0.05, "s", Range::open_closed(0.0, 1000.0), "DEM riser checkpoint interval",
         riser);
  s.real("riser.gas_step_fraction", 0.9, "-", Range::open_closed(0.0, 1.0),
         "gas step M K dt as a fraction of the gas stable step (M = riser.intervals_per_gas_step coupling intervals "
         "of K DEM steps)", riser);
  s.integer("riser.intervals_per_gas_step", 1, Range::closed(1, 16),
            "coupling intervals M per gas step: the gas velocity, solids fraction and drag coefficient are gathered "
            "at the particles M times per gas step and the drag impulses of the M intervals deposited "
            "(docs/theory-riser-dem.md \"The gas step\")", riser);
  s.real("riser.gas_drag_courant", 1.0, "-", Range::closed(0.0, 1.0),
         "largest drag Courant number lambda_max K dt of a coupling interval (lambda: the gas's drag relaxation "
         "rate, docs/theory-riser-dem.md \"The gas step\"); 0 = no such limit", riser);
  s.choice("riser.gas_scheme", "heun_incremental", {"heun", "euler", "heun_incremental"},
           "gas time scheme (src/gas/gas_solver.h): heun (two pressure solves per gas step), euler (one, first order), "
           "heun_incremental (Heun with one pressure solve: its first stage uses the previous pressure)",
           riser);
  s.real("riser.gas_cfl", 1.0, "-", Range::open_closed(0.0, 1.0),
         "advective Courant number of the gas stable step, cfl / sum_a (max|u_a|/h_a) (src/gas/gas_solver.h)", riser);
  s.real("riser.gas_viscous_safety", 1.0, "-", Range::open_closed(0.0, 1.0),
         "fraction of the gas's explicit viscous and central-advection limits taken by its stable step "
         "(src/gas/gas_solver.h; benchmarks/results/riser_dem.md \"The gas step's limits\")", riser);
  s.choice("riser.gas_preconditioner", "fft", {"fft", "jacobi", "incomplete_cholesky"},
           "preconditioner of the gas pressure solve (src/gas/pressure_poisson.h); the results agree to the solver "
           "tolerance, the cost differs (benchmarks/results/gas_solver.md)", riser);
  s.integer("riser.summary_blocks", 10, Range::closed(2, 1000), "blocks of the DEM riser summary's standard errors", riser);
  // Collision observer of the DEM riser (src/coupling/riser_collisions.h): off by default, it
  // costs a sample every t_c/10. Its definition and defaults are the shear DEM's (shear.* keys).
  s.boolean("riser.collision_tracking", false,
            "run the shear DEM's collision tracker on the riser (outcomes per size pair, impact speeds, daughters; "
            "docs/theory-riser-dem.md \"Collisions\")", riser);
  s.real("riser.collision_sample_contact_times", 0.1, "-", Range::open_closed(0.0, 0.1),
         "collision observer sample interval K*dt as a fraction of t_c (as shear.sample_contact_times)", riser);
  s.real("riser.collision_settle_contact_times", 10.0, "-", Range::closed(1.0, 1000.0),
         "tau_settle / t_c of the riser's collision tracker (as shear.settle_contact_times)", riser);
  s.real("riser.collision_decide_contact_times", 5.0, "-", Range::closed(0.0, 1000.0),
         "tau_decide / t_c of the riser's collision tracker (as shear.decide_contact_times); <= "
         "riser.collision_settle_contact_times", riser);
  s.real("riser.collision_max_contact_times", 100.0, "-", Range::closed(1.0, 1e5),
         "tau_max / t_c of the riser's collision tracker (as shear.max_collision_contact_times); >= "
         "riser.collision_settle_contact_times", riser);
  s.add_event_time_check("riser.collision_settle_contact_times", "riser.collision_decide_contact_times",
                         "riser.collision_max_contact_times");

  // ---- continuum riser: numerics (Boost.Odeint) ----
  s.choice("continuum.stepper", "dopri5", {"dopri5", "cash_karp54", "msbdf"},
           "error-controlled ODE stepper: Dormand-Prince 5(4) or Cash-Karp 5(4) (Boost.Odeint), or the stiff "
           "GSL variable-order BDF with a finite-difference Jacobian", riser);
  s.real("continuum.abs_tol", 1e-10, "-", Range::open(0.0, 1.0),
         "absolute error tolerance on the scaled state (n_i/N0, phi_i u_i, phi_i theta_i, u_g)", riser);
  s.real("continuum.rel_tol", 1e-8, "-", Range::open(0.0, 1.0), "relative error tolerance of the stepper", riser);
  s.real("continuum.steady_tol", 1e-6, "1/s", Range::open(0.0, 1.0),
         "steady state when the residual (largest relative rate of change, docs/theory-riser.md) is below this", riser);
  s.real("continuum.check_interval", 0.02, "s", Range::positive(), "simulated time between steady-state residual checks", riser);
  s.real("continuum.max_time", 200.0, "s", Range::positive(), "simulated time after which a run that is not steady fails", riser);
  s.integer("continuum.max_steps", 2000000, Range::closed(1, 1e12),
            "stepper steps (accepted + rejected) after which a transient that is not steady fails: a bound on the "
            "work that does not depend on the machine", riser);
  s.real("continuum.initial_dt", 1e-6, "s", Range::positive(), "first trial step of the adaptive stepper", riser);
  // ---- continuum riser: choices the printed model leaves open (ERRATA) ----
  s.choice("continuum.generation_split", "mass", {"mass", "equal"},
           "share of the pair drag generation C_ip (u_i-u_p)^2 given to size i: m_p/(m_i+m_p) (binary-collision split) or 1/2",
           riser);
  s.boolean("continuum.gas_damping", false, "add the gas damping sink -3 K_g,i theta_i to Eq. 21 (absent as printed)", riser);
  s.choice("continuum.gas_gravity", "consistent", {"consistent", "none"},
           "gas weight: in both dP/H and Eq. 28 (consistent with Eq. 20) or in neither", riser);
  s.real("continuum.empty_size_weight", 1e-12, "-", Range::open_closed(0.0, 1e-3),
         "w: u_i, theta_i of a (nearly) empty size are regularised towards the mixture values with this weight", riser);
  s.choice("continuum.like_pair_counting", "distinct", {"distinct", "printed"},
           "like pairs i-i in Eqs. 9-12: omega_ii counts distinct events (1/(1 + delta_ii) inside, the convention the "
           "inputs were inverted with) or as printed without it (i-i rates doubled; docs/theory-figure4.md)", riser);
  s.choice("continuum.birth_death_energy", "carried", {"carried", "none"},
           "granular energy moved by births and deaths (docs/theory-riser.md item 3) or none (Eq. 21 as printed)", riser);
  s.choice("continuum.drag_branch_at_switch", "dilute", {"dilute", "dense"},
           "App. A at eps_s = 0.01 exactly: the dilute branch (phi <= 0.01, as printed) or the dense one (phi -> 0.01+)",
           riser);
  s.boolean("continuum.aggregation", true, "aggregation births and deaths (Eqs. 9-10, 15)", riser);
  s.boolean("continuum.breakage", true, "breakage births and deaths (Eqs. 11-12, 14, 16)", riser);
}

}  // namespace cohbench::scene
