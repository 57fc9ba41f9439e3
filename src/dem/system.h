// cohbench dem — the soft-sphere DEM engine: N spheres in a fully periodic cube with
// Lees–Edwards (sliding-brick) boundaries, the only stateful part of the library.
//
// Model card
//   Model: soft-sphere DEM of frictionless spheres (Sec. 2.1.2): Newton's second law, Eq. (1)
//     m dv/dt = F_cont + F_coh, with F_cont the Hertz contact force with viscous damping
//     (Table 2, src/contact/hertz.h) and F_coh the capillary force of Eqs. (2)-(7) through the
//     surrogate the scene selects (src/cohesion/capillary_surrogates.h). Only the physics the
//     scene names is active: no gravity, no gas.
//   References: [Kellogg2023] (Sec. 2.1.1-2.1.2, Table 1, Table 2); Lees & Edwards 1972
//     [LeesEdwards1972] for the sheared periodic images; Allen & Tildesley [AllenTildesley2017]
//     Sec. 5.3 (Verlet and cell lists), Sec. 11.3 (Lees-Edwards).
//   Geometry: cube [0, L)^3. Shear of the x velocity in the y direction: the periodic image of
//     the box above (y + L) is displaced by +offset in x and moves with +gamma_dot L in x.
//     d offset / dt = gamma_dot(t) L; the offset is kept in [0, L) (equivalent modulo L).
//   Streaming profile (docs/conventions.md, "## DEM"): u_stream(y) = gamma_dot (y - L/2) x_hat
//     for y in [0, L). The peculiar velocity is c = v - u_stream(y).
//   Crossing the sheared faces: a particle leaving through y = L re-enters at y - L with
//     x -> x - offset and v_x -> v_x - gamma_dot L (and the reverse through y = 0).
//   Sign convention (docs/conventions.md): r_ij = r_i - r_j (minimum image with the current
//     offset), n_ij = r_ij/|r_ij| from j to i, overlap delta = R_i + R_j - |r_ij|, surface gap
//     D = -delta; a positive normal force is repulsive and acts on i along +n_ij.
//   Units: SI throughout (m, kg, s, N, J). Rates in 1/s.
//   Validity: cutoff (largest R_i + R_j + cohesion range + skin) below L/2, so that at most one
//     image of a particle interacts with another (checked at construction).
//   Determinism: every particle sums its own forces over a full neighbour list in a fixed order
//     (no atomics, no reductions across threads), so a run is bitwise identical for any number
//     of OpenMP threads (tested in tests/dem_engine_test.cpp).
#pragma once
#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "contact/hertz.h"
#include "core/progress.h"

namespace cohbench::scene {
class Scene;
}

namespace cohbench::dem {

enum class Integrator {
  SemiImplicitEuler,  ///< v += F/m dt; x += v dt (symplectic; the paper's "Euler", ERRATA)
  VelocityVerlet,     ///< x += v dt + F/(2m) dt^2; F(x); v += (F_old + F_new)/(2m) dt
};
const char* integrator_name(Integrator i);

/// Damped Hertz normal force at the end of a contact: clipped at zero or literal (Table 2).
using DampingForce = contact::DampingForce;

/// One step of the shear protocol: the rate gamma_dot [1/s] held for duration [s].
struct ShearStep {
  double rate_1_s = 0.0;      ///< gamma_dot [1/s], >= 0
  double duration_s = 1.0;    ///< [s], > 0
};

/// Everything the engine needs besides the particles. SI units. Built from a scene by
/// dem_config(scene) or by hand in tests.
struct DemConfig {
  double box_length_m = 0.0;               ///< L [m], cube side, > 0 (when box_lengths_m is unset)
  /// The box policy: edge lengths (L_x, L_y, L_z) [m] of a rectangular periodic box, each > 0; all
  /// 0 (the default) selects the cube of side box_length_m. Shear (a protocol rate > 0) works in
  /// either: the image above is displaced in x by the offset (kept in [0, L_x)) and moves with
  /// gamma_dot L_y. The riser DEM uses a rectangular box at rate 0 (fully periodic).
  std::array<double, 3> box_lengths_m{0.0, 0.0, 0.0};
  /// The three edge lengths in effect [m].
  std::array<double, 3> box() const;
  /// Shear protocol, repeated cyclically (one cycle = one oscillation). A single step is a
  /// constant rate. The LE offset integrates gamma_dot continuously across steps.
  std::vector<ShearStep> protocol = {{0.0, 1.0}};
  Integrator integrator = Integrator::SemiImplicitEuler;
  double dt_s = 0.0;                       ///< time step [s], > 0

