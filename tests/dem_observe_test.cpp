// Unit tests of the DEM observers (src/dem/observe_snapshot.h) and statistics (src/dem/statistics.h).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "dem/observe_snapshot.h"
#include "dem/statistics.h"

using namespace cohbench;
using namespace cohbench::dem;

namespace {
constexpr double kL = 1.0e-3;      // box side [m]
constexpr double kRate = 100.0;    // shear rate [1/s]
constexpr double kMass = 2.0e-10;  // [kg]

Snapshot make(std::vector<Vec3> r, std::vector<Vec3> v) {
  Snapshot s;
  s.box_length_m = kL;
  s.shear_rate_s = kRate;
  s.offset_m = 0.3 * kL;
  s.position_m = std::move(r);
  s.velocity_m_s = std::move(v);
  s.mass_kg.assign(s.position_m.size(), kMass);
  s.radius_m.assign(s.position_m.size(), 1e-5);
  return s;
}
}  // namespace

TEST(DemObserveTemperature, StreamingProfileHasZeroTemperature) {
  Snapshot s = make({{1e-4, 1e-4, 5e-4}, {2e-4, 9e-4, 5e-4}},
                    {{kRate * (1e-4 - kL / 2), 0, 0}, {kRate * (9e-4 - kL / 2), 0, 0}});
  double theta = 1, T = 1;
  particle_temperature(s, theta, T);
  EXPECT_NEAR(theta, 0.0, 1e-30);
  EXPECT_NEAR(T, 0.0, 1e-40);
}

TEST(DemObserveTemperature, KnownFluctuationGivesThetaAndT) {
  // Peculiar velocities (0.3, 0, 0.4) and (0, -0.5, 0): |C|^2 = 0.25 each -> theta = 0.25/3.
  Snapshot s = make({{1e-4, 2e-4, 5e-4}, {2e-4, 7e-4, 5e-4}},
                    {{kRate * (2e-4 - kL / 2) + 0.3, 0, 0.4}, {kRate * (7e-4 - kL / 2), -0.5, 0}});
  double theta = 0, T = 0;
  particle_temperature(s, theta, T);
  EXPECT_DOUBLE_EQ(theta, 0.25 / 3.0);
  EXPECT_DOUBLE_EQ(T, kMass * 0.25 / 3.0);
}

TEST(DemObserveImage, LeesEdwardsMinimumImageShiftsX) {
  // a near the top, b near the bottom: a's image below is at (xa - offset, ya - L).
  const Vec3 a{0.5e-3, 0.99e-3, 0.5e-3}, b{0.2e-3 + 0.0, 0.01e-3, 0.5e-3};
  int ky = 0;
  const Vec3 d = le_minimum_image(a, b, kL, 0.3e-3, &ky);
  EXPECT_EQ(ky, 1);
  EXPECT_NEAR(d[0], 0.5e-3 - 0.3e-3 - 0.2e-3, 1e-15);
  EXPECT_NEAR(d[1], -0.02e-3, 1e-15);
  EXPECT_NEAR(d[2], 0.0, 1e-15);
}

TEST(DemObserveAgglomerate, RigidDoubletAcrossShearedFaceHasZeroFluctuation) {
  // Doublet straddling y = 0/L: member 0 at the top, member 1 at the bottom (its image is
  // above 0 at x + offset). Both move with the streaming velocity at their unwrapped heights, so
  // in the unwrapped frame they move as one with the stream: the COM fluctuation must vanish.
  const double off = 0.3 * kL, sep = 1e-5;
  const Vec3 r0{0.4e-3, kL - sep / 2, 0.5e-3};
  const Vec3 r1{std::fmod(0.4e-3 - off + 10 * kL, kL), sep / 2, 0.5e-3};  // = image of (0.4e-3, L + sep/2)
  const double y0 = kL - sep / 2, y1_unwrapped = kL + sep / 2;
  // Lab velocity of member 1 in its wrapped position: stream(y1_unwrapped) - rate*L.
  Snapshot s = make({r0, r1}, {{kRate * (y0 - kL / 2), 0, 0}, {kRate * (y1_unwrapped - kL / 2) - kRate * kL, 0, 0}});
  s.bonds = {{0, 1}};
  const auto agg = find_agglomerates(2, s.bonds);
  ASSERT_EQ(agg.count(), 1u);
  const auto C = agglomerate_fluctuation_velocities(s, agg);
  EXPECT_NEAR(C[0][0], 0.0, 1e-12);
  const auto t = measure_temperatures(s, agg, 5);
  EXPECT_EQ(t.count_by_size[1], 1u);
  EXPECT_NEAR(t.theta_by_size_m2_s2[1], 0.0, 1e-24);
  EXPECT_TRUE(std::isnan(t.theta_by_size_m2_s2[0]));
}

