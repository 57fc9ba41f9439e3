// cohbench extraction — continuum inputs from the DEM ensemble (critical velocities, collision
// cylinder diameters) with bootstrap confidence intervals and censoring bounds.
//
// Model card
//   What: Sec. 2.1.3 of [Kellogg2023]. The per-replicate DEM statistics (replicate_stats.h) are
//         merged, the granular temperature, number densities, collision frequencies ω_ij and the
//         agglomeration and breakage counts are time-averaged, ψ_a,ij = (agglomerations)/(collisions)
//         and ψ_b,ij = (breakages)/(collisions) are formed, and Eqs. (18)-(19) are inverted for
//         v_a,crit,ij and v_b,crit,ij, Eq. (17) for d_ij, for every pair i <= j <= S.
//   References: [Kellogg2023, Sec. 2.1.3, Eqs. (17)-(19), (26)]; bootstrap [Efron1993, Ch. 13-14
//         (percentile, BCa)]; one-sided binomial / Poisson bounds [ClopperPearson1934].
//   Averaging (docs/conventions.md "## Extraction"):
//     Pooled (the paper's recipe, default): ratio of sums over every replicate and interval —
//         ω_ij = Σ collisions / Σ exposure, n_i = Σ exposure n_i / Σ exposure,
//         θ_i = Σ exposure n_i θ_i / Σ exposure n_i, ψ = Σ events / Σ collisions — then one
//         inversion with the pooled σ²_ij.
//     PerInterval: each (replicate, interval) cell keeps its own σ²_k; v_crit is the maximum-
//         likelihood threshold of the binomial counts over all cells, d_ij the Poisson maximum-
//         likelihood diameter Σ C_k = Σ_k E_k ω_k(d)/... (verification case V-EXT-004 measures the
//         bias of Pooled against it).
//   σ²_ij = 3θ_i/dof_i + 3θ_j/dof_j (kinetic/collision_frequency.h), θ_i chosen by
//         TemperatureSource (PerSize default; Particle = one θ for every size; Equipartition =
//         one T in joules for every size, θ_i = θ_particle / i).
//   g0_ij: Lebowitz mixture form (kinetic/radial_distribution.h) at the measured ε_k =
//         n_k k π d_1³/6 and the equivalent-volume diameters d_k = d_1 k^{1/3}, i.e. the g0 the
//         continuum model evaluates, so that Eq. (17) with the extracted d_ij reproduces the DEM
//         ω_ij; or Ideal (g0 = 1).
//   Confidence intervals: bootstrap over replicates (the independent unit; with one replicate,
//         over intervals, flagged in notes), percentile (default) or BCa.
//   Censoring: a cell whose MLE is at the edge of the parameter space (no agglomeration, every
//         collision stuck, no breakage, every collision broke, no collision) reports the
//         one-sided bound at `censor_confidence` (exact binomial / Poisson zero-count bound) as its
//         value, the interval [0, bound] or [bound, inf), and a flag — never a silent 0.
//   Units: SI. v [m/s], d [m], θ [m^2/s^2], n [1/m^3], ω [1/(m^3 s)], exposure [m^3 s].
//   Sources: continuum_inputs.cpp (names, settings), inversion.cpp (merging, ψ, Eqs. 17-19
//         inverted, bootstrap intervals), estimators.cpp (zero-count bounds, Clopper–Pearson,
//         quantile, threshold MLE), report.cpp (table, JSON, Figure 3 scripts),
//         impact_speeds.cpp (Eq. 26 against the DEM's impact speeds).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/table.h"
#include "extraction/replicate_stats.h"

namespace cohbench::scene {
class Scene;
}

