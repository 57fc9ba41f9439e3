// cohbench coupling — collision outcomes, impact speeds and daughters in the DEM riser: the shear
// DEM's collision tracker (src/dem/events.h) run on the riser's particles, so that what the
// continuum assumes about collisions can be measured in the flow it is compared with (V-FIG4-001,
// docs/theory-figure4.md "What the continuum assumes").
//
// Model card
//   Name: collision statistics of the riser DEM (Kellogg et al. 2023, Sec. 2.1.3 definitions,
//     applied to the riser of Sec. 2.2.1).
//   Definition: exactly the shear DEM's (docs/theory-events.md, docs/conventions.md "DEM
//     observables and events"): every onset of a bond between two distinct agglomerates is one
//     collision with one outcome (agglomeration, breakage or rebound); bonds and agglomerates as
//     the riser's other observers (bond = surface gap below the capillary rupture distance).
//     Samples every K DEM steps with K dt <= riser.collision_sample_contact_times t_c (<= t_c/10,
//     t_c the Hertz contact time at dem.reference_impact_speed), so that no contact is born and
//     ended unseen; tau_settle, tau_decide, tau_max in contact times (riser.collision_*; defaults
//     equal the shear keys', tested).
//   Impact speed: the normal approach speed v_n = -(v_p - v_q) . n, n = (r_p - r_q)/|r_p - r_q|
//     (minimum image of the periodic box), of the first new bond of each collision at its onset
//     sample, as the shear DEM measures it. The riser has no streaming velocity: v_n is frame
//     independent.
//   Window: collisions (and impacts) that start at t >= riser.averaging_start are counted; those
//     still pending at the end are not (their number is reported).
//   Rates: decided collisions of a pair per unit volume and time [1/(m^3 s)], exposure V (t_end -
//     t_window) with t_end the last sample.
//   Observers only: the particle and gas state are bit for bit those of a run without them.
//   Units: SI; sizes are numbers of primary particles.
#pragma once
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "core/json.h"
#include "core/json_read.h"
#include "dem/events.h"
#include "dem/observe_snapshot.h"
#include "dem/statistics.h"
#include "dem/system.h"

namespace cohbench::coupling {

/// What the observer needs (riser_collision_spec in riser_dem.h fills it from the scene).
struct RiserCollisionSpec {
  dem::EventParams events;        ///< tau_settle, tau_max, tau_decide [s]
  std::int64_t sample_steps = 1;  ///< K: a sample every K DEM steps
  double sample_interval_s = 0;   ///< K dt [s]
  double contact_time_s = 0;      ///< t_c at dem.reference_impact_speed [s]
  int sizes = 5;                  ///< S
  double window_start_s = 0;      ///< collisions starting at or after this count [s]
  double box_volume_m3 = 0;       ///< V [m^3]
};

/// Counts of one size pair i <= j <= S (collisions started in the window and decided).
struct RiserPairStats {
  dem::PairCounts outcomes;
  std::uint64_t impacts = 0;        ///< collisions with an approaching first bond (v_n > 0)
  std::uint64_t receding = 0;       ///< first bond seen with v_n <= 0 (formed and separating within a sample)
  double sum_vn = 0, sum_vn2 = 0;   ///< over the impacts [m/s], [m^2/s^2]
};

class RiserCollisions {
 public:
  RiserCollisions(RiserCollisionSpec spec, std::size_t particles);

  /// One sample of the system (the caller calls it at step 0 and every sample_steps steps).
  void observe(const dem::DemSystem& sys);

  const RiserCollisionSpec& spec() const { return spec_; }
  const std::map<std::pair<int, int>, RiserPairStats>& pairs() const { return pairs_; }
  const dem::Daughters& daughters() const { return daughters_; }
  const dem::EventCounts& tracker_counts() const { return tracker_.counts(); }
  std::size_t pending() const { return tracker_.open_episodes(); }
  std::uint64_t collisions_above_S() const { return above_S_; }
  /// (1,1) impact-speed histogram over [0, bins x bin) [m/s] (the shear DEM's bins).
  const std::vector<std::uint64_t>& impact_histogram_11() const { return hist_11_; }
  double seconds() const { return seconds_; }  ///< wall time spent observing [s]

  /// The `collisions` object of the riser-dem summary (docs/theory-riser-dem.md "Collisions").
  Json summary() const;
  /// Complete state (bit-exact) for checkpoints, and its inverse.
  Json state() const;
  void restore(const JsonIn& j);

 private:
  void add_impact(const dem::DemSystem& sys, const dem::OnsetBond& o, double t);

  RiserCollisionSpec spec_;
  dem::EventTracker tracker_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bonds_, prev_bonds_;
  dem::Agglomerates agg_;
  dem::UnionFind uf_;
  bool agg_valid_ = false;
  std::map<std::pair<int, int>, RiserPairStats> pairs_;
  dem::Daughters daughters_;
  std::vector<std::uint64_t> hist_11_;
  std::uint64_t above_S_ = 0, restructurings_ = 0, hist_11_above_ = 0;
  std::uint64_t samples_ = 0;
  double t_first_ = 0, t_last_ = 0;       // sample times [s]
  std::uint64_t onsets_at_start_ = 0;     // the engine's contact-onset count at the first sample
  std::uint64_t onsets_now_ = 0;
  double seconds_ = 0;
};

}  // namespace cohbench::coupling