TEST(DemObserveAgglomerate, CentreOfMassVelocityAveragesMembers) {
  Snapshot s = make({{0.5e-3, 0.5e-3, 0.5e-3}, {0.51e-3, 0.5e-3, 0.5e-3}, {0.1e-3, 0.1e-3, 0.1e-3}},
                    {{0.2, 0.0, 0.0}, {0.0, 0.4, 0.0}, {0, 0, 0}});
  s.shear_rate_s = 0;
  s.bonds = {{0, 1}};
  const auto agg = find_agglomerates(3, s.bonds);
  const auto C = agglomerate_fluctuation_velocities(s, agg);
  EXPECT_DOUBLE_EQ(C[0][0], 0.1);
  EXPECT_DOUBLE_EQ(C[0][1], 0.2);
  const auto t = measure_temperatures(s, agg, 1);  // S = 1: the doublet counts above S
  EXPECT_EQ(t.particles_above_S, 2u);
  EXPECT_EQ(t.count_by_size[0], 1u);
}

TEST(DemObserveLabels, LabelsPersistThroughMergeAndSplit) {
  PersistentLabels pl;
  const auto l0 = pl.update(find_agglomerates(4, {}));
  EXPECT_EQ(l0, (std::vector<std::uint64_t>{0, 1, 2, 3}));
  const auto l1 = pl.update(find_agglomerates(4, {{1, 2}, {2, 3}}));  // 1,2,3 merge: smallest label wins tie
  EXPECT_EQ(l1, (std::vector<std::uint64_t>{0, 1}));
  const auto l2 = pl.update(find_agglomerates(4, {{2, 3}}));  // 1 leaves: {2,3} keeps 1, {1} is new
  EXPECT_EQ(l2, (std::vector<std::uint64_t>{0, 4, 1}));
}