namespace cohbench::extraction {

enum class TemperatureSource { PerSize, Particle, Equipartition };
enum class Averaging { Pooled, PerInterval };
enum class IntervalMethod { Percentile, Bca };
enum class G0Model { Lebowitz, Ideal };

const char* to_string(TemperatureSource t);
const char* to_string(Averaging a);
const char* to_string(IntervalMethod m);
const char* to_string(G0Model g);

/// Settings of the extraction (scene keys extraction.*).
struct ExtractionParams {
  int bootstrap_resamples = 2000;      ///< B, bootstrap resamples [-], in [0, 1e6]; 0 = no CIs
  double confidence_level = 0.95;      ///< two-sided level of the bootstrap CIs [-], in (0, 1)
  double censor_confidence = 0.95;     ///< one-sided level of censoring bounds [-], in (0, 1)
  TemperatureSource temperature = TemperatureSource::PerSize;
  Averaging averaging = Averaging::Pooled;
  IntervalMethod interval = IntervalMethod::Percentile;
  G0Model g0 = G0Model::Lebowitz;
  /// Intervals dropped at the start of every replicate [-], >= 0 and below each replicate's
  /// interval count (checked at extraction); per-interval statistics only.
  int discard_intervals = 0;
  std::uint64_t seed = kDefaultSeed;   ///< seed of the bootstrap resampling stream
};
/// Throws InvalidParameter naming the field, value and range.
void validate(const ExtractionParams& p);
/// From the scene keys extraction.* (src/scene/keys_extraction.cpp); seed set separately.
ExtractionParams extraction_params(const scene::Scene& sc);

/// How an estimate is bounded.
enum class Censor { None, UpperBound, LowerBound, Undetermined };
const char* to_string(Censor c);

/// A point estimate with its interval [lo, hi] (hi may be +inf; all NaN when undetermined).
struct Estimate {
  double value = 0, lo = 0, hi = 0;
  Censor censor = Censor::None;
};

/// Everything extracted for one pair i <= j.
struct PairInputs {
  int i = 0, j = 0;
  double collisions = 0, agglomerations = 0, breakages = 0, rebounds = 0;
  double exposure_m3_s = 0;     ///< Σ exposure [m^3 s]
  double omega_m3_s = 0;        ///< measured ω_ij = Σ collisions / Σ exposure [1/(m^3 s)]
  double n_i_m3 = 0, n_j_m3 = 0;  ///< pooled number densities [1/m^3]
  double theta_i_m2_s2 = 0, theta_j_m2_s2 = 0;  ///< θ used in σ² [m^2/s^2]
  double sigma2_m2_s2 = 0;      ///< pooled σ²_ij [m^2/s^2]
  double g0 = 1;                ///< pooled g0_ij [-]
  double psi_a = 0, psi_b = 0;  ///< measured success factors (NaN without collisions) [-]
  Estimate v_a_crit_m_s, v_b_crit_m_s, d_coll_m;
  std::vector<std::string> censored;  ///< reasons: no_collisions, no_agglomeration, ...
};

/// The continuum inputs table and its diagnostics.
struct ContinuumInputs {
  int sizes = 0;
  int replicates = 0;
  int cells = 0;                       ///< (replicate, interval) cells merged
  std::string resampling_unit;         ///< "replicate" or "interval"
  ExtractionParams params;
  double granular_temperature_m2_s2 = 0;  ///< pooled particle-level θ (the paper's single T/m)
  std::vector<double> theta_by_size_m2_s2;  ///< pooled θ_i (NaN where a size never appeared)
  std::vector<double> number_density_m3;    ///< pooled n_i
  std::vector<PairInputs> pairs;            ///< pair_index order (i = 1..S, j = i..S)
  double daughter_breakages = 0;
  Estimate singlet_only_breakage_fraction;  ///< exact binomial (Clopper–Pearson) interval
  Estimate fraction_particles_above_S;      ///< replicate mean, bootstrap interval
  /// What the two figures above cover: "all intervals" / "kept intervals" (per-interval figures,
  /// discard_intervals applied) or "whole run" (runs without per-interval figures).
  std::string daughters_scope;
  /// The fraction above S of each replicate (order of `sources`, same scope): shows an ensemble
  /// split between dispersed replicates and ones held in one agglomerate (docs/theory-dem.md §5).
  std::vector<double> fraction_above_S_by_replicate;
  /// Breakages that ended in the two incoming sizes (member swaps; NaN when a run did not count
  /// them), their fraction, and the singlet-only fraction of the other breakages (Clopper–Pearson).
  double exchange_breakages = 0;
  Estimate exchange_breakage_fraction;
  Estimate singlet_only_fraction_without_exchanges;
  std::vector<std::string> sources;
  std::vector<std::string> notes;
};

/// Runs the extraction. Throws InvalidParameter for unmergeable replicates (check_mergeable) or
/// bad params.  [Kellogg2023, Sec. 2.1.3, Eqs. (17)-(19)]
ContinuumInputs extract_continuum_inputs(const std::vector<ReplicateStats>& reps, const ExtractionParams& p,
                                         ProgressSink* progress = nullptr);

/// The continuum inputs CSV: '#' provenance and settings, one row per pair i <= j, columns
/// i, j, v_a_crit_m_s, v_b_crit_m_s, d_coll_m, their lo/hi, counts, ω, n, θ, σ², g0, ψ, censor flags.
Table to_table(const ContinuumInputs& x, const std::string& generator);
/// The `extract --json` object (the keys tests/cli/extract_basic.sh checks, plus diagnostics).
Json to_json(const ContinuumInputs& x);
/// gnuplot script of Figure 3 (panels a: v_a,crit, b: v_b,crit, c: d_ij per pair, with error
/// bars; censored cells drawn as bound markers) reading `csv_name` in the working directory and
/// writing `png_name`.  [Kellogg2023, Fig. 3]
std::string figure3_gnuplot(const std::string& csv_name, const std::string& png_name);
/// The DEM's normal impact speeds of singlet-singlet collisions against Eq. (26) at the measured
/// θ_1, for the intervals of one shear rate pooled over replicates (those with histograms).
/// f(v_n) = (v_n / σ²) exp(−v_n² / 2σ²), σ² = 3T_1/(m_1 dof_1) × 2 = 2 θ_1 (dof_1 = 3), θ_1 pooled
/// as the extraction pools it (Σ E n_1 θ_1 / Σ E n_1). [Kellogg2023, Eq. (26)]
struct ImpactSpeedComparison {
  double shear_rate_1_s = 0;
  double collisions = 0;          ///< histogrammed (1,1) collisions
  double theta_1_m2_s2 = 0, sigma_m_s = 0;
  double dem_mean_m_s = 0;        ///< mean v_n of the histogram (bin centres)
  double eq26_mean_m_s = 0;       ///< σ √(π/2)
  double bin_m_s = 0;
  std::vector<double> dem_pdf_s_m, eq26_pdf_s_m;  ///< per bin [s/m] (eq26: the bin average)
  /// Fraction of impacts below v [m/s]: DEM (histogram, linear within a bin) and Eq. (26)
  /// (1 − exp(−v²/2σ²), the ψ_a of Eq. 18 at v_a,crit = v).
  double dem_fraction_below(double v_m_s) const;
  double eq26_fraction_below(double v_m_s) const;
};
std::vector<ImpactSpeedComparison> impact_speed_comparison(const std::vector<ReplicateStats>& reps,
                                                           int discard_intervals = 0);

/// The same data in the paper's layout: x = the larger size j, marker and colour = partner size i
/// (1..sizes); censored cells as open markers.
std::string figure3_paper_gnuplot(const std::string& csv_name, const std::string& png_name, int sizes);

// ---- building blocks (exposed for tests and verification) ------------------------------------

/// One-sided exact upper bound on a binomial proportion after 0 successes in n trials:
/// 1 - (1 - level)^(1/n).  [ClopperPearson1934]
double zero_count_binomial_upper(double trials, double level);
/// One-sided exact upper bound on a Poisson mean after 0 events: -ln(1 - level).
double zero_count_poisson_upper(double level);
/// Two-sided exact (Clopper–Pearson) interval for k successes in n trials at `level`.
std::pair<double, double> clopper_pearson(double k, double n, double level);

/// Maximum-likelihood threshold v [m/s] for binomial counts in cells with their own σ²_k, for a
/// success probability p_k(v) = 1 - exp(-v²/(2σ²_k)) with `succ_k` successes and `fail_k`
/// failures (Eq. 18 form; for Eq. 19 pass succ = non-breakages, fail = breakages). Returns 0 if
/// there is no success, +inf if there is no failure.  [Kellogg2023, Eqs. (18)-(19)]
double threshold_mle(const std::vector<double>& sigma2_m2_s2, const std::vector<double>& succ,
                     const std::vector<double>& fail);

/// Percentile of sorted values (linear interpolation, type 7; +inf propagates).
double quantile_sorted(const std::vector<double>& sorted, double q);

}  // namespace cohbench::extraction