  // Contact (Table 2; one material for all particles).
  double youngs_modulus_pa = 10e6;         ///< E [Pa]
  double poisson_ratio = 0.3;              ///< nu [-]
  double restitution = 0.97;               ///< e_int [-], in (0, 1]; 1 = elastic (no damping)
  DampingForce damping_force = DampingForce::Clipped;

  // Cohesion (Eqs. 2-7), through the capillary surrogate the scene selects.
  bool cohesion = false;                   ///< F_coh active
  /// Magnitude of the attractive capillary force F_coh(D) [N] at surface gap D [m] (Eqs. 2-7,
  /// the surrogate of src/cohesion the scene selects; Eq. 3: constant for D <= D_min). The
  /// engine tabulates it once at construction on [D_min, D_rupture] (cohesion_table_points,
  /// linear interpolation in s = sqrt(D_rupture - D)), so the hot loop makes no indirect call.
  std::function<double(double)> cohesion_force_n;
  int cohesion_table_points = 4097;        ///< table size, >= 2
  double rupture_distance_m = 0.0;         ///< D_rupture [m]: F_coh = 0 for D >= this
  double min_separation_m = 0.15e-9;       ///< D_min [m]: F_coh(D <= D_min) = F_coh(D_min) (Eq. 3)

  double skin_m = 0.0;                     ///< Verlet skin [m]; <= 0 selects 0.2 * d_max
  int threads = 0;                         ///< OpenMP threads; 0 = the OpenMP default
};

/// Checks DemConfig (throws InvalidParameter naming the field, value and allowed range).
void validate(const DemConfig& c);

/// One particle, for building a system from an explicit list (tests, scripted collisions).
struct Particle {
  std::int64_t id = 0;                  ///< stable identifier (kept through wraps and restarts)
  double radius_m = 0.0;                ///< R_i [m]
  double mass_kg = 0.0;                 ///< m_i [kg]
  std::array<double, 3> position_m{};   ///< r_i [m]; wrapped into [0, L)^3 on construction
  std::array<double, 3> velocity_m_s{}; ///< v_i [m/s] (lab frame, streaming included)
};

/// The full dynamic state (for checkpoint/restart). Radii, masses and ids are part of it so a
/// restart can be checked against its configuration.
struct DemState {
  std::vector<std::int64_t> id;
  std::vector<double> radius_m, mass_kg;
  std::vector<double> x, y, z;          ///< positions [m], in [0, L)
  std::vector<double> vx, vy, vz;       ///< velocities [m/s], lab frame
  double offset_m = 0.0;                ///< Lees-Edwards offset [m], in [0, L)
  double time_s = 0.0;                  ///< simulated time [s]
  std::int64_t step = 0;                ///< steps taken (time = step * dt for a fresh run)
  std::uint64_t contact_onsets = 0;     ///< cumulative contact onsets (collisions) counted
  /// Per pair (i < j, ids' array indices) that was in contact at the last force evaluation;
  /// needed so that a restarted run counts the same collision onsets.
  std::vector<std::pair<int, int>> contacts;
  /// Forces of the last evaluation [N] (velocity Verlet evaluates the damping with the half-step
  /// velocity, so they cannot be recomputed from x, v). Empty: recomputed on set_state.
  std::vector<double> fx, fy, fz;
};

/// Wall-clock cost split of the engine [s], accumulated since construction or reset_timers().
struct CostSplit {
  double neighbours_s = 0.0;   ///< cell binning + Verlet list builds
  double forces_s = 0.0;       ///< pair loop (forces, contact flags, bonds)
  double integration_s = 0.0;  ///< kicks, drifts, wraps, displacement tracking
  double external_s = 0.0;     ///< the external-force hook (DemSystem::set_external_force)
  std::int64_t list_builds = 0;
};

/// Initial-state options (Sec. 2.1.1): random non-overlapping placement, velocities =
/// streaming profile + a small seeded random (Gaussian) part.
struct InitialState {
  int particles = 471;                 ///< N
  double diameter_m = 64e-6;           ///< d_1 [m]
  double density_kg_m3 = 2500.0;       ///< rho_s [kg/m^3]
  /// Standard deviation of each random velocity component [m/s]; < 0 selects
  /// 0.01 * gamma_dot_0 * d (a small fraction of the streaming difference across one diameter),
  /// or 0.01 m/s when the first protocol rate is 0.
  double random_velocity_m_s = -1.0;
  double min_gap_m = 0.0;              ///< extra clearance between surfaces at placement [m]
};

/// Random non-overlapping placement in the box of `cfg` (random sequential addition with a
/// cell grid; throws InvalidParameter if the packing cannot be reached, e.g. eps_s too high).
std::vector<Particle> random_particles(const DemConfig& cfg, const InitialState& init, std::uint64_t seed);

/// Minimum-image displacement r_i - r_j [m] in a Lees-Edwards box of side L with offset
/// (image of the box above displaced by +offset in x). Inputs wrapped or not (within one box).
std::array<double, 3> minimum_image(const std::array<double, 3>& ri, const std::array<double, 3>& rj,
                                    double box_length_m, double offset_m);
/// Same, also returning the image shift of j in y in box units (-1, 0, +1): the relative
/// velocity v_i - v_j of the pair gains -shift_y * gamma_dot * L in x.
std::array<double, 3> minimum_image(const std::array<double, 3>& ri, const std::array<double, 3>& rj,
                                    double box_length_m, double offset_m, int& shift_y);
/// Same in a rectangular box (L_x, L_y, L_z) [m] (offset in x, applied across the y faces).
std::array<double, 3> minimum_image(const std::array<double, 3>& ri, const std::array<double, 3>& rj,
                                    const std::array<double, 3>& box_m, double offset_m, int& shift_y);

/// Streaming velocity u_x(y) = gamma_dot (y - L/2) [m/s] (docs/conventions.md "## DEM").
inline double streaming_velocity(double y_m, double rate_1_s, double box_length_m) {
  return rate_1_s * (y_m - 0.5 * box_length_m);
}

/// Hertz contact time [s] of two equal spheres at impact speed v (the dt reference of the
/// scene): t_c = 2.87 (m_eff^2 / (R_eff E_eff^2 v))^{1/5} [Johnson1985].
double hertz_contact_time(double radius_m, double mass_kg, double youngs_modulus_pa,
                          double poisson_ratio, double impact_speed_m_s);

/// DemConfig from the oscillating-shear scene (dt = t_c / dem.steps_per_contact_time; refuses
/// dt > t_c/10 unless dem.allow_underresolved_dt). Throws InvalidParameter.
DemConfig dem_config(const scene::Scene& s);
/// The particle physics of either scene into c: contact (Table 1, Table 2), dt = t_c /
/// dem.steps_per_contact_time (refused above t_c/10 unless dem.allow_underresolved_dt) and the
/// capillary cohesion (Eqs. 2-7) when cohesion.enabled. Throws InvalidParameter.
void apply_particle_physics(DemConfig& c, const scene::Scene& s);
/// F_coh(D) of Eqs. (2)-(7) (the scene's surrogate) and D_min, D_rupture into c; c.cohesion = false
/// when the scene's bridge is not cohesive.
void attach_cohesion(DemConfig& c, const scene::Scene& s);
/// InitialState from the scene (N, d_1, rho_s, and the random velocity from shear.initial_random_fraction).
InitialState initial_state(const scene::Scene& s);

class DemSystem {
 public:
  /// A system from explicit particles (positions wrapped into the box). Throws InvalidParameter.
  DemSystem(const DemConfig& cfg, std::vector<Particle> particles);
  /// The scene's system with a random initial state from `seed` (Sec. 2.1.1).
  static DemSystem from_scene(const scene::Scene& s, std::uint64_t seed);

