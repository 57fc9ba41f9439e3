// V-EXT-001 — synthetic round trip of the extraction (Sec. 2.1.3): Monte Carlo impacts drawn from
// Eq. (26) at a known σ² with known sticking and breaking thresholds and a known collision
// diameter; the extraction must recover them, and its bootstrap intervals must cover the truth at
// the rate a percentile bootstrap over R replicates achieves.
//
// Run: cohbench verify --filter V-EXT-001 [--quick]
// Expected: point estimates within 4 standard errors of the truth; coverage of the 95 % percentile
//   intervals over many seeds equal to the small-sample prediction (≈ 0.90-0.92 for R = 10) within
//   3 binomial standard deviations, for v_a,crit, v_b,crit and d_ij separately.
#include <cmath>

#include "core/rng.h"
#include "core/table.h"
#include "extraction/continuum_inputs.h"
#include "../references/synthetic_events.h"
#include "extraction/synthetic.h"
#include "verify/registry.h"

#include <gsl/gsl_cdf.h>

using namespace cohbench;
using namespace cohbench::extraction;
using namespace cohbench::verify;

namespace {

constexpr int kReplicates = 10;  // the paper's ensemble (Sec. 2.1.3)
constexpr int kSizes = 3;

/// A three-size truth at the paper's scales: d_1 = 64 um, theta ~ 1e-3 m^2/s^2 (sigma ~ 0.04 m/s),
/// thresholds chosen so that every pair has agglomerations, breakages and rebounds.
SyntheticTruth truth() {
  SyntheticTruth t;
  t.sizes = kSizes;
  for (int k = 0; k < 10; ++k) {  // 5 oscillations x 2 shear steps, constant temperature
    SyntheticInterval iv;
    iv.sampled_time_s = 1.0;
    iv.shear_rate_s = k % 2 ? 200.0 : 75.0;
    iv.theta_m2_s2 = {1.0e-3, 6e-4, 4e-4};
    iv.number_density_m3 = {6.0e11, 6e10, 4e10};
    t.intervals.push_back(iv);
  }
  // pairs: 11 12 13 22 23 33
  t.v_a_crit_m_s = {0.020, 0.018, 0.016, 0.015, 0.014, 0.012};
  t.v_b_crit_m_s = {0.090, 0.060, 0.055, 0.050, 0.045, 0.040};
  t.d_coll_m = {64e-6, 72e-6, 80e-6, 80e-6, 88e-6, 92e-6};
  t.g0 = std::vector<double>(6, 1.0);
  t.singlet_only_probability = 0.99;
  return t;
}

/// Box volume scaled so that counts per ensemble range from ~6e2 (pair 3-3) to ~2e5 (pair 1-1),
/// enough that no designed cell is censored in any seed.
double box_volume() { return 1e-11; }

/// Coverage a percentile bootstrap over R units attains for an asymptotically normal mean-like
/// statistic: bootstrap variance is (R-1)/R of the true one and the SE is itself estimated from R
/// units, so P(|t_{R-1}| < z sqrt((R-1)/R)).  [Efron1993, Ch. 13]
double predicted_coverage(double level, int r) {
  const double z = gsl_cdf_ugaussian_Pinv(0.5 * (1 + level));
  const double w = z * std::sqrt((r - 1.0) / r);
  return 1.0 - 2.0 * gsl_cdf_tdist_Q(w, r - 1.0);
}

}  // namespace

