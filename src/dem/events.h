// cohbench dem — collision events between agglomerates: every contact onset between two distinct
// bodies is one collision with exactly one outcome (overlapping episodes).
//
// Model card
//   Name: collision outcomes between agglomerates for the extraction of success factors and
//     collision frequencies (Kellogg et al. 2023, Sec. 2.1.3: "breakage occurs if any particle
//     breaks off either original agglomerate"; agglomeration = the two become one).
//   References: [Kellogg2023] Sec. 2.1.3; design note /work/shared/notes/collision-events.md;
//     the full definition with its rationale is docs/theory-events.md and docs/conventions.md
//     ("DEM observables and events").
//   Input: the bond list and its partition into agglomerates at successive samples
//     (observe_snapshot.h), sampled every K steps with K·dt ≤ t_c/10 so that no contact is born
//     and ended unseen.
//   Definition (summary; docs/theory-events.md has the cases):
//     ONSET  a bond present at this sample and absent at the previous one whose two particles
//            belonged to different previous-sample agglomerates X ≠ Y. Every unordered pair of
//            previous agglomerates {X, Y} joined by at least one such bond at a sample is one
//            collision (several new bonds between the same two bodies at one sample are one
//            collision; they are counted as `bond_onsets_between_bodies`). The collision's bodies
//            are A = members of X, B = members of Y, and its body is U = A ∪ B.
//     STATE  the partition of U under the bond graph *restricted to U* (bonds with both ends in
//            U): a third body touching U does not change it. Episodes overlap: a particle may
//            belong to several pending collisions.
//     END    at the first of
//            (a) settled: the restricted partition has not changed for τ_settle;
//            (b) next collision: a later onset involves a body holding a member of U, and either
//                joins two groups of U again (a re-contact of the same bodies) or finds U's
//                partition unchanged for at least τ_decide (the contact is over); the outcome is
//                then decided from the partition of the previous sample (before that body was
//                touched), so each rearrangement belongs to one collision. A younger collision
//                (third body during the contact itself) is not decided: it goes on, on its own
//                bonds, and is flagged `overlapped`;
//            (c) maximum duration τ_max after the onset (a body that never stops rearranging).
//            Outcome: one group → agglomeration; exactly the groups A and B → rebound; anything
//            else → breakage, with the fragment sizes (the daughter distribution).
//     RESTRUCTURING  a previous agglomerate that is split now, is not a body of an onset at this
//            sample and holds no member of a pending collision: counted apart with its fragment
//            sizes; it is not a collision outcome.
//   Accounting (tested): collisions started = collisions decided + collisions pending;
//     bond_onsets_between_bodies ≥ collisions started (equal unless two bodies first touch at
//     several points within one sample interval).
//   Units: seconds. Sizes are numbers of primary particles (1 = singlet).
#pragma once
#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "core/json.h"
#include "core/json_read.h"
#include "dem/observe_snapshot.h"

namespace cohbench::dem {

enum class Outcome { Agglomeration, Breakage, Rebound };
const char* outcome_name(Outcome o);

/// How a collision's outcome was decided (END rule (a), (b) or (c) above).
enum class DecidedBy { Settled, NextCollision, MaxDuration };
const char* decided_by_name(DecidedBy d);

/// Parameters of the collision definition.
struct EventParams {
  double settle_time_s = 0;        ///< τ_settle [s], > 0: quiet time that ends a collision
  double max_duration_s = 0;       ///< τ_max [s], ≥ τ_settle; <= 0 selects 10 τ_settle
  double decide_time_s = -1;       ///< τ_decide [s], in [0, τ_settle]; < 0 selects τ_settle / 2
};
void validate(const EventParams& p);  // throws InvalidParameter

/// The observers' sampling interval in DEM steps: K = max(1, floor(fraction t_c / dt)), fraction
/// in (0, 0.1] (the keys' range), so that K dt <= t_c/10 and no contact is born and ended unseen.
/// With require_tenth, throws InvalidParameter naming key when even K = 1 exceeds t_c/10 (dt > t_c/10).
/// contact_time_s = t_c at dem.reference_impact_speed [s], dt_s the DEM step [s].
std::int64_t observer_sample_steps(const char* key, double fraction, double contact_time_s, double dt_s,
                                   bool require_tenth = true);

/// One decided collision.
struct EpisodeRecord {
  Outcome outcome = Outcome::Rebound;
  int size_i = 0;              ///< the smaller body (i ≤ j)
  int size_j = 0;
  double t_start_s = 0;        ///< sample at which the new bond was first seen
  double t_end_s = 0;          ///< sample at which the outcome was decided
  std::vector<int> fragments;  ///< breakage: sizes of the final groups of U, descending
  DecidedBy decided_by = DecidedBy::Settled;
  bool multibody = false;      ///< one of its bodies met another body at the same sample too
  bool overlapped = false;     ///< a third body touched it before τ_decide (END (b) not applied)
};

/// The first new bond of a collision started at the last sample (for impact-speed statistics).
struct OnsetBond {
  std::uint32_t p = 0, q = 0;  ///< the bonded particles (p < q)
  int size_i = 0, size_j = 0;  ///< the collision's body sizes (i <= j)
};

/// A split of an agglomerate with no collision in progress.
struct RestructuringRecord {
  double t_s = 0;
  int size = 0;
  std::vector<int> fragments;  ///< descending
};

/// Cumulative bookkeeping of the tracker (docs/theory-events.md, "Accounting").
struct EventCounts {
  std::uint64_t collisions_started = 0;          ///< body-pair onsets
  std::uint64_t collisions_decided = 0;
  std::uint64_t bond_onsets_between_bodies = 0;  ///< new bonds joining two previous agglomerates
  std::uint64_t bond_onsets_within_bodies = 0;   ///< new bonds inside one previous agglomerate
  std::uint64_t multibody_collisions = 0;        ///< started with a body that met another at once
  std::uint64_t overlapped_collisions = 0;       ///< touched by a later collision before τ_decide
  std::uint64_t decided_settled = 0, decided_next_collision = 0, decided_max_duration = 0;
  std::uint64_t restructurings = 0;
};

class EventTracker {
 public:
  explicit EventTracker(EventParams p);

