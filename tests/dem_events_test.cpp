// Unit tests of the collision-episode state machine (src/dem/events.h) on synthetic bond lists.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/error.h"
#include "dem/events.h"

using namespace cohbench;
using namespace cohbench::dem;

namespace {

using Bonds = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
constexpr double kDt = 1.0;       // sample interval [s] (synthetic)
constexpr double kSettle = 3.0;   // tau_settle = 3 samples

struct Driver {
  std::size_t n;
  EventTracker tr{EventParams{kSettle}};
  double t = 0;
  std::vector<EpisodeRecord> closed;
  std::vector<RestructuringRecord> restr;
  explicit Driver(std::size_t n_) : n(n_) {}
  void sample(Bonds b, int repeat = 1) {
    std::sort(b.begin(), b.end());
    for (int k = 0; k < repeat; ++k) {
      tr.observe(t, find_agglomerates(n, b), b);
      t += kDt;
      for (auto& r : tr.take_closed()) closed.push_back(r);
      for (auto& r : tr.take_restructurings()) restr.push_back(r);
    }
  }
};

}  // namespace

TEST(DemEventsUnionFind, ComponentsNumberedBySmallestMember) {
  const auto a = find_agglomerates(6, {{4, 5}, {1, 3}, {3, 4}});
  ASSERT_EQ(a.count(), 3u);
  EXPECT_EQ(a.members[0], (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(a.members[1], (std::vector<std::uint32_t>{1, 3, 4, 5}));
  EXPECT_EQ(a.members[2], (std::vector<std::uint32_t>{2}));
  EXPECT_THROW(find_agglomerates(3, {{0, 3}}), InvalidParameter);
}

TEST(DemEvents, ObserverSampleStepsKeepKdtWithinATenthOfTheContactTime) {
  // t_c = 1e-5 s, dt = 1.3e-7 s: K = floor(0.05 t_c / dt) = 3, K dt <= t_c/10
  EXPECT_EQ(observer_sample_steps("k", 0.05, 1e-5, 1.3e-7), 3);
  EXPECT_EQ(observer_sample_steps("k", 0.1, 1e-5, 1e-6), 1);  // K dt = t_c/10 exactly is allowed
  // dt > t_c/10: refused with the key's name, unless the observer does not run
  try {
    observer_sample_steps("riser.collision_sample_contact_times", 0.05, 1e-5, 2e-6);
    FAIL() << "no error";
  } catch (const cohbench::InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("riser.collision_sample_contact_times"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t_c/10"), std::string::npos) << e.what();
  }
  EXPECT_EQ(observer_sample_steps("k", 0.05, 1e-5, 2e-6, false), 1);
}

TEST(DemEvents, SingletsStickingIsOneAgglomeration) {
  Driver d(3);
  d.sample({});
  d.sample({{0, 1}}, 5);
  ASSERT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Agglomeration);
  EXPECT_EQ(d.closed[0].size_i, 1);
  EXPECT_EQ(d.closed[0].size_j, 1);
  EXPECT_DOUBLE_EQ(d.closed[0].t_start_s, 1.0);
  EXPECT_DOUBLE_EQ(d.closed[0].t_end_s, 1.0 + kSettle);
  EXPECT_EQ(d.tr.open_episodes(), 0u);
}

TEST(DemEvents, ShortContactThenApartIsRebound) {
  Driver d(2);
  d.sample({});
  d.sample({{0, 1}}, 2);
  d.sample({}, 5);
  ASSERT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Rebound);
  EXPECT_DOUBLE_EQ(d.closed[0].t_end_s, 3.0 + kSettle);  // quiet since the split at t = 3
}

TEST(DemEvents, FlickeringContactIsTwoCollisions) {
  // A contact that ends and re-forms is two onsets between distinct bodies, hence two collisions
  // (the engine's contact_onsets counts two as well); the first is decided at the second onset
  // from the partition just before it (apart: a rebound), not from the re-formed bond.
  Driver d(2);
  d.sample({});
  d.sample({{0, 1}});
  d.sample({});
  d.sample({{0, 1}});
  d.sample({}, 5);
  ASSERT_EQ(d.closed.size(), 2u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Rebound);
  EXPECT_EQ(d.closed[0].decided_by, DecidedBy::NextCollision);
  EXPECT_DOUBLE_EQ(d.closed[0].t_end_s, 3.0);
  EXPECT_EQ(d.closed[1].outcome, Outcome::Rebound);
  EXPECT_EQ(d.closed[1].decided_by, DecidedBy::Settled);
  EXPECT_EQ(d.tr.counts().collisions_started, 2u);
  EXPECT_EQ(d.tr.counts().bond_onsets_between_bodies, 2u);
}

TEST(DemEvents, StuckPairHitByThirdBodyIsAgglomerationThenNewCollision) {
  Driver d(3);
  d.sample({});
  d.sample({{0, 1}}, 2);        // 0 and 1 stick
  d.sample({{0, 1}, {1, 2}});   // 2 hits the pair before the (0,1) collision has settled
  d.sample({{0, 1}}, 5);        // and rebounds
  ASSERT_EQ(d.closed.size(), 2u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Agglomeration);
  EXPECT_EQ(d.closed[0].decided_by, DecidedBy::NextCollision);
  EXPECT_EQ(d.closed[1].outcome, Outcome::Rebound);
  EXPECT_EQ(d.closed[1].size_i, 1);
  EXPECT_EQ(d.closed[1].size_j, 2);
  EXPECT_TRUE(d.restr.empty());
}

TEST(DemEvents, DoubletLosingParticleAfterStrikerLeavesIsBreakage) {
  // 0-1 doublet, 2 strikes 0 and rebounds; one sample later 1 leaves: one breakage [1,1,1].
  Driver d(3);
  d.sample({{0, 1}});
  d.sample({{0, 1}, {0, 2}});
  d.sample({{0, 1}});
  d.sample({}, 5);
  ASSERT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Breakage);
  EXPECT_EQ(d.closed[0].size_i, 1);
  EXPECT_EQ(d.closed[0].size_j, 2);
  EXPECT_EQ(d.closed[0].fragments, (std::vector<int>{1, 1, 1}));
  EXPECT_TRUE(d.restr.empty());
}