  DemSystem(const DemSystem&) = default;
  DemSystem& operator=(const DemSystem&) = default;
  DemSystem(DemSystem&&) noexcept = default;
  DemSystem& operator=(DemSystem&&) noexcept = default;
  ~DemSystem();

  /// One time step. Throws NumericalFailure (quantity, particle ids, time) on a non-finite force.
  void step();
  /// n steps; reports progress every ~1% if `progress` is non-null.
  void run(std::int64_t n, ProgressSink* progress = nullptr);

  // ---- read-only accessors (SoA) -----------------------------------------
  int size() const { return static_cast<int>(x_.size()); }
  const DemConfig& config() const { return cfg_; }
  const std::vector<std::int64_t>& ids() const { return id_; }
  const std::vector<double>& radii() const { return radius_; }
  const std::vector<double>& masses() const { return mass_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }
  const std::vector<double>& vx() const { return vx_; }
  const std::vector<double>& vy() const { return vy_; }
  const std::vector<double>& vz() const { return vz_; }
  /// Total force on each particle at the last force evaluation [N].
  const std::vector<double>& fx() const { return fx_; }
  const std::vector<double>& fy() const { return fy_; }
  const std::vector<double>& fz() const { return fz_; }
  std::array<double, 3> position(int i) const { return {x_[i], y_[i], z_[i]}; }
  std::array<double, 3> velocity(int i) const { return {vx_[i], vy_[i], vz_[i]}; }

