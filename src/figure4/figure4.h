// cohbench figure4 — the paper's central comparison (Kellogg et al. 2023, Fig. 4, Sec. 3.2): the
// DEM riser (src/coupling, Eqs. 29-31) against the continuum riser (src/continuum, Eqs. 8-28) fed
// with the DEM-extracted inputs table, at each eps_s of the riser scene's sweep.
//
// Model card
//   DEM side: `riser-dem` runs (run_riser_dem / resume_riser_dem, the code path of the CLI), one
//     per (eps_s, replicate), in DIR/dem/eps_<X>/r<K>; a finished run of the same scene, seed and
//     replicate is reused, an unfinished one resumed from its checkpoint, anything else refused
//     before any work starts. One run per worker thread, each run single-threaded (docs/theory-
//     riser-dem.md section 6: one eps_s per core is the split that scales).
//   Depths (the riser scene, then these keys unless the user set them):
//     quick   — 12 x 56 x 12 cells (the `riser-dem --quick` box), 0.05 s, window [0.03, 0.05] s:
//               bookkeeping in minutes, not a steady state;
//     default — the same reduced box for 1 s, window [0.5, 1] s (about 25 min on 2 cores);
//     full    — the Table 3 box for riser.duration (1 s), window [riser.averaging_start, end].
//   DEM statistics per eps_s: with one replicate, the summary's block mean and a Student-t 95 %
//     interval from its riser.summary_blocks block means; with R >= 2 replicates, the mean of the
//     replicate means and a Student-t 95 % interval over replicates.
//   Total entrainment: the DEM's is that of ALL particles (rho_s eps_s <v_y>, agglomerates above S
//     included: `total_entrainment_all_kg_m2_s`), the continuum's sum_i J_i (it has no body above S).
//   Continuum side: solve_sweep (direct steady solve, transient fallback) of the same scene at the
//     same eps_s with the inputs table (default reference-data/full-ensemble-continuum-inputs.csv).
//   Both sides report velocities in the frame where the mean gas velocity is
//     riser.target_gas_velocity (Table 3, 0.515 m/s).
//   Metrics: total_entrainment_rel_error = J_c / J_d - 1; phi_ratio_i = phi_c,i / phi_d,i (null
//     where the DEM has none); worst_phi_ratio = the ratio farthest from 1 in |ln r|.
//   Units: SI (J in kg/(m^2 s)).
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/stop.h"
#include "core/table.h"
#include "scene/scene.h"