COHBENCH_VERIFICATION_CASE(V_EXT_001, "V-EXT-001", "extraction: synthetic round trip and bootstrap CI coverage") {
  CaseResult res;
  SyntheticTruth t = truth();
  t.box_volume_m3 = box_volume();
  const int seeds = ctx.depth == Depth::Quick ? 120 : ctx.depth == Depth::Default ? 600 : 2000;
  ExtractionParams p;
  p.g0 = G0Model::Ideal;  // the synthetic truth uses g0 = 1 (the Lebowitz g0 is tested in V-EXT-002)
  p.bootstrap_resamples = 1000;  // percentile endpoints from >= 25 tail points (B = 200 adds ~1% under-coverage)
  const int P = pair_count(kSizes);

  // 1. Many independent ensembles; count how often each interval holds the truth.
  std::vector<double> hits_va(P, 0), hits_vb(P, 0), hits_d(P, 0);
  std::vector<double> sum_va(P, 0), sum_vb(P, 0), sum_d(P, 0), sq_va(P, 0), sq_vb(P, 0), sq_d(P, 0);
  int censored = 0;
  ContinuumInputs first;
  for (int s = 0; s < seeds; ++s) {
    std::vector<ReplicateStats> reps;
    for (int r = 0; r < kReplicates; ++r) {
      Rng rng = make_rng(ctx.seed + static_cast<std::uint64_t>(s), static_cast<std::uint64_t>(r));
      reps.push_back(reference::independent_synthetic_replicate(t, rng, r, ctx.seed + s));
    }
    p.seed = ctx.seed + 7919u * static_cast<std::uint64_t>(s);
    const ContinuumInputs x = extract_continuum_inputs(reps, p);
    if (s == 0) first = x;
    for (int q = 0; q < P; ++q) {
      const auto& pr = x.pairs[q];
      if (pr.v_a_crit_m_s.censor != Censor::None || pr.v_b_crit_m_s.censor != Censor::None) ++censored;
      auto in = [](const Estimate& e, double v) { return e.lo <= v && v <= e.hi ? 1.0 : 0.0; };
      hits_va[q] += in(pr.v_a_crit_m_s, t.v_a_crit_m_s[q]);
      hits_vb[q] += in(pr.v_b_crit_m_s, t.v_b_crit_m_s[q]);
      hits_d[q] += in(pr.d_coll_m, t.d_coll_m[q]);
      sum_va[q] += pr.v_a_crit_m_s.value; sq_va[q] += pr.v_a_crit_m_s.value * pr.v_a_crit_m_s.value;
      sum_vb[q] += pr.v_b_crit_m_s.value; sq_vb[q] += pr.v_b_crit_m_s.value * pr.v_b_crit_m_s.value;
      sum_d[q] += pr.d_coll_m.value; sq_d[q] += pr.d_coll_m.value * pr.d_coll_m.value;
    }
    report_progress(ctx.progress, (s + 1.0) / seeds, "V-EXT-001 seeds");
  }

  // 2. Table per pair: truth, mean estimate, its standard error, coverage.
  Table tab;
  tab.stamp_provenance("cohbench verify --filter V-EXT-001 (" + std::string(depth_name(ctx.depth)) + ")");
  tab.set_meta("seeds", std::to_string(seeds));
  tab.set_meta("replicates", std::to_string(kReplicates));
  tab.set_meta("bootstrap_resamples", std::to_string(p.bootstrap_resamples));
  for (const char* c : {"pair", "i", "j", "v_a_true", "v_a_mean", "v_a_cover", "v_b_true", "v_b_mean", "v_b_cover",
                        "d_true", "d_mean", "d_cover", "collisions_per_ensemble"})
    tab.add_column(c, "");
  const double pred = predicted_coverage(p.confidence_level, kReplicates);
  const double ns = seeds;
  double cov_va = 0, cov_vb = 0, cov_d = 0;
  for (int i = 1, q = 0; i <= kSizes; ++i)
    for (int j = i; j <= kSizes; ++j, ++q) {
      tab.add_row({static_cast<double>(q), static_cast<double>(i), static_cast<double>(j), t.v_a_crit_m_s[q],
                   sum_va[q] / ns, hits_va[q] / ns, t.v_b_crit_m_s[q], sum_vb[q] / ns, hits_vb[q] / ns, t.d_coll_m[q],
                   sum_d[q] / ns, hits_d[q] / ns, first.pairs[q].collisions});
      cov_va += hits_va[q]; cov_vb += hits_vb[q]; cov_d += hits_d[q];
      // Mean over seeds within 4 standard errors of the truth: the estimator is consistent (its
      // small-sample bias is O(1/N) and far below the seed-to-seed noise here).
      auto se = [&](double sum, double sq) { return std::sqrt(std::max(0.0, sq / ns - (sum / ns) * (sum / ns)) / ns); };
      const std::string pr = std::to_string(i) + "-" + std::to_string(j);
      res.add(check_abs("mean v_a,crit " + pr + " [m/s]", sum_va[q] / ns, t.v_a_crit_m_s[q], 4 * se(sum_va[q], sq_va[q]),
                        "4 standard errors of the mean over seeds"));
      res.add(check_abs("mean v_b,crit " + pr + " [m/s]", sum_vb[q] / ns, t.v_b_crit_m_s[q], 4 * se(sum_vb[q], sq_vb[q]),
                        "4 standard errors of the mean over seeds"));
      res.add(check_abs("mean d_ij " + pr + " [m]", sum_d[q] / ns, t.d_coll_m[q], 4 * se(sum_d[q], sq_d[q]),
                        "4 standard errors of the mean over seeds"));
    }
  const double trials = ns * P;
  const double tol = 3.0 * std::sqrt(pred * (1 - pred) / trials);
  const std::string why = "predicted percentile-bootstrap coverage for R=10 (t_9 at z*sqrt(0.9)), 3 binomial sd";
  res.add(check_abs("coverage of v_a,crit CIs", cov_va / trials, pred, tol, why));
  res.add(check_abs("coverage of v_b,crit CIs", cov_vb / trials, pred, tol, why));
  res.add(check_abs("coverage of d_ij CIs", cov_d / trials, pred, tol, why));
  res.add(check_true("no censored cell in the designed truth", censored == 0,
                     "every pair has agglomerations, breakages and rebounds by design"));
  res.notes.push_back("nominal level " + std::to_string(p.confidence_level) + ", predicted coverage " +
                      std::to_string(pred) + " (percentile bootstrap over 10 replicates under-covers)");
  tab.write(ctx.out_dir / "V-EXT-001.csv");
  res.csv_files.push_back(ctx.out_dir / "V-EXT-001.csv");
  return res;
}