  double box_length() const { return lx_; }  ///< L [m] of the cube (L_x of a rectangular box)
  std::array<double, 3> box_lengths() const { return {lx_, ly_, lz_}; }  ///< (L_x, L_y, L_z) [m]

  /// The per-particle external-force hook: called at the end of every force evaluation (after
  /// the pair loop, with the positions and velocities that the pair forces used) to add forces
  /// [N] to fx, fy, fz (size() values each). The pair loop knows nothing about it; an empty
  /// function (the default) adds nothing, so a shear run is unchanged bit for bit. Whatever the
  /// hook captures must outlive the system (a copied system copies the hook).
  using ExternalForce = std::function<void(const DemSystem& s, double* fx_n, double* fy_n, double* fz_n)>;
  void set_external_force(ExternalForce f) { external_ = std::move(f); }
  /// Re-evaluates the forces at the current state (after the hook's inputs changed), so that the
  /// next step's kick uses them. Changes no contact flag or onset count (same positions).
  void refresh_forces() { compute_forces(); }
  double offset() const { return offset_; }                 ///< LE offset [m], in [0, L)
  double time() const { return time_; }                     ///< simulated time [s]
  std::int64_t steps() const { return step_; }
  double dt() const { return cfg_.dt_s; }                   ///< [s]
  /// Shear rate in effect at the current time [1/s] (protocol, cyclic).
  double shear_rate() const { return rate_at(time_); }
  double rate_at(double t_s) const;
  /// Index of the protocol step in effect at the current time and the cycle number (0-based).
  int protocol_step() const;
  std::int64_t protocol_cycle() const;
  /// Streaming velocity at height y at the current rate [m/s].
  double streaming(double y_m) const { return streaming_velocity(y_m, shear_rate(), ly_); }