namespace cohbench::figure4 {

enum class Depth { Quick, Default, Full };
const char* to_string(Depth d);

/// The riser scene of a depth: s with the depth's box, duration and window (keys the user set,
/// listed in user_keys, are kept).
scene::Scene depth_scene(scene::Scene s, Depth d, const std::vector<std::string>& user_keys = {});

struct Options {
  Depth depth = Depth::Default;
  std::filesystem::path out_dir;            ///< DIR (runs in DIR/dem, figures and tables in DIR)
  std::filesystem::path inputs;             ///< continuum inputs table
  std::vector<double> eps_values;           ///< empty: riser.solids_fraction_sweep
  int replicates = 1;                       ///< DEM replicates per eps_s, >= 1
  int jobs = 0;                             ///< concurrent DEM runs (0: hardware threads)
  std::uint64_t seed = kDefaultSeed;
  bool plots = true;                        ///< write figure4.gp (`cohbench figure4` draws it with gnuplot)
  bool explain = true;                      ///< the continuum's open choices and the inputs' band (below)
  int input_samples = 200;                  ///< Monte Carlo samples of the inputs' intervals (0: none)
  bool collisions = false;                  ///< DEM runs with riser.collision_tracking (riser_collisions.h)
  /// Polled by every DEM run after each gas step (src/core/stop.h): when it asks to stop, each run
  /// in progress writes a checkpoint and returns, no further run starts, and run() returns with
  /// Result::interrupted set and no tables written; rerunning the command resumes the runs.
  const StopSignal* stop = nullptr;
};

/// One open choice of the continuum (docs/theory-riser.md, "Choices the printed model leaves
/// open"): the scene assignment that switches it away from the default.
struct Choice {
  std::string name;        ///< short label
  std::string assignment;  ///< KEY=VALUE applied to the riser scene
};
/// The choices figure4 runs (generation split, gas damping, birth/death energy, Eq. 22 limit,
/// drag branch at phi = 0.01, like-pair counting, gas gravity, r-series).
std::vector<Choice> open_choices();

/// A DEM estimate: value and the two ends of its 95 % interval.
struct Estimate {
  double value = 0, lo = 0, hi = 0;
};

/// The riser DEM's own collisions of one size pair i <= j <= S (runs with riser.collision_tracking;
/// counts summed over replicates, collisions started in the averaging window and decided).
struct DemPairCollisions {
  int i = 0, j = 0;
  double collisions = 0, agglomerations = 0, breakages = 0, rebounds = 0;
  double impacts = 0;               ///< collisions whose first bond approached (v_n > 0)
  double impact_mean_m_s = 0;       ///< mean normal impact speed of those [m/s] (NaN: none)
  double rate_per_m3_s = 0;         ///< decided collisions per unit volume and time, mean over replicates
};
struct DemCollisions {
  bool present = false;             ///< every replicate tracked collisions
  std::vector<DemPairCollisions> pairs;
  double impact_bin_m_s = 0;
  std::vector<double> impact_11_counts;  ///< (1,1) normal impact speeds, bins of impact_bin_m_s from 0
  double impact_11_above = 0;            ///< beyond the last bin
  double breakages = 0, singlet_only_breakages = 0, exchange_breakages = 0;  ///< daughters (riser_collisions.h)
  std::vector<double> fragment_counts;   ///< fragments of size 1..S of those breakages
  double fragments_above_S = 0, collisions_above_S = 0, restructurings = 0;
  double observer_wall_s = 0;            ///< summed over replicates
};

/// Eqs. (17)-(19) and (26) at the DEM riser's own state against the DEM's own collisions, for one
/// size pair (figure4_collisions.csv; docs/theory-figure4.md "What the continuum assumes").
struct CollisionCheck {
  int i = 0, j = 0;
  double collisions = 0;
  double psi_a = 0, psi_a_lo = 0, psi_a_hi = 0;   ///< DEM: agglomerations / collisions, Clopper-Pearson 95 %
  double psi_b = 0, psi_b_lo = 0, psi_b_hi = 0;   ///< DEM: breakages / collisions
  /// Eq. (18)/(19) with the inputs' v_crit at sigma^2_ij = 3 theta_i/dof_i + 3 theta_j/dof_j of the
  /// DEM's per-size box theta, of the continuum's theta, and (1,1) only: at 2 theta_local.
  double psi_a_eq18_dem = 0, psi_a_eq18_continuum = 0, psi_a_eq18_dem_local = 0;
  double psi_b_eq19_dem = 0, psi_b_eq19_continuum = 0;
  /// (1,1) only: the fraction of the DEM's own impacts below v_a,crit,11 (Eq. 18's threshold rule
  /// on the DEM's impact-speed distribution instead of Eq. 26's).
  double psi_a_dem_impacts = 0;
  double impact_mean_m_s = 0, impact_mean_eq26_dem = 0, impact_mean_eq26_dem_local = 0;  ///< sigma sqrt(pi/2)
  double rate_per_m3_s = 0, rate_eq17_dem = 0, rate_eq17_dem_local = 0;  ///< Eq. (17) at the DEM's n_i, theta
};

struct DemPoint {
  double eps_s = 0;
  int replicates = 0, particles = 0;
  std::vector<Estimate> phi, entrainment;   ///< per size 1..S [-], [kg/(m^2 s)]
  Estimate total_entrainment;               ///< all particles [kg/(m^2 s)]
  Estimate total_entrainment_sizes;         ///< sum_i<=S J_i (the riser-dem key total_entrainment_kg_m2_s)
  Estimate fraction_above_S;
  std::vector<double> slip, theta;          ///< per size (NaN where absent) [m/s], [m^2/s^2]
  bool steady = true;                       ///< every replicate's criterion held
  double simulated_time_s = 0;
  double window_start_s = 0;
  double wall_s = 0;                        ///< summed over replicates (each run's own cost)
  std::vector<std::string> run_dirs, run_commits;
  // Bookkeeping over every sample of every replicate's averaging window (V-FIG4-001):
  double max_particle_count_error = 0;      ///< |sum_i phi_i + phi_above - 1|
  double max_flux_count_error = 0;          ///< |sum_i J_i + J_above - J_all| / max(|J_all|, rho_s eps_s g tau-free scale)
  double max_flux_definition_error = 0;     ///< |J_i - rho_s eps_s phi_i u_i| / (rho_s eps_s u_target)
  double max_frame_error = 0;               ///< |(u_target - u_i) - slip_i| / u_target (the shift is the gas's)
  double momentum_balance_error = 0, gas_mass_error = 0;
  // Structure (window means, averaged over replicates; NaN for runs made before they existed):
  double dispersion_index = 0;              ///< var/mean of counts on bins of 4^3 gas cells (1: random)
  double axial_rms_over_poisson = 0;        ///< rms of phi(y)/phi - 1 over y-slabs / Poisson (1: flat)
  double theta_global = 0, theta_local = 0; ///< about the box mean / about each bin's mean [m^2/s^2]
  DemCollisions collisions;                 ///< riser.collision_tracking runs only
  double box_volume_m3 = 0;
};

struct ContinuumPoint {
  double eps_s = 0;
  std::vector<double> phi, entrainment, theta, u;
  double total_entrainment = 0, u_gas = 0, frame_shift = 0;
  double mass_conservation_error = 0, steady_residual = 0;
  double phi_sum_error = 0;                 ///< |sum_i phi_i - 1|
  double max_flux_definition_error = 0;     ///< |J_i - rho_s eps_s phi_i u_i| / (rho_s eps_s u_target)
  std::string solver_used;
};

struct Point {
  DemPoint dem;
  ContinuumPoint continuum;
  double total_entrainment_rel_error = 0;   ///< J_c / J_d - 1 (all DEM particles)
  std::vector<std::optional<double>> phi_ratio, entrainment_ratio;  ///< continuum / DEM per size
  std::vector<bool> phi_in_ci;              ///< continuum phi_i inside the DEM interval
  bool total_in_ci = false;
  /// psi_a,11 (Eq. 18, sigma^2 = 2 theta) at the continuum's theta_1, the DEM's box theta and the
  /// DEM's bin-local theta: how much the impact-speed scale alone moves the singlet aggregation.
  double psi_a11_continuum = 0, psi_a11_dem_global = 0, psi_a11_dem_local = 0;
  /// The DEM's own collisions against Eqs. (17)-(19), (26) (empty unless the runs tracked them).
  std::vector<CollisionCheck> collision_checks;
  double singlet_only_breakage_fraction = 0;  ///< of the DEM's collision breakages (NaN: none)
};

/// The continuum under one open choice at every eps_s, against the DEM.
struct ChoiceResult {
  Choice choice;
  std::vector<double> eps_s, total_entrainment, total_rel_error;
  std::vector<std::vector<double>> phi;                         ///< [eps][size]
  std::vector<std::vector<std::optional<double>>> phi_ratio;     ///< continuum / DEM
  std::vector<std::vector<bool>> phi_in_ci;                      ///< inside the DEM's 95 % interval
  std::vector<std::string> failure;                             ///< per eps_s: "" or why no steady state was found
                                                                ///< (values NaN there)
};

/// The continuum with the inputs drawn from their 95 % intervals (independent split normals per
/// quantity and pair; the table keeps no bootstrap replicates): percentile band per eps_s.
/// Choices and samples are solved by the direct steady solve from the default root, then from the
/// paper's initial state, then by the auto path with continuum.max_time capped at 20 s: a variant
/// without a steady state costs seconds, not the 200 s integration of the default path.
struct InputsBand {
  double eps_s = 0;
  std::vector<double> phi_lo, phi_hi;                           ///< 2.5 and 97.5 percentiles per size
  double total_lo = 0, total_hi = 0;
  std::vector<bool> overlaps_dem;                               ///< band and DEM interval overlap, per size
  bool total_overlaps_dem = false;
};

struct Result {
  bool interrupted = false;                 ///< stopped by Options::stop before every DEM run finished
  Depth depth = Depth::Default;
  std::string inputs;
  std::vector<std::string> filled_pairs;
  int sizes = 5;
  double target_gas_velocity_m_s = 0.515;
  std::vector<Point> points;
  double max_total_rel_error = 0;           ///< max |total_entrainment_rel_error|
  std::optional<double> worst_phi_ratio;    ///< farthest from 1 in |ln r| (none if no finite ratio)
  double worst_phi_eps_s = 0;
  int worst_phi_size = 0;
  double wall_s = 0, continuum_wall_s = 0;
  std::vector<ChoiceResult> choices;        ///< empty unless Options::explain
  std::vector<InputsBand> inputs_band;      ///< empty unless explain and the table has intervals
  int inputs_samples = 0, inputs_failures = 0;
  std::string inputs_band_note;             ///< why there is no band (e.g. a table without intervals)
};

/// Runs (reuses, resumes) the DEM runs and the continuum, and compares them. riser_scene: the
/// riser scene as the user gave it (depth_scene is applied here; user_keys as there). Writes, in
/// opt.out_dir: figure4_dem.csv, figure4_continuum.csv, figure4_errors.csv, figure4_choices.csv,
/// figure4_inputs_band.csv, figure4.json and figure4.gp (which draws figure4a.png and
/// figure4b.png). Throws InvalidParameter before any work for bad options or a run folder of
/// another scene; NumericalFailure from either side.
Result run(const scene::Scene& riser_scene, const Options& opt, const std::vector<std::string>& user_keys = {},
           ProgressSink* progress = nullptr);

/// The continuum side alone (the points' dem parts empty): solve_sweep of riser_scene at eps
/// (empty: the sweep) with the inputs table (empty: default_inputs()). Seconds.
Result continuum_side(const scene::Scene& riser_scene, const std::filesystem::path& inputs = {},
                      const std::vector<double>& eps = {});

/// The --json document (the keys tests/cli/figure4.sh checks, plus extra keys).
Json to_json(const Result& r);
/// The tables behind the figure (each with provenance stamped by the caller or by run()).
Table dem_table(const Result& r);
Table continuum_table(const Result& r);
Table errors_table(const Result& r);
Table choices_table(const Result& r);
Table inputs_band_table(const Result& r);
/// One row per (eps_s, size pair) of the collision checks (runs with riser.collision_tracking).
Table collisions_table(const Result& r);
/// gnuplot script drawing figure4a.png (phi_i vs eps_s) and figure4b.png (J_i, J_total vs eps_s)
/// from figure4_dem.csv and figure4_continuum.csv.
std::string gnuplot_script(int sizes);

/// The default inputs table (the shipped ensemble table).
std::filesystem::path default_inputs();

/// Two-sided 95 % Student-t half-width factor for dof degrees of freedom (GSL).
double t95(int dof);

}  // namespace cohbench::figure4
