// Unit tests of src/extraction: stats.json reader, bounds, likelihood threshold, pooled extraction
// (round trip on exact expected counts), censoring, bootstrap determinism, table and JSON contracts.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.h"
#include "extraction/continuum_inputs.h"
#include "extraction/replicate_stats.h"
#include "extraction/synthetic.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/success_factors.h"

using namespace cohbench;
using namespace cohbench::extraction;

namespace {

/// A two-size truth with the paper's scales (d_1 = 64 um, theta ~ 1e-3 m^2/s^2).
SyntheticTruth two_size_truth(int intervals = 2) {
  SyntheticTruth t;
  t.sizes = 2;
  for (int k = 0; k < intervals; ++k) {
    SyntheticInterval iv;
    iv.sampled_time_s = 0.5;
    iv.theta_m2_s2 = {1e-3 * (1 + 0.5 * (k % 2)), 6e-4};
    iv.number_density_m3 = {6e11, 5e10};
    t.intervals.push_back(iv);
  }
  t.v_a_crit_m_s = {0.02, 0.015, 0.01};
  t.v_b_crit_m_s = {1.0, 0.06, 0.05};
  t.d_coll_m = {64e-6, 70e-6, 80e-6};
  t.g0 = {1, 1, 1};
  t.singlet_only_probability = 0.99;
  return t;
}

/// n synthetic replicates k = 0..n-1 of truth t, replicate k drawn from make_rng(seed, k).
std::vector<ReplicateStats> synthetic_reps(const SyntheticTruth& t, int n, std::uint64_t seed) {
  std::vector<ReplicateStats> reps;
  for (int k = 0; k < n; ++k) {
    Rng rng = make_rng(seed, static_cast<std::uint64_t>(k));
    reps.push_back(synthetic_replicate(t, rng, k, seed));
  }
  return reps;
}

ExtractionParams ideal_params(int resamples = 400) {
  ExtractionParams p;
  p.bootstrap_resamples = resamples;
  p.g0 = G0Model::Ideal;  // the synthetic truth uses g0 = 1
  return p;
}

}  // namespace

TEST(ExtractionPairIndex, DenseAndUniqueOverUpperTriangle) {
  for (int S = 1; S <= 7; ++S) {
    std::set<int> seen;
    for (int i = 1; i <= S; ++i)
      for (int j = i; j <= S; ++j) {
        const int q = pair_index(i, j, S);
        EXPECT_GE(q, 0);
        EXPECT_LT(q, pair_count(S));
        EXPECT_TRUE(seen.insert(q).second);
      }
    EXPECT_EQ(static_cast<int>(seen.size()), pair_count(S));
  }
}

TEST(ExtractionReader, RoundTripsThroughStatsJson) {
  Rng rng = make_rng(1, 2);
  const ReplicateStats r = synthetic_replicate(two_size_truth(), rng, 3, 7);
  const ReplicateStats b = parse_replicate_stats(to_stats_json(r), "mem");
  ASSERT_EQ(b.sizes, 2);
  ASSERT_EQ(b.intervals.size(), r.intervals.size());
  EXPECT_EQ(b.replicate, 3);
  EXPECT_EQ(b.seed, 7u);
  for (std::size_t k = 0; k < r.intervals.size(); ++k)
    for (int q = 0; q < pair_count(2); ++q) {
      EXPECT_EQ(b.intervals[k].pairs[q].collisions, r.intervals[k].pairs[q].collisions);
      EXPECT_EQ(b.intervals[k].pairs[q].agglomerations, r.intervals[k].pairs[q].agglomerations);
      EXPECT_EQ(b.intervals[k].pairs[q].breakages, r.intervals[k].pairs[q].breakages);
    }
  EXPECT_EQ(b.daughters.singlet_only, r.daughters.singlet_only);
}