  /// Minimum-image displacement r_i - r_j [m] with the current offset.
  std::array<double, 3> displacement(int i, int j) const;

  /// Pairs (i < j, array indices) whose surface gap is below the bond distance (the capillary
  /// rupture distance when cohesion is on, else 0: contact), overlap included, at the last force
  /// evaluation. Built lazily from per-pair flags of the pair loop; sorted by (i, j).
  const std::vector<std::pair<int, int>>& bonded_pairs() const;
  /// Pairs (i < j) in contact (overlap > 0) at the last force evaluation, sorted.
  std::vector<std::pair<int, int>> contact_pairs() const;
  /// Surface gap below which a pair is bonded [m].
  double bond_distance() const { return bond_distance_; }

  /// Cumulative number of contact onsets (pairs that were not overlapping at the previous force
  /// evaluation and overlap now) since the start of the run: the collision count of an elastic
  /// or non-cohesive gas.
  std::uint64_t contact_onsets() const { return onsets_total_; }

  /// Kinetic energy sum m v^2 / 2 [J] in the lab frame.
  double kinetic_energy() const;
  /// Peculiar kinetic energy sum m |v - u_stream(y)|^2 / 2 [J] at the current rate.
  double peculiar_kinetic_energy() const;
  /// Elastic (Hertz) energy stored in the current overlaps [J] (sum over pairs of
  /// (8/15) E_eff sqrt(R_eff) delta^{5/2}).
  double elastic_energy() const;
  /// Total momentum sum m v [kg m/s].
  std::array<double, 3> momentum() const;
  /// Hertz contact time at the configured reference (for reporting) is in dem_config.

  // ---- checkpoint / restart ------------------------------------------------
  DemState state() const;
  /// Replaces the dynamic state (sizes and ids must match); rebuilds the neighbour list and
  /// recomputes forces, so that continuing reproduces the uninterrupted run bit for bit.
  void set_state(const DemState& s);

  // ---- cost accounting -----------------------------------------------------
  const CostSplit& cost() const { return cost_; }
  void reset_timers() { cost_ = CostSplit{}; }
  /// Verlet list cutoff (contact/cohesion range + skin) [m] and skin [m].
  double list_cutoff() const { return list_cutoff_; }
  double skin() const { return skin_; }
  /// Number of (i, j) entries in the full neighbour list (each pair counted twice).
  std::size_t neighbour_entries() const { return nbr_j_.size(); }
  /// True when the list holds each pair once (N < kParallelMinParticles, always serial); false:
  /// each pair in both particles' lists (the thread-parallel layout).
  bool half_list() const;

  /// Brute-force O(N^2) force on every particle [N] over all periodic images within range
  /// (reference for the LE test; does not change the state).
  void brute_force_forces(std::vector<double>& fx, std::vector<double>& fy, std::vector<double>& fz) const;

  /// The pair loop's F_coh(D) [N] at surface gap D [m] (the table of DemConfig::cohesion_force_n;
  /// 0 at and beyond D_rupture as in the pair loop; for tests and the table-error report).
  double tabulated_cohesion_force(double gap_m) const {
    return cfg_.cohesion && gap_m < coh_range_ ? cohesion_force(gap_m) : 0.0;
  }