TEST(DemEvents, StrikerStaysDoubletPartnerLeaves) {
  Driver d(3);
  d.sample({{0, 1}});
  d.sample({{0, 1}, {0, 2}});
  d.sample({{0, 2}}, 5);
  ASSERT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Breakage);
  EXPECT_EQ(d.closed[0].fragments, (std::vector<int>{2, 1}));
}

TEST(DemEvents, CaptureWithSeveralContactsIsOneEpisode) {
  // Triplet 0-1-2 captures singlet 3, which rolls into contact with 1 and 2 (new bonds, same agglomerate).
  Driver d(4);
  d.sample({{0, 1}, {1, 2}});
  d.sample({{0, 1}, {1, 2}, {2, 3}});
  d.sample({{0, 1}, {1, 2}, {2, 3}, {1, 3}});
  d.sample({{0, 1}, {1, 2}, {1, 3}});
  d.sample({{0, 1}, {1, 2}, {1, 3}, {0, 3}}, 6);
  ASSERT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Agglomeration);
  EXPECT_EQ(d.closed[0].size_i, 1);
  EXPECT_EQ(d.closed[0].size_j, 3);
}

TEST(DemEvents, ThreeBodiesAtOnceAreTwoMultibodyCollisions) {
  Driver d(4);
  d.sample({});
  d.sample({{0, 1}, {1, 2}}, 6);  // 0, 1, 2 meet at one sample: onsets (0,1) and (1,2)
  ASSERT_EQ(d.closed.size(), 2u);
  for (const auto& r : d.closed) {
    EXPECT_EQ(r.outcome, Outcome::Agglomeration);
    EXPECT_EQ(r.size_i, 1);
    EXPECT_EQ(r.size_j, 1);
    EXPECT_TRUE(r.multibody);
  }
  EXPECT_EQ(d.tr.counts().multibody_collisions, 2u);
  // A new contact with 3 is a normal (1, 3) collision.
  d.sample({{0, 1}, {1, 2}, {2, 3}}, 6);
  ASSERT_EQ(d.closed.size(), 3u);
  EXPECT_EQ(d.closed[2].outcome, Outcome::Agglomeration);
  EXPECT_EQ(d.closed[2].size_i, 1);
  EXPECT_EQ(d.closed[2].size_j, 3);
  EXPECT_FALSE(d.closed[2].multibody);
}