TEST(DemStatistics, AttributesEpisodesAndAveragesPerInterval) {
  std::vector<IntervalSpec> iv = {{0, 75.0, 0.0, 1.0}, {1, 200.0, 1.0, 2.0}};
  ShearStatistics st(2, 4, 2.0, 0.5, iv, 1.0, 2.0, 2);
  Temperatures t;
  t.theta_by_size_m2_s2 = {1.0, 3.0};
  t.T_by_size_J = {2.0, 6.0};
  t.theta_imposed_by_size_m2_s2 = {1.5, 3.5};
  t.count_by_size = {2, 1};
  for (double time : {0.0, 0.5, 1.0, 1.5}) {
    t.theta_particle_m2_s2 = time;  // 0, 0.5 | 1, 1.5
    t.T_particle_J = 2 * time;
    t.particles_above_S = time < 1.0 ? 3 : 0;  // 3 of the 4 particles above S in interval 0 only
    st.add_sample(time, t, Agglomerates{});
  }
  st.add_episode({Outcome::Agglomeration, 1, 1, 0.2, 0.3, {}});
  st.add_episode({Outcome::Breakage, 1, 2, 1.2, 1.3, {1, 1, 1}});
  st.add_episode({Outcome::Breakage, 1, 2, 1.4, 1.5, {2, 1}, DecidedBy::NextCollision, true});
  st.add_episode({Outcome::Rebound, 1, 1, 1.4, 1.5, {}, DecidedBy::NextCollision});
  st.add_episode({Outcome::Rebound, 1, 3, 1.4, 1.5, {}});  // size 3 > S = 2
  const Json j = st.intervals_json();
  ASSERT_EQ(j.size(), 2u);
  EXPECT_DOUBLE_EQ(j[0]["theta_particle_m2_s2"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j[1]["theta_particle_m2_s2"].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(j[0]["sampled_time_s"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j[0]["exposure_m3_s"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j[0]["mean_number_density_m3"][0].get<double>(), 1.0);  // 2 singlets / 2 m^3
  EXPECT_EQ(j[0]["pairs"][0]["agglomerations"].get<int>(), 1);
  EXPECT_EQ(j[1]["pairs"].size(), 2u);  // (1,1), (1,2)
  EXPECT_EQ(j[1]["pairs"][0]["collisions"].get<int>(), 1);
  EXPECT_EQ(j[1]["pairs"][0]["rebounds"].get<int>(), 1);
  EXPECT_EQ(j[1]["pairs"][0]["decided_next_collision"].get<int>(), 1);
  EXPECT_EQ(j[1]["pairs"][1]["breakages"].get<int>(), 2);
  EXPECT_EQ(j[1]["pairs"][1]["decided_next_collision"].get<int>(), 1);
  EXPECT_EQ(j[1]["pairs"][1]["multibody"].get<int>(), 1);
  EXPECT_EQ(st.collisions_total(), 4u);
  EXPECT_EQ(st.collisions_above_S_total(), 1u);
  EXPECT_EQ(j[1]["episodes_above_S"].get<int>(), 1);
  const Json d = st.daughters_json();
  EXPECT_EQ(d["breakages"].get<int>(), 2);
  EXPECT_EQ(d["singlet_only"].get<int>(), 1);
  EXPECT_EQ(d["exchanges"].get<int>(), 1);  // {2, 1} from a (1, 2) collision: members swapped
  EXPECT_EQ(d["fragment_size_counts"][0].get<int>(), 4);
  EXPECT_EQ(d["fragment_size_counts"][1].get<int>(), 1);
  // Per interval: the daughters of the breakages that started there, the fraction above S of its
  // samples; summed over intervals they are the whole-run figures.
  EXPECT_EQ(j[0]["daughters"]["breakages"].get<int>(), 0);
  EXPECT_EQ(j[1]["daughters"].dump(), d.dump());
  EXPECT_DOUBLE_EQ(j[0]["fraction_particles_above_S"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j[1]["fraction_particles_above_S"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(st.fraction_particles_above_S(), 0.375);
  // Window [1, 2) in two blocks: block means 1 and 1.5 -> mean 1.25, stderr = 0.25.
  const auto w = st.theta_window();
  EXPECT_DOUBLE_EQ(w.mean, 1.25);
  EXPECT_DOUBLE_EQ(w.stderr_, 0.25);
  EXPECT_EQ(w.blocks, 2);
  // Round trip of the state.
  ShearStatistics back(2, 4, 2.0, 0.5, iv, 1.0, 2.0, 2);
  back.restore(Json::parse(st.state().dump()));
  EXPECT_EQ(back.intervals_json().dump(), j.dump());
  EXPECT_EQ(back.daughters_json().dump(), d.dump());
  // A checkpoint from before the per-interval daughters: whole-run figures kept, per-interval
  // ones omitted (they would miss the run's first part).
  Json old_state = Json::parse(st.state().dump());
  old_state.erase("per_interval_daughters");
  old_state.erase("exchanges");
  for (auto& s : old_state["intervals"]) {
    s.erase("daughters");
    s.erase("sum_fraction_above");
  }
  ShearStatistics old(2, 4, 2.0, 0.5, iv, 1.0, 2.0, 2);
  old.restore(old_state);
  Json d_old = d;
  d_old.erase("exchanges");  // not counted before: omitted, never a silent 0
  EXPECT_EQ(old.daughters_json().dump(), d_old.dump());
  EXPECT_DOUBLE_EQ(old.fraction_particles_above_S(), 0.375);
  for (const auto& x : old.intervals_json()) {
    EXPECT_FALSE(x.contains("daughters"));
    EXPECT_FALSE(x.contains("fraction_particles_above_S"));
  }
  // ... and the checkpoint it writes says so, so a second resume keeps them omitted.
  ShearStatistics again(2, 4, 2.0, 0.5, iv, 1.0, 2.0, 2);
  again.restore(Json::parse(old.state().dump()));
  EXPECT_FALSE(again.intervals_json()[0].contains("daughters"));
}

TEST(DemStatistics, RejectsBadConstruction) {
  std::vector<IntervalSpec> iv = {{0, 75.0, 0.0, 1.0}};
  EXPECT_THROW(ShearStatistics(0, 4, 1.0, 0.1, iv, 0, 1, 2), InvalidParameter);
  EXPECT_THROW(ShearStatistics(5, 4, -1.0, 0.1, iv, 0, 1, 2), InvalidParameter);
  EXPECT_THROW(ShearStatistics(5, 4, 1.0, 0.1, iv, 1, 1, 2), InvalidParameter);
}
