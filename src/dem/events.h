// cohbench dem — collision events between agglomerates (episode state machine).
//
// Model card
//   Name: collision-outcome episodes between agglomerates for the extraction of success factors
//     and collision frequencies (Kellogg et al. 2023, Sec. 2.1.3: "breakage occurs if any particle
//     breaks off either original agglomerate"; agglomeration = the two become one).
//   References: [Kellogg2023] Sec. 2.1.3; design note /work/shared/notes/collision-events.md;
//     the full definition with its rationale is docs/theory-events.md and docs/conventions.md
//     ("DEM observables and events").
//   Input: the partition of particles into agglomerates at successive samples (observe_snapshot.h),
//     sampled every K steps with K·dt ≤ t_c/10 so that no contact is born and ended unseen.
//   Definition (summary):
//     START  at the first sample where a current agglomerate contains members of exactly two
//            previous-sample agglomerates A (size i) and B (size j) that are not in an open
//            episode. The episode's body is U = A ∪ B (the members at the previous sample). Three
//            or more previous agglomerates joining at one sample start a "multibody" quarantine.
//     RUN    at every sample, the partition of U restricted to the current agglomerates is compared
//            with the previous one; any change restarts the settling clock.
//     END    when that partition has not changed for τ_settle (settle_time_s). Outcome from the
//            final partition: one group = U → agglomeration; two groups equal to A and B →
//            rebound; anything else → breakage, with the fragment sizes (the daughter
//            distribution). Separation and settling are the same rule: a rebounding pair is
//            counted once its two bodies have stayed apart for τ_settle, a sticking pair once it
//            has stayed whole for τ_settle, so a doublet that loses a particle just after the
//            striker rebounds is counted as a breakage, not as a rebound plus a restructuring.
//     INTERRUPTED  if, before the end, an agglomerate containing members of U also contains a
//            particle outside U (a third body touched it): the episode is closed as interrupted
//            (counted per pair, not used for ψ) and all bodies involved form a quarantine that
//            absorbs further contacts and closes silently once its partition has been quiet for
//            τ_settle; fresh episodes then start normally.
//     RESTRUCTURING  a free agglomerate (no open episode) that splits with no new contact is
//            counted apart with its fragment sizes; it is not a collision outcome.
//   Units: seconds. Sizes are numbers of primary particles (1 = singlet).
#pragma once
#include <cstdint>
#include <map>
#include <vector>

#include "core/json.h"
#include "dem/observe_snapshot.h"

namespace cohbench::dem {

enum class Outcome { Agglomeration, Breakage, Rebound, Interrupted };
const char* outcome_name(Outcome o);

/// Parameters of the episode definition.
struct EventParams {
  double settle_time_s = 0;  ///< τ_settle [s], > 0: quiet time that ends an episode
};
void validate(const EventParams& p);  // throws InvalidParameter

/// A closed two-body episode.
struct EpisodeRecord {
  Outcome outcome = Outcome::Rebound;
  int size_i = 0;              ///< the smaller body (i ≤ j)
  int size_j = 0;
  double t_start_s = 0;        ///< sample at which the new bond was first seen
  double t_end_s = 0;          ///< sample at which the outcome was decided
  std::vector<int> fragments;  ///< breakage: sizes of the final groups of U, descending
};

/// A split of a free agglomerate with no collision in progress.
struct RestructuringRecord {
  double t_s = 0;
  int size = 0;
  std::vector<int> fragments;  ///< descending
};

class EventTracker {
 public:
  explicit EventTracker(EventParams p);

  /// Processes one sample (time t [s], increasing). The first call only records the partition.
  void observe(double t_s, const Agglomerates& agg);

  /// Episodes and restructurings closed since the last take (moved out).
  std::vector<EpisodeRecord> take_closed();
  std::vector<RestructuringRecord> take_restructurings();

  std::size_t open_episodes() const;      ///< two-body episodes still open
  std::size_t open_quarantines() const;
  std::uint64_t multibody_starts() const { return multibody_starts_; }
  std::uint64_t quarantines_closed() const { return quarantines_closed_; }
  const EventParams& params() const { return params_; }

  /// Complete state (bit-exact doubles) for checkpoints, and its inverse.
  Json state() const;
  void restore(const Json& state);

 private:
  struct Episode {
    bool quarantine = false;
    std::vector<std::uint32_t> a, b;   // two-body: members of A and B (ascending)
    std::vector<std::uint32_t> u;      // all members (ascending)
    double t_start = 0, t_change = 0;
    std::vector<std::uint32_t> signature;  // canonical partition of u
  };
  std::vector<std::uint32_t> signature_of(const Episode& e, const Agglomerates& agg) const;
  void enforce_closure(double t, const Agglomerates& agg);
  std::uint64_t merge_into_quarantine(const std::vector<std::uint64_t>& ids,
                                      const std::vector<std::uint32_t>& extra, double t);
  void assign(std::uint64_t id);

  EventParams params_;
  bool have_prev_ = false;
  std::vector<std::uint32_t> prev_comp_;
  std::vector<std::vector<std::uint32_t>> prev_members_;
  std::vector<std::int64_t> episode_of_;   // per particle, -1 = free
  std::map<std::uint64_t, Episode> episodes_;
  std::uint64_t next_id_ = 0;
  std::uint64_t multibody_starts_ = 0, quarantines_closed_ = 0;
  std::vector<EpisodeRecord> closed_;
  std::vector<RestructuringRecord> restructurings_;
};

}  // namespace cohbench::dem