TEST(DemEvents, ThirdBodyDuringContactOverlapsAndBothAreCounted) {
  // 2 arrives one sample after 0-1 touched (younger than tau_decide = 1.5): the (0,1) collision
  // goes on, on its own bonds, and is flagged overlapped; the (2,{0,1}) one is counted as well.
  Driver d(4);
  d.sample({});
  d.sample({{0, 1}});
  d.sample({{0, 1}, {1, 2}});
  EXPECT_TRUE(d.closed.empty());
  d.sample({{0, 1}, {1, 2}}, 2);
  d.sample({{0, 1}}, 6);  // 2 leaves again
  ASSERT_EQ(d.closed.size(), 2u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Agglomeration);
  EXPECT_EQ(d.closed[0].decided_by, DecidedBy::Settled);
  EXPECT_TRUE(d.closed[0].overlapped);
  EXPECT_EQ(d.closed[1].outcome, Outcome::Rebound);
  EXPECT_EQ(d.closed[1].size_i, 1);
  EXPECT_EQ(d.closed[1].size_j, 2);
  EXPECT_FALSE(d.closed[1].overlapped);
  EXPECT_EQ(d.tr.counts().overlapped_collisions, 1u);
  EXPECT_TRUE(d.restr.empty());
  EXPECT_EQ(d.tr.open_episodes(), 0u);
}

TEST(DemEvents, ThirdBodyAfterTheContactDecidesFromThePartitionBefore) {
  // With tau_decide = 0 every touch decides: 2 knocks 0 off the doublet it had just formed with 1;
  // (0,1) is an agglomeration (connected before 2 came), (2,{0,1}) a breakage.
  EventTracker tr(EventParams{kSettle, 0.0, 0.0});
  double t = 0;
  std::vector<EpisodeRecord> c;
  for (Bonds b : std::vector<Bonds>{{}, {{0, 1}}, {{0, 1}, {1, 2}}, {{1, 2}}, {{1, 2}}, {{1, 2}}, {{1, 2}}}) {
    tr.observe(t++, find_agglomerates(3, b), b);
    for (auto& r : tr.take_closed()) c.push_back(r);
  }
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].outcome, Outcome::Agglomeration);
  EXPECT_EQ(c[0].decided_by, DecidedBy::NextCollision);
  EXPECT_EQ(c[1].outcome, Outcome::Breakage);
  EXPECT_EQ(c[1].fragments, (std::vector<int>{2, 1}));
}

TEST(DemEvents, OverlappingCollisionsEachJudgedOnTheirOwnBonds) {
  // The doublet 0-1 is hit by 2; one sample later 3 hits 2 while 0 leaves. (2,{0,1}) is young
  // (overlapped) and judged on bonds inside {0,1,2}: breakage {2,1}; (3,{0,1,2}) on bonds inside
  // {0..3}: breakage {3,1}. The split is part of both, not a restructuring.
  Driver d(4);
  d.sample({{0, 1}});
  d.sample({{0, 1}, {1, 2}});
  d.sample({{1, 2}, {2, 3}});
  d.sample({{1, 2}, {2, 3}}, 5);
  ASSERT_EQ(d.closed.size(), 2u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Breakage);
  EXPECT_EQ(d.closed[0].fragments, (std::vector<int>{2, 1}));
  EXPECT_TRUE(d.closed[0].overlapped);
  EXPECT_EQ(d.closed[1].outcome, Outcome::Breakage);
  EXPECT_EQ(d.closed[1].size_i, 1);
  EXPECT_EQ(d.closed[1].size_j, 3);
  EXPECT_EQ(d.closed[1].fragments, (std::vector<int>{3, 1}));
  EXPECT_TRUE(d.restr.empty());
}

