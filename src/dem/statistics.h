// cohbench dem — accumulation of per-replicate shear statistics (docs/shear-statistics.md).
//
// Model card
//   Name: time averages and event counts of a DEM oscillating-shear replicate, the input of the
//     extraction (Kellogg et al. 2023, Sec. 2.1.3: granular temperature, number density of each
//     agglomerate size, collision frequency per size pair, agglomeration and breakage counts).
//   References: [Kellogg2023] Sec. 2.1.3; docs/shear-statistics.md (format cohbench-shear-stats/1);
//     block averaging for the standard error of a correlated time series [FlyvbjergPetersen1989,
//     doi:10.1063/1.457480].
//   Conventions: every sample stands for one sample interval Δt_s of simulated time; an interval's
//     exposure is (samples · Δt_s) · V_box [m³ s]; an episode is attributed to the interval in
//     which it started; pairs i ≤ j, 1-based, sizes 1..S; episodes involving a size > S are counted
//     in `episodes_above_S` only. θ_i is the mean of |C|²/3 over all (agglomerate, sample) pairs of
//     size i (C the centre-of-mass fluctuation velocity, observe_snapshot.h).
//   Units: SI (s, m³, m²/s², J, 1/m³).
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "core/json.h"
#include "core/json_read.h"
#include "dem/events.h"
#include "dem/observe_snapshot.h"

namespace cohbench::dem {

/// One constant-rate interval of the protocol (one step of one oscillation).
struct IntervalSpec {
  int index = 0;
  double shear_rate_s = 0;   ///< γ̇ [1/s]
  double t_start_s = 0;      ///< [s]
  double t_end_s = 0;        ///< [s]
};

/// Outcome counts of one size pair.
struct PairCounts {
  std::uint64_t agglomerations = 0, breakages = 0, rebounds = 0;
  /// Of these, decided by the next collision of a member (END (b), events.h) and started
  /// together with another collision of one of the bodies (multibody).
  std::uint64_t decided_next_collision = 0, multibody = 0;
  std::uint64_t collisions() const { return agglomerations + breakages + rebounds; }
};

/// Mean and block-average standard error of a sampled quantity over a time window.
struct WindowMean {
  double mean = 0;
  double stderr_ = 0;
  std::size_t samples = 0;
  int blocks = 0;  ///< blocks that held samples
};

/// Daughter distribution counts of collision breakages (docs/shear-statistics.md `daughters`).
struct Daughters {
  std::uint64_t breakages = 0, singlet_only = 0, fragments_above_S = 0;
  /// Breakages whose fragments have exactly the two incoming sizes {size_i, size_j} (the bodies
  /// swapped members, e.g. a singlet knocks one primary out of a doublet and stays bonded to the
  /// other): counted as breakage by the event definition (docs/theory-events.md), reported apart.
  std::uint64_t exchanges = 0;
  bool has_exchanges = true;  ///< false after restoring a checkpoint from before the count (omitted)
  std::vector<std::uint64_t> fragment_counts;  ///< fragments of size 1..S
  void add(const EpisodeRecord& e, int max_size);
  Json json() const;
  Json state() const;
  void restore(const JsonIn& j);
};

class ShearStatistics {
 public:
  /// max_size S >= 1; box_volume [m³] > 0; sample_interval [s] > 0; the summary window
  /// [w0, w1) is split into `blocks` equal blocks for the standard error (>= 2).
  ShearStatistics(int max_size, std::size_t particles, double box_volume_m3, double sample_interval_s,
                  std::vector<IntervalSpec> intervals, double window_start_s, double window_end_s, int blocks);

  /// One observer sample at time t [s] (its interval is the one holding t): exposure and the
  /// sampled averages (temperatures, number densities, fraction above S).
  void add_sample(double t_s, const Temperatures& temps, const Agglomerates& agg);
  /// One observer sample that adds exposure only (the temperatures are averaged over every
  /// shear.temperature_sample_every-th sample: consecutive samples, t_c/10 apart, are redundant).
  void add_exposure(double t_s);
  void add_episode(const EpisodeRecord& e);
  /// The normal approach speed v_n [m/s] (> 0 approaching) of a singlet-singlet collision at its
  /// first sample, started at t [s]: the DEM's impact-speed distribution, against Eq. (26).
  void add_impact_speed_11(double t_s, double v_n_m_s);
  static constexpr double kImpactBinWidth_m_s = 1e-3;  ///< histogram bin [m/s]
  static constexpr int kImpactBins = 400;              ///< bins over [0, 0.4) m/s
  void add_restructuring(const RestructuringRecord& r);

  /// The "intervals" array, "daughters" object and the other keys of docs/shear-statistics.md.
  Json intervals_json() const;
  Json daughters_json() const;
  std::uint64_t restructuring_breakages() const { return restructurings_; }
  double fraction_particles_above_S() const;
  std::uint64_t collisions_total() const;       ///< decided collisions of pairs i <= j <= S
  std::uint64_t collisions_above_S_total() const;  ///< decided collisions with a body > S

  /// θ [m²/s²] and T [J] of particles over the summary window (block-average standard error).
  WindowMean theta_window() const { return window(0); }
  WindowMean T_window() const { return window(1); }
  /// θ about the imposed profile over the summary window [m²/s²].
  WindowMean theta_imposed_window() const { return window(2); }

  /// Complete state (bit-exact) for checkpoints and its inverse.
  Json state() const;
  void restore(const JsonIn& j);

 private:
  struct Interval {
    IntervalSpec spec;
    std::uint64_t samples = 0;        // exposure samples
    std::uint64_t temp_samples = 0;   // samples of the averages (add_sample)
    double sum_theta = 0, sum_T = 0;
    double sum_theta_imposed = 0, sum_T_imposed = 0;  // about the imposed profile (extra columns)
    std::vector<double> sum_theta_size, sum_T_size, sum_theta_imposed_size;
    std::vector<std::uint64_t> agg_samples_size;  // Σ over samples of the number of size-i agglomerates
    std::map<std::pair<int, int>, PairCounts> pairs;
    std::uint64_t episodes_above_S = 0;
    std::uint64_t restructurings = 0;
    double sum_fraction_above = 0;  // Σ over samples of (particles in bodies > S) / N
    Daughters daughters;            // collision breakages that started in the interval
    std::vector<std::uint64_t> impact_11;  // v_n histogram of (1,1) collisions (kImpactBins)
    std::uint64_t impact_above = 0, impact_receding = 0;
  };
  int interval_of(double t) const;
  WindowMean window(int which) const;

  int S_;
  std::size_t particles_;
  double volume_, sample_dt_;
  std::vector<Interval> iv_;
  double w0_, w1_;
  int blocks_;
  std::vector<double> block_sum_theta_, block_sum_T_, block_sum_theta_imposed_;
  std::vector<std::uint64_t> block_n_;
  std::uint64_t restructurings_ = 0;
  Daughters daughters_;
  double sum_fraction_above_ = 0;
  std::uint64_t samples_total_ = 0;
  /// Per-interval daughters and fraction above S are complete (false after restoring a
  /// checkpoint written before they were recorded: the intervals then omit them).
  bool per_interval_daughters_ = true;
};

}  // namespace cohbench::dem
