// Unit tests of the collision-episode state machine (src/dem/events.h) on synthetic bond lists.
#include <gtest/gtest.h>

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
  void sample(const Bonds& b, int repeat = 1) {
    for (int k = 0; k < repeat; ++k) {
      tr.observe(t, find_agglomerates(n, b));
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

TEST(DemEvents, NotSettledWhileStillChanging) {
  // A glancing contact that flickers: the episode lasts until the partition is quiet.
  Driver d(2);
  d.sample({});
  d.sample({{0, 1}});
  d.sample({});
  d.sample({{0, 1}});
  d.sample({}, 5);
  ASSERT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Rebound);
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

TEST(DemEvents, ThreeBodiesAtOnceIsMultibodyQuarantine) {
  Driver d(4);
  d.sample({});
  d.sample({{0, 1}, {1, 2}}, 6);  // 0, 1, 2 meet at one sample
  EXPECT_TRUE(d.closed.empty());
  EXPECT_EQ(d.tr.multibody_starts(), 1u);
  EXPECT_EQ(d.tr.quarantines_closed(), 1u);
  // After the quarantine closes, a new contact with 3 is a normal (3, 1) episode.
  d.sample({{0, 1}, {1, 2}, {2, 3}}, 6);
  ASSERT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Agglomeration);
  EXPECT_EQ(d.closed[0].size_i, 1);
  EXPECT_EQ(d.closed[0].size_j, 3);
}

TEST(DemEvents, ThirdBodyDuringEpisodeInterrupts) {
  Driver d(4);
  d.sample({});
  d.sample({{0, 1}});
  d.sample({{0, 1}, {1, 2}});  // 2 arrives before the (0,1) episode settles
  ASSERT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.closed[0].outcome, Outcome::Interrupted);
  EXPECT_EQ(d.closed[0].size_i, 1);
  EXPECT_EQ(d.closed[0].size_j, 1);
  d.sample({{0, 1}, {1, 2}}, 2);
  d.sample({{0, 1}}, 6);  // the blob restructures inside the quarantine: not a restructuring
  EXPECT_TRUE(d.restr.empty());
  EXPECT_EQ(d.tr.quarantines_closed(), 1u);
  EXPECT_EQ(d.closed.size(), 1u);
  EXPECT_EQ(d.tr.open_episodes() + d.tr.open_quarantines(), 0u);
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
    for (const auto& b : hist) tr.observe(t++, find_agglomerates(3, b));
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
      tr.observe(t++, find_agglomerates(5, hist[k]));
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
    }
  }
}

TEST(DemEvents, RejectsNonPositiveSettleTime) {
  EXPECT_THROW(EventTracker(EventParams{0.0}), InvalidParameter);
}