TEST(DemEvents, SlowlySplittingBodyIsDecidedAtMaxDuration) {
  // A singlet hits a 5-chain that then sheds one member every 2 samples (tau_settle = 3): the
  // partition never stays quiet long enough, and tau_max = 6 decides it.
  EventTracker tr(EventParams{kSettle, 6.0, -1.0});
  Bonds chain = {{0, 1}, {1, 2}, {2, 3}, {3, 4}};
  double t = 0;
  auto obs = [&](Bonds b) {
    std::sort(b.begin(), b.end());
    tr.observe(t, find_agglomerates(6, b), b);
    t += kDt;
  };
  obs(chain);
  Bonds b = chain;
  b.emplace_back(4, 5);
  obs(b);  // onset (5, chain) at t = 1
  for (int k = 0; k < 4; ++k) {
    obs(b);
    b.erase(b.begin());  // shed 0, then 1, ...
    obs(b);
  }
  const auto c = tr.take_closed();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].decided_by, DecidedBy::MaxDuration);
  EXPECT_DOUBLE_EQ(c[0].t_end_s - c[0].t_start_s, 6.0);
  EXPECT_EQ(c[0].outcome, Outcome::Breakage);
}

TEST(DemEvents, AccountingBalancesOnRandomBondHistories) {
  // Random bond graphs evolving by small changes: every onset between distinct bodies is one
  // collision, decided or pending, and each decided one has exactly one outcome.
  std::mt19937_64 rng(12345);
  const std::uint32_t n = 24;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> all;
  for (std::uint32_t p = 0; p < n; ++p)
    for (std::uint32_t q = p + 1; q < n; ++q) all.emplace_back(p, q);
  EventTracker tr(EventParams{3.0, 12.0, -1.0});
  std::vector<char> on(all.size(), 0);
  std::uint64_t outcomes = 0;
  for (int step = 0; step < 4000; ++step) {
    for (int k = 0; k < 2; ++k) {  // toggle two random pairs (bonds mostly short-lived)
      const auto e = std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng);
      on[e] = on[e] ? (rng() % 3 != 0 ? 0 : 1) : (rng() % 8 == 0 ? 1 : 0);
    }
    Bonds b;
    for (std::size_t e = 0; e < all.size(); ++e)
      if (on[e]) b.push_back(all[e]);
    tr.observe(step, find_agglomerates(n, b), b);
    for (const auto& r : tr.take_closed()) {
      ++outcomes;
      EXPECT_GE(r.size_i, 1);
      EXPECT_LE(r.size_i, r.size_j);
      if (r.outcome == Outcome::Breakage) {
        int total = 0;
        for (int f : r.fragments) total += f;
        EXPECT_EQ(total, r.size_i + r.size_j);
      }
    }
    tr.take_restructurings();
  }
  const auto& c = tr.counts();
  EXPECT_GT(c.collisions_started, 100u);
  EXPECT_EQ(c.collisions_decided, outcomes);
  EXPECT_EQ(c.collisions_started, c.collisions_decided + tr.open_episodes());
  EXPECT_EQ(c.decided_settled + c.decided_next_collision + c.decided_max_duration, c.collisions_decided);
  EXPECT_GE(c.bond_onsets_between_bodies, c.collisions_started);
}

TEST(DemEvents, FreeSplitIsRestructuringNotCollision) {
  Driver d(3);
  d.sample({{0, 1}, {1, 2}});
  d.sample({{0, 1}});
  EXPECT_TRUE(d.closed.empty());
  ASSERT_EQ(d.restr.size(), 1u);
  EXPECT_EQ(d.restr[0].size, 3);
  EXPECT_EQ(d.restr[0].fragments, (std::vector<int>{2, 1}));
}