TEST(ExtractionReader, RejectsWrongFormatInconsistentCountsAndBadPairs) {
  Rng rng = make_rng(1, 2);
  const Json good = to_stats_json(synthetic_replicate(two_size_truth(), rng, 0, 1));
  auto message = [](const Json& j) {
    try {
      parse_replicate_stats(j, "x.json");
    } catch (const InvalidParameter& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Json bad = good;
  bad["format"] = "cohbench-shear-stats/0";
  EXPECT_NE(message(bad).find("format"), std::string::npos);
  bad = good;
  bad["intervals"][0]["pairs"][0]["collisions"] = bad["intervals"][0]["pairs"][0]["collisions"].get<double>() + 1;
  EXPECT_NE(message(bad).find("pairs[0].collisions"), std::string::npos);
  bad = good;
  bad["intervals"][0]["pairs"][0]["i"] = 3;
  EXPECT_NE(message(bad).find("i,j"), std::string::npos);
  bad = good;
  bad["intervals"][0]["mean_number_density_m3"] = Json::array({1.0});
  EXPECT_NE(message(bad).find("mean_number_density_m3"), std::string::npos);
  bad = good;
  bad["intervals"][0]["theta_by_size_m2_s2"][1] = nullptr;  // an absent size is allowed
  EXPECT_TRUE(message(bad).empty());
  EXPECT_TRUE(std::isnan(parse_replicate_stats(bad, "x").intervals[0].theta_by_size_m2_s2[1]));
}

TEST(ExtractionReader, RefusesToMergeTheSameReplicateTwice) {
  Rng rng = make_rng(1, 2);
  const ReplicateStats r = synthetic_replicate(two_size_truth(), rng, 0, 1);
  EXPECT_THROW(check_mergeable({r, r}), InvalidParameter);
  ReplicateStats other = r;
  other.replicate = 1;
  other.sizes = 3;
  EXPECT_THROW(check_mergeable({r, other}), InvalidParameter);
}

TEST(ExtractionBounds, ZeroCountBoundsAreExact) {
  // P(0 successes | n, p_up) = (1 - p_up)^n = 1 - level.
  for (double n : {1.0, 10.0, 1e4}) {
    const double p = zero_count_binomial_upper(n, 0.95);
    EXPECT_NEAR(std::pow(1.0 - p, n), 0.05, 1e-12);
  }
  EXPECT_NEAR(zero_count_poisson_upper(0.95), 2.995732273553991, 1e-12);
  const auto [lo, hi] = clopper_pearson(0, 10, 0.95);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 1.0 - std::pow(0.025, 0.1), 1e-10);
  const auto [lo2, hi2] = clopper_pearson(5, 10, 0.95);  // tabulated: [0.187086, 0.812914]
  EXPECT_NEAR(lo2, 0.187086, 1e-6);
  EXPECT_NEAR(hi2, 0.812914, 1e-6);
}

TEST(ExtractionThresholdMle, OneCellEqualsTheClosedFormInversion) {
  const double s2 = 2e-3;
  const double v = threshold_mle({s2}, {30}, {70});
  EXPECT_NEAR(v, kinetic::v_crit_from_psi_agglomeration(0.3, s2), 1e-12 * v + 1e-15);
  EXPECT_EQ(threshold_mle({s2}, {0}, {5}), 0.0);
  EXPECT_TRUE(std::isinf(threshold_mle({s2}, {5}, {0})));
}

TEST(ExtractionThresholdMle, TwoTemperaturesRecoverTheThresholdFromExpectedCounts) {
  // Expected counts (no noise) at two sigma2 values: the MLE returns the true threshold.
  const double v = 0.03;
  const std::vector<double> s2 = {1e-3, 4e-3};
  std::vector<double> succ, fail;
  for (double s : s2) {
    const double p = kinetic::psi_agglomeration(v, s);
    succ.push_back(1e6 * p);
    fail.push_back(1e6 * (1 - p));
  }
  EXPECT_NEAR(threshold_mle(s2, succ, fail), v, 1e-9);
}

TEST(ExtractionPooled, ExpectedCountsRoundTripToTheTruth) {
  // Replace the Poisson/Monte Carlo counts by their expectations (times a large factor, single
  // interval so the pooled recipe is exact): v_a, v_b and d are returned to rounding accuracy.
  SyntheticTruth t = two_size_truth(1);
  Rng rng = make_rng(3, 4);
  ReplicateStats r = synthetic_replicate(t, rng, 0, 1);
  constexpr double kScale = 1e6;  // counts ~1e8: rounding to integers ~1e-8 relative
  auto& iv = r.intervals[0];
  iv.exposure_m3_s *= kScale;
  for (int i = 1; i <= 2; ++i)
    for (int j = i; j <= 2; ++j) {
      const int q = pair_index(i, j, 2);
      const double s2 = synthetic_sigma2(t, 0, i, j);
      const double n = std::round(kinetic::collision_frequency(iv.number_density_m3[i - 1], iv.number_density_m3[j - 1],
                                                               t.d_coll_m[q], 1.0, s2, i == j) * iv.exposure_m3_s);
      auto& c = iv.pairs[q];
      c.collisions = n;
      c.agglomerations = std::round(n * kinetic::psi_agglomeration(t.v_a_crit_m_s[q], s2));
      c.breakages = std::round(n * kinetic::psi_breakage(t.v_b_crit_m_s[q], s2));
      c.rebounds = n - c.agglomerations - c.breakages;
    }
  ReplicateStats r2 = r;
  r2.replicate = 1;
  const ContinuumInputs x = extract_continuum_inputs({r, r2}, ideal_params(50));
  for (const auto& p : x.pairs) {
    const int q = pair_index(p.i, p.j, 2);
    SCOPED_TRACE("pair " + std::to_string(p.i) + "-" + std::to_string(p.j));
    EXPECT_NEAR(p.v_a_crit_m_s.value / t.v_a_crit_m_s[q], 1.0, 1e-6);
    EXPECT_NEAR(p.d_coll_m.value / t.d_coll_m[q], 1.0, 1e-6);
    if (p.breakages > 0) {
      EXPECT_NEAR(p.v_b_crit_m_s.value / t.v_b_crit_m_s[q], 1.0, 1e-6);
    }
    EXPECT_EQ(p.v_a_crit_m_s.censor, Censor::None);
  }
  // Pair 1-1 with v_b = 1 m/s >> sigma: psi_b = exp(-500) rounds to 0 breakages -> censored lower bound.
  EXPECT_EQ(x.pairs[0].breakages, 0);
  EXPECT_EQ(x.pairs[0].v_b_crit_m_s.censor, Censor::LowerBound);
}

TEST(ExtractionCensoring, ZeroCountsGiveBoundsNeverASilentZero) {
  SyntheticTruth t = two_size_truth();
  Rng rng = make_rng(5, 6);
  std::vector<ReplicateStats> reps;
  for (int k = 0; k < 3; ++k) reps.push_back(synthetic_replicate(t, rng, k, 5));
  // Force: 1-1 no agglomeration; 1-2 all stuck; 2-2 never collided.
  for (auto& r : reps)
    for (auto& iv : r.intervals) {
      auto& a = iv.pairs[pair_index(1, 1, 2)];
      a.rebounds += a.agglomerations;
      a.agglomerations = 0;
      auto& b = iv.pairs[pair_index(1, 2, 2)];
      b.agglomerations = b.collisions;
      b.breakages = b.rebounds = 0;
      iv.pairs[pair_index(2, 2, 2)] = PairCounts{};
    }
  const ContinuumInputs x = extract_continuum_inputs(reps, ideal_params(100));
  const auto& p11 = x.pairs[pair_index(1, 1, 2)];
  EXPECT_EQ(p11.v_a_crit_m_s.censor, Censor::UpperBound);
  EXPECT_GT(p11.v_a_crit_m_s.value, 0.0);
  EXPECT_EQ(p11.v_a_crit_m_s.lo, 0.0);
  const double pz = zero_count_binomial_upper(p11.collisions, 0.95);
  EXPECT_NEAR(p11.v_a_crit_m_s.value, kinetic::v_crit_from_psi_agglomeration(pz, p11.sigma2_m2_s2), 1e-15);
  const auto& p12 = x.pairs[pair_index(1, 2, 2)];
  EXPECT_EQ(p12.v_a_crit_m_s.censor, Censor::LowerBound);
  EXPECT_TRUE(std::isinf(p12.v_a_crit_m_s.hi));
  EXPECT_EQ(p12.v_b_crit_m_s.censor, Censor::LowerBound);
  const auto& p22 = x.pairs[pair_index(2, 2, 2)];
  EXPECT_EQ(p22.v_a_crit_m_s.censor, Censor::Undetermined);
  EXPECT_TRUE(std::isnan(p22.v_a_crit_m_s.value));
  EXPECT_EQ(p22.d_coll_m.censor, Censor::UpperBound);
  EXPECT_GT(p22.d_coll_m.value, 0.0);
  EXPECT_NE(std::find(p22.censored.begin(), p22.censored.end(), "no_collisions"), p22.censored.end());
}

TEST(ExtractionBootstrap, DeterministicPerSeedAndBracketsThePoint) {
  SyntheticTruth t = two_size_truth();
  std::vector<ReplicateStats> reps = synthetic_reps(t, 6, 11);
  ExtractionParams p = ideal_params(300);
  const auto a = extract_continuum_inputs(reps, p);
  const auto b = extract_continuum_inputs(reps, p);
  p.seed += 1;
  const auto c = extract_continuum_inputs(reps, p);
  const auto& pa = a.pairs[pair_index(1, 2, 2)];
  EXPECT_EQ(pa.v_a_crit_m_s.lo, b.pairs[pair_index(1, 2, 2)].v_a_crit_m_s.lo);
  EXPECT_NE(pa.v_a_crit_m_s.lo, c.pairs[pair_index(1, 2, 2)].v_a_crit_m_s.lo);
  EXPECT_LT(pa.v_a_crit_m_s.lo, pa.v_a_crit_m_s.value);
  EXPECT_GT(pa.v_a_crit_m_s.hi, pa.v_a_crit_m_s.value);
  EXPECT_EQ(a.resampling_unit, "replicate");
  // BCa also brackets the point.
  p.interval = IntervalMethod::Bca;
  const auto d = extract_continuum_inputs(reps, p);
  const auto& pd = d.pairs[pair_index(1, 2, 2)];
  EXPECT_LT(pd.d_coll_m.lo, pd.d_coll_m.value);
  EXPECT_GT(pd.d_coll_m.hi, pd.d_coll_m.value);
}

TEST(ExtractionPerInterval, AgreesWithPooledWhenTheTemperatureIsConstant) {
  SyntheticTruth t = two_size_truth();
  for (auto& iv : t.intervals) iv.theta_m2_s2 = {1e-3, 6e-4};
  std::vector<ReplicateStats> reps = synthetic_reps(t, 4, 21);
  ExtractionParams p = ideal_params(0);
  const auto pooled = extract_continuum_inputs(reps, p);
  p.averaging = Averaging::PerInterval;
  const auto per = extract_continuum_inputs(reps, p);
  for (int q = 0; q < pair_count(2); ++q) {
    EXPECT_NEAR(per.pairs[q].v_a_crit_m_s.value / pooled.pairs[q].v_a_crit_m_s.value, 1.0, 1e-9);
    EXPECT_NEAR(per.pairs[q].d_coll_m.value / pooled.pairs[q].d_coll_m.value, 1.0, 1e-9);
  }
}

TEST(ExtractionDiscard, DropsLeadingIntervalsAndRefusesDroppingAll) {
  SyntheticTruth t = two_size_truth();
  std::vector<ReplicateStats> reps = synthetic_reps(t, 3, 41);
  ExtractionParams p = ideal_params(0);
  const auto all = extract_continuum_inputs(reps, p);
  const int n_iv = static_cast<int>(reps.front().intervals.size());
  ASSERT_GE(n_iv, 2);
  p.discard_intervals = 1;
  const auto rest = extract_continuum_inputs(reps, p);
  EXPECT_EQ(all.cells, 3 * n_iv);
  EXPECT_EQ(rest.cells, 3 * (n_iv - 1));
  // The same as extracting from replicates that never had their first interval.
  auto trimmed = reps;
  for (auto& r : trimmed) r.intervals.erase(r.intervals.begin());
  p.discard_intervals = 0;
  const auto ref = extract_continuum_inputs(trimmed, p);
  for (int q = 0; q < pair_count(2); ++q) {
    EXPECT_EQ(rest.pairs[q].collisions, ref.pairs[q].collisions);
    EXPECT_EQ(rest.pairs[q].d_coll_m.value, ref.pairs[q].d_coll_m.value);
  }
  p.discard_intervals = n_iv;
  try {
    extract_continuum_inputs(reps, p);
    FAIL() << "discarding every interval must be refused";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("extraction.discard_intervals"), std::string::npos) << e.what();
  }
}