  /// Processes one sample (time t [s], increasing): `bonds` sorted by (p, q) with p < q, and
  /// `agg` their connected components. The first call only records the partition.
  void observe(double t_s, const Agglomerates& agg, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds);

  /// Collisions and restructurings decided since the last take (moved out).
  std::vector<EpisodeRecord> take_closed();
  std::vector<RestructuringRecord> take_restructurings();

  std::size_t open_episodes() const { return episodes_.size(); }  ///< collisions pending
  /// Collisions started at the last observe(), one bond each (valid until the next call).
  const std::vector<OnsetBond>& last_onsets() const { return last_onsets_; }
  const EventCounts& counts() const { return counts_; }
  const EventParams& params() const { return params_; }

  /// Complete state (bit-exact doubles) for checkpoints, and its inverse. Checkpoints of the
  /// earlier interrupted/quarantine tracker are refused with a message naming the format.
  Json state() const;
  void restore(const JsonIn& state);

 private:
  struct Episode {
    std::vector<std::uint32_t> a, b;   // members of A and B (ascending)
    std::vector<std::uint32_t> u;      // all members (ascending)
    double t_start = 0, t_change = 0;
    bool multibody = false;
    bool overlapped = false;
    std::vector<std::uint32_t> signature;  // canonical restricted partition of u (last sample)
  };
  void restricted_signature(const Episode& e, std::vector<std::uint32_t>& sig);
  void build_adjacency(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds);
  void decide(std::uint64_t id, double t, DecidedBy how);
  void link(std::uint64_t id);
  void unlink(std::uint64_t id);

  EventParams params_;
  bool have_prev_ = false;
  std::vector<std::uint32_t> prev_comp_;
  // The previous partition's members, flattened (component x: prev_flat_[prev_off_[x] ..
  // prev_off_[x + 1]), ascending): copied per sample without one allocation per agglomerate.
  std::vector<std::uint32_t> prev_off_, prev_flat_;
  std::span<const std::uint32_t> prev_members(std::uint32_t x) const {
    return {prev_flat_.data() + prev_off_[x], prev_off_[x + 1] - prev_off_[x]};
  }
  std::size_t prev_count() const { return prev_off_.empty() ? 0 : prev_off_.size() - 1; }
  void set_prev(const Agglomerates& agg);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> prev_bonds_;
  std::vector<std::vector<std::uint64_t>> episodes_of_;  // per particle: pending collisions holding it
  std::map<std::uint64_t, Episode> episodes_;
  std::uint64_t next_id_ = 0;
  EventCounts counts_;
  std::vector<EpisodeRecord> closed_;
  std::vector<RestructuringRecord> restructurings_;
  std::vector<OnsetBond> last_onsets_;
  // per-sample scratch
  std::vector<std::uint32_t> adj_start_, adj_;
  bool adj_valid_ = false;
  std::vector<std::uint64_t> stamp_;
  std::uint64_t stamp_now_ = 0;
  std::vector<std::uint32_t> group_, queue_;
  std::vector<std::uint8_t> touched_;   // particles of changed bonds at this sample (reset after)
  std::vector<std::uint32_t> touched_list_;
};

}  // namespace cohbench::dem