TEST(DemEvents, SimultaneousIndependentPairsAreSeparateEpisodes) {
  Driver d(4);
  d.sample({});
  d.sample({{0, 1}, {2, 3}});
  d.sample({{0, 1}}, 5);
  ASSERT_EQ(d.closed.size(), 2u);
  int agg = 0, reb = 0;
  for (const auto& r : d.closed) (r.outcome == Outcome::Agglomeration ? agg : reb) += 1;
  EXPECT_EQ(agg, 1);
  EXPECT_EQ(reb, 1);
}

TEST(DemEvents, OutcomeIndependentOfSettleTimeWithinRange) {
  // Same bond history, tau_settle from 2 to 5 samples: same outcomes.
  const std::vector<Bonds> hist = {{{0, 1}}, {{0, 1}, {0, 2}}, {{0, 1}}, {}, {}, {}, {}, {}, {}, {}};
  for (double settle : {2.0, 3.0, 4.0, 5.0}) {
    EventTracker tr(EventParams{settle});
    double t = 0;
    for (const auto& b : hist) tr.observe(t++, find_agglomerates(3, b), b);
    const auto c = tr.take_closed();
    ASSERT_EQ(c.size(), 1u) << settle;
    EXPECT_EQ(c[0].outcome, Outcome::Breakage) << settle;
  }
}

TEST(DemEvents, StateRoundTripContinuesIdentically) {
  const std::vector<Bonds> hist = {{}, {{0, 1}}, {{0, 1}, {2, 3}}, {{0, 1}, {1, 2}, {2, 3}}, {{0, 1}}, {{0, 1}},
                                   {{0, 1}, {3, 4}}, {{3, 4}}, {}, {}, {}, {}, {}, {}};
  auto run = [&](std::size_t cut) {
    EventTracker tr(EventParams{kSettle});
    std::vector<EpisodeRecord> out;
    double t = 0;
    for (std::size_t k = 0; k < hist.size(); ++k) {
      if (k == cut) {
        const Json s = tr.state();
        EventTracker fresh(EventParams{1.0});
        fresh.restore(Json::parse(s.dump()));
        tr = fresh;
      }
      tr.observe(t++, find_agglomerates(5, hist[k]), hist[k]);
      for (auto& r : tr.take_closed()) out.push_back(r);
      tr.take_restructurings();
    }
    return out;
  };
  const auto ref = run(hist.size());
  ASSERT_FALSE(ref.empty());
  for (std::size_t cut : {1u, 3u, 5u, 8u}) {
    const auto got = run(cut);
    ASSERT_EQ(got.size(), ref.size()) << cut;
    for (std::size_t k = 0; k < ref.size(); ++k) {
      EXPECT_EQ(got[k].outcome, ref[k].outcome);
      EXPECT_EQ(got[k].t_start_s, ref[k].t_start_s);
      EXPECT_EQ(got[k].fragments, ref[k].fragments);
      EXPECT_EQ(got[k].decided_by, ref[k].decided_by);
    }
  }
}

TEST(DemEvents, RejectsNonPositiveSettleTimeAndShortMaxDuration) {
  EXPECT_THROW(EventTracker(EventParams{0.0}), InvalidParameter);
  EXPECT_THROW(EventTracker(EventParams{2.0, 1.0}), InvalidParameter);
  EXPECT_THROW(EventTracker(EventParams{2.0, 0.0, 3.0}), InvalidParameter);
}

TEST(DemEvents, RefusesCheckpointOfTheEarlierDefinition) {
  EventTracker tr(EventParams{1.0});
  Json old = tr.state();
  old.erase("format");
  try {
    tr.restore(old);
    FAIL() << "expected InvalidParameter";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("cohbench-events/2"), std::string::npos) << e.what();
  }
}