TEST(ExtractionDiscard, DaughtersAndFractionAboveSFollowTheKeptIntervalsWhenRecorded) {
  SyntheticTruth t = two_size_truth();
  std::vector<ReplicateStats> reps = synthetic_reps(t, 3, 43);
  // Per-interval figures: interval 0 (the cold start) has clustered particles and breakages
  // into doublets, interval 1 none above S and singlet-only breakages.
  for (auto& r : reps) {
    ASSERT_EQ(r.intervals.size(), 2u);
    r.intervals[0].has_daughters = r.intervals[1].has_daughters = true;
    r.intervals[0].daughters = {10, 2, true, 6};
    r.intervals[0].fraction_particles_above_S = 0.5;
    r.intervals[1].daughters = {30, 30, true, 0};
    r.intervals[1].fraction_particles_above_S = 0.0;
    r.daughters = {40, 32};  // the whole-run figures the per-interval ones sum to
    r.fraction_particles_above_S = 0.25;  // equal sampled times
  }
  ExtractionParams p = ideal_params(50);
  const auto all = extract_continuum_inputs(reps, p);
  EXPECT_EQ(all.daughters_scope, "all intervals");
  EXPECT_EQ(all.daughter_breakages, 120);
  EXPECT_DOUBLE_EQ(all.singlet_only_breakage_fraction.value, 96.0 / 120.0);
  EXPECT_DOUBLE_EQ(all.fraction_particles_above_S.value, 0.25);
  EXPECT_EQ(all.exchange_breakages, 18);
  EXPECT_DOUBLE_EQ(all.exchange_breakage_fraction.value, 18.0 / 120.0);
  EXPECT_DOUBLE_EQ(all.singlet_only_fraction_without_exchanges.value, 96.0 / 102.0);
  EXPECT_LT(all.exchange_breakage_fraction.lo, all.exchange_breakage_fraction.value);
  EXPECT_GT(all.exchange_breakage_fraction.hi, all.exchange_breakage_fraction.value);
  p.discard_intervals = 1;
  const auto kept = extract_continuum_inputs(reps, p);
  EXPECT_EQ(kept.daughters_scope, "kept intervals");
  EXPECT_EQ(kept.daughter_breakages, 90);
  EXPECT_EQ(kept.singlet_only_breakage_fraction.value, 1.0);
  EXPECT_EQ(kept.singlet_only_breakage_fraction.censor, Censor::LowerBound);
  EXPECT_EQ(kept.fraction_particles_above_S.value, 0.0);
  EXPECT_EQ(kept.fraction_above_S_by_replicate, (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_EQ(all.fraction_above_S_by_replicate, (std::vector<double>{0.25, 0.25, 0.25}));
  EXPECT_EQ(kept.exchange_breakages, 0);
  EXPECT_EQ(kept.exchange_breakage_fraction.censor, Censor::UpperBound);
  // One run without per-interval figures: the whole-run ones for all, and a note says so.
  reps[1].intervals[0].has_daughters = false;
  const auto whole = extract_continuum_inputs(reps, p);
  EXPECT_EQ(whole.daughters_scope, "whole run");
  EXPECT_EQ(whole.daughter_breakages, 120);
  EXPECT_DOUBLE_EQ(whole.fraction_particles_above_S.value, 0.25);
  bool noted = false;
  for (const auto& n : whole.notes) noted = noted || n.find("whole-run") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_TRUE(std::isnan(whole.exchange_breakages));  // the whole-run counts carry no exchanges here
  EXPECT_EQ(whole.exchange_breakage_fraction.censor, Censor::Undetermined);
  // The reader takes the per-interval keys of stats.json and checks them.
  Json doc = to_stats_json(reps[0]);
  doc["intervals"][1]["daughters"] = Json{{"breakages", 3}, {"singlet_only", 2}};
  doc["intervals"][1]["fraction_particles_above_S"] = 0.125;
  const ReplicateStats back = parse_replicate_stats(doc, "mem");
  EXPECT_FALSE(back.intervals[0].has_daughters);
  EXPECT_TRUE(back.intervals[1].has_daughters);
  EXPECT_EQ(back.intervals[1].daughters.singlet_only, 2);
  EXPECT_EQ(back.intervals[1].fraction_particles_above_S, 0.125);
  doc["intervals"][1]["daughters"]["singlet_only"] = 4;
  EXPECT_THROW(parse_replicate_stats(doc, "mem"), InvalidParameter);
  doc["intervals"][1]["daughters"]["singlet_only"] = 2;
  doc["intervals"][1]["daughters"]["exchanges"] = 1;
  EXPECT_EQ(parse_replicate_stats(doc, "mem").intervals[1].daughters.exchanges, 1);
  doc["intervals"][1]["daughters"]["exchanges"] = 2;  // 2 + 2 singlet-only > 3 breakages
  EXPECT_THROW(parse_replicate_stats(doc, "mem"), InvalidParameter);
  doc["intervals"][1]["daughters"]["exchanges"] = 1;
  doc["intervals"][1]["fraction_particles_above_S"] = 1.5;
  EXPECT_THROW(parse_replicate_stats(doc, "mem"), InvalidParameter);
}

TEST(ExtractionOutput, TableAndJsonCarryTheContractColumnsAndKeys) {
  SyntheticTruth t = two_size_truth();
  std::vector<ReplicateStats> reps = synthetic_reps(t, 3, 31);
  const auto x = extract_continuum_inputs(reps, ideal_params(50));
  const Table tab = to_table(x, "test");
  for (const char* c : {"i", "j", "v_a_crit_m_s", "v_b_crit_m_s", "d_coll_m", "v_a_crit_lo_m_s", "d_coll_hi_m",
                        "censored", "v_a_censor"})
    EXPECT_GE(tab.column_index(c), 0) << c;
  EXPECT_EQ(tab.rows.size(), 3u);
  // figure3_gnuplot reads these 1-based column numbers.
  EXPECT_EQ(tab.column_index("v_a_crit_m_s"), 2);
  EXPECT_EQ(tab.column_index("d_coll_m"), 8);
  EXPECT_EQ(tab.column_index("v_a_censor"), 24);
  EXPECT_EQ(tab.column_index("d_censor"), 26);
  const Table back = Table::parse(tab.to_csv(), "mem");
  EXPECT_EQ(back.numeric_column("j"), (std::vector<double>{1, 2, 2}));
  EXPECT_FALSE(back.meta_value("commit").empty());
  const Json j = to_json(x);
  for (const char* k : {"pairs", "granular_temperature_m2_s2", "singlet_only_breakage_fraction"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* k : {"i", "j", "v_a_crit_m_s", "v_a_ci", "v_b_crit_m_s", "v_b_ci", "d_coll_m", "d_ci", "collisions",
                        "agglomerations", "breakages", "censored"})
    EXPECT_TRUE(j["pairs"][0].contains(k)) << k;
  EXPECT_EQ(j["pairs"][0]["v_a_ci"].size(), 2u);
}

TEST(ExtractionParams, ValidateNamesTheField) {
  ExtractionParams p;
  p.confidence_level = 1.0;
  try {
    validate(p);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("confidence_level"), std::string::npos);
  }
}