 private:
  void init_derived();
  void build_neighbours();
  bool needs_rebuild() const;
  void compute_forces();
  void check_forces() const;
  void kick_drift_wrap(double kick_dt, double drift_dt);
  void kick(double dt);
  int threads() const;
  /// Tabulated F_coh(D) [N] (attractive magnitude) at surface gap D < D_r [m]; Eq. (3) below
  /// D_min. The table is uniform in s = sqrt(D_r - D) (init_derived): one sqrt in the bridge
  /// zone D_min < D < D_r only; the plateau (every contact and bonded pair) is a compare.
  double cohesion_force(double gap) const {
    const int last = static_cast<int>(coh_table_.size()) - 1;
    if (gap <= coh_d0_) return coh_table_[static_cast<std::size_t>(last)];
    const double u = std::sqrt(std::max(0.0, coh_dr_ - gap)) * coh_inv_h_;
    int k = static_cast<int>(u);
    if (k > last - 1) k = last - 1;
    const double w = u - k;
    return coh_table_[k] + w * (coh_table_[k + 1] - coh_table_[k]);
  }
  /// Hertz pair constants for masses mi, mj [kg] and radii ri, rj [m] (Table 2).
  contact::HertzPair pair_for(double mi, double mj, double ri, double rj) const {
    contact::HertzPair p = pair_;
    p.r_eff = ri * rj / (ri + rj);
    p.m_eff = mi * mj / (mi + mj);
    p.k_hertz = (4.0 / 3.0) * p.e_eff * std::sqrt(p.r_eff);                 // Table 2
    p.c_damp = c_unit_ * std::sqrt(p.m_eff) * std::sqrt(std::sqrt(p.r_eff));  // Table 2 (corrected)
    return p;
  }

  DemConfig cfg_;
  // SoA particle data
  std::vector<std::int64_t> id_;
  std::vector<double> radius_, mass_, inv_mass_;
  std::vector<double> x_, y_, z_, vx_, vy_, vz_, fx_, fy_, fz_;
  // bound on every particle's peculiar path length since the last list build [m]:
  // sum over steps of dt max_i |v_i - u_stream(y_i)| >= max_i integral |v_i - u_stream| dt
  double max_path_ = 0.0;
  double strain_since_build_ = 0.0;  // integral of |gamma_dot| dt since the last build [-]

  double offset_ = 0.0, time_ = 0.0;
  std::int64_t step_ = 0;

  // pair-law constants (src/contact/hertz.h)
  double e_eff_ = 0.0;          // E_eff [Pa] (ERRATA: 1/E_eff = sum (1 - nu^2)/E)
  double c_unit_ = 0.0;         // damping prefactor at m_eff = 1 kg, R_eff = 1 m [kg^1/2 s^-1 m^-1/4 ...]
  bool uniform_ = true;         // all radii and masses equal: one precomputed HertzPair
  contact::HertzPair pair_;     // the primary-primary pair when uniform_
  double bond_distance_ = 0.0;  // [m]
  double coh_range_ = 0.0;      // [m] cohesion range (rupture distance, 0 when off)
  std::vector<double> coh_table_;  // F_coh at s_k = k h, s = sqrt(D_rupture - D), k = 0..np-1
  double coh_d0_ = 0.0, coh_dr_ = 0.0, coh_inv_h_ = 0.0;
  double list_cutoff_ = 0.0, skin_ = 0.0, max_radius_ = 0.0;

  // neighbour list (CSR): nbr_j_[nbr_start_[i] .. nbr_start_[i+1]) sorted by j; half (j > i only)
  // when half_list()
  std::vector<int> nbr_start_, nbr_j_;
  std::vector<std::uint8_t> nbr_contact_, nbr_bond_;  // per entry flags from the last force pass
  std::vector<int> nbr_shift_;                        // scratch for list build
  // box policy: edge lengths [m] (DemConfig::box()) and cells per axis
  double lx_ = 0.0, ly_ = 0.0, lz_ = 0.0;
  // cells
  std::vector<int> cell_head_, cell_next_;
  int ncx_ = 1, ncy_ = 1, ncz_ = 1;
  ExternalForce external_;
  std::uint64_t onsets_total_ = 0;
  std::vector<int> old_start_, old_j_;
  std::vector<std::uint8_t> old_contact_;

  mutable std::vector<std::pair<int, int>> bonded_;
  mutable bool bonded_valid_ = false;
  CostSplit cost_;
};

}  // namespace cohbench::dem
