// cohbench dem — homogeneous granular-gas runs of the engine, for its physics verification
// (V-LE-002 .. V-LE-005) and its benchmark: an elastic or inelastic gas, at rest (cooling) or in
// steady simple shear under Lees-Edwards boundaries, with time series of the granular
// temperature, the total energy and the collision count.
//
// Model card
//   What: a driver over dem::DemSystem (no new physics). Particles: monodisperse frictionless
//     spheres, Hertz + damping (src/contact/hertz.h), no cohesion, no gravity, no gas.
//   Granular temperature (docs/conventions.md, "Units and symbols"; "## DEM engine"):
//     theta = sum m |v - u_stream(y)|^2 / (3 sum m)  [m^2/s^2], u_stream = gamma_dot (y - L/2) x_hat.
//     (For the homogeneous runs the total momentum is zero, so no further mean is removed.)
//   Collision count: contact onsets (docs/conventions.md "## DEM engine"); the collision rate
//     per unit volume omega_11 = onsets / (V t) is what Eq. (17) predicts for distinct events.
//   Units: SI.
//   References: [Kellogg2023] Sec. 2.1 (scene), Eq. (17); [Haff1983] homogeneous cooling;
//     [Lun1984] kinetic-theory shear viscosity and collisional dissipation.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/system.h"

namespace cohbench::dem {

/// One homogeneous run. SI units.
struct GasRunSpec {
  int particles = 471;                   ///< N
  double solids_fraction = 0.1;          ///< eps_s [-]
  double diameter_m = 64e-6;             ///< d [m]
  double density_kg_m3 = 2500.0;         ///< rho_s [kg/m^3]
  double youngs_modulus_pa = 10e6;       ///< E [Pa]
  double poisson_ratio = 0.3;            ///< nu [-]
  double restitution = 1.0;              ///< e_int [-] (1: elastic)
  DampingForce damping_force = DampingForce::Clipped;
  Integrator integrator = Integrator::SemiImplicitEuler;
  double steps_per_contact_time = 50.0;  ///< dt = t_c(reference speed) / this
  double reference_impact_speed_m_s = 1.0;
  double shear_rate_1_s = 0.0;           ///< gamma_dot [1/s] (constant)
  double theta0_m2_s2 = 1e-3;            ///< initial theta [m^2/s^2] (Gaussian peculiar velocities)
  double warmup_s = 0.0;                 ///< discarded before sampling starts [s]
  double duration_s = 0.01;              ///< sampled time [s]
  int samples = 200;                     ///< samples over duration_s (>= 10)
  std::uint64_t seed = 1;
  int threads = 0;                       ///< OpenMP threads (0: default)
  /// Also run the shear pipeline's collision tracker (dem::EventTracker on the bond list, sampled
  /// every K steps with K dt <= t_c/10, tau_settle = 10 t_c): the collisions it counts are what
  /// `cohbench shear` would count (V-EXT-002).
  bool track_collisions = false;
};

struct GasRunResult {
  double dt_s = 0, box_length_m = 0, number_density_m3 = 0, contact_time_s = 0;
  std::int64_t steps = 0;                          ///< steps taken in total (warm-up included)
  std::vector<double> t_s;                         ///< sample times since the start of sampling [s]
  std::vector<double> theta_m2_s2;                 ///< theta at each sample [m^2/s^2]
  std::vector<double> energy_J;                    ///< lab kinetic + Hertz elastic energy [J]
  std::vector<double> collisions;                  ///< onsets since the start of sampling [-]
  double theta0_sampled_m2_s2 = 0;                 ///< theta at the start of sampling
  double mean_theta_m2_s2 = 0;                     ///< time average over the sampling window
  double stderr_theta_m2_s2 = 0;                   ///< standard error from 10 block averages
  double mean_sqrt_theta_m_s = 0;                  ///< time average of sqrt(theta) [m/s]
  double collisions_total = 0;                     ///< onsets in the sampling window
  double collision_rate_m3_s = 0;                  ///< omega = onsets / (V duration) [1/(m^3 s)]
  double max_energy_deviation_rel = 0;             ///< max |E - E0| / E0 over the samples
  /// track_collisions: singlet-singlet (1,1) collisions started in the sampling window and decided
  /// by the end of the run (the tracker keeps running past the window until they are), by outcome;
  /// collisions with a body of two or more particles in contact at that moment, apart.
  double tracked_collisions = 0, tracked_agglomerations = 0, tracked_breakages = 0, tracked_rebounds = 0;
  double tracked_with_clusters = 0;
  double tracked_started = 0;                      ///< body-pair onsets in the window (tracker)
  /// track_collisions: the singlets' time-averaged number density [1/m^3] and temperature
  /// [m^2/s^2] over the tracker's samples in the window: bodies of the bond graph with one member,
  /// as `cohbench shear` writes n_1 and theta_1 (a particle touching another is not a singlet while
  /// the contact lasts). The (1,1) collisions pair with n_1, not with N/V: Eq. (17) for
  /// singlet-singlet collisions is omega_11 = 2 n_1^2 d^2 g0 sqrt(pi theta).
  double mean_singlet_number_density_m3 = 0;
  double mean_singlet_theta_m2_s2 = 0;
  double particle_steps_per_second = 0;            ///< wall-clock throughput of the whole run
  CostSplit cost;
};

/// Builds the system (random non-overlapping placement, streaming + Gaussian peculiar velocities
/// of variance theta0 per component, total peculiar momentum removed), runs warm-up and samples.
/// Throws InvalidParameter on a bad spec.
GasRunResult run_gas(const GasRunSpec& spec, ProgressSink* progress = nullptr);

/// The DemConfig run_gas uses (dt rule, box side from N and eps_s).
DemConfig gas_config(const GasRunSpec& spec);

/// Measured head-on restitution coefficient of two particles of the spec at impact speed v
/// [m/s] with the spec's integrator and dt (velocity ratio after/before, one collision).
double measured_restitution(const GasRunSpec& spec, double impact_speed_m_s);

/// Lun et al. (1984) steady simple shear of inelastic hard spheres: theta = f2 d^2 gamma_dot^2 / f5
/// [m^2/s^2], f2 the shear-viscosity and f5 the dissipation function, with g0 the
/// Carnahan-Starling value at eps_s (src/kinetic/radial_distribution.h).  [Lun1984, Eqs. for f2, f5]
double lun_simple_shear_theta(double restitution, double solids_fraction, double diameter_m, double shear_rate_1_s);
/// Homogeneous cooling rate constant A of d theta/dt = -A theta^{3/2} [1/m]:
/// A = (8/sqrt(pi)) (1 - e^2) eps_s g0 / d (Lun et al. 1984 dissipation, Carnahan-Starling g0), so
/// theta(t) = theta0 / (1 + A sqrt(theta0) t / 2)^2 (Haff's law).  [Haff1983]; [Lun1984]
double haff_cooling_constant(double restitution, double solids_fraction, double diameter_m);

}  // namespace cohbench::dem
