// V-EXT-004 — bias of the paper's recipe (one time-averaged temperature over an oscillating shear
// flow, Sec. 2.1.3) against extraction per shear interval.
//
// The oscillating protocol alternates two shear rates, so the granular temperature alternates
// between θ_lo and θ_hi. The paper pools counts over all intervals and inverts Eqs. (17)-(19) with
// the time-averaged θ. Because ψ_a(v; σ²) is not linear in σ² and the collision count weights each
// interval by ω ∝ σ, the pooled inversion is biased; extraction per interval (maximum likelihood
// with each interval's own σ², extraction.averaging = per-interval) is not.
//
// Quantity: relative bias of v_a,crit, v_b,crit and d_11 versus θ_hi/θ_lo, analytic in the
//   infinite-sample limit (expected counts), and Monte Carlo at the paper's ratio (200/75)^2.
// Expected: bias exactly 0 at ratio 1; Monte Carlo pooled estimates equal the analytic biased
//   prediction and the per-interval estimates equal the truth, both within 4 standard errors.
//
// Run: cohbench verify --filter V-EXT-004 [--quick]
#include <cmath>

#include "core/rng.h"
#include "core/table.h"
#include "extraction/continuum_inputs.h"
#include "../references/synthetic_events.h"
#include "extraction/synthetic.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/success_factors.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::extraction;
using namespace cohbench::verify;

namespace {

constexpr double kThetaLo = 3e-4;      // θ at the low shear rate [m^2/s^2] (paper scale, 75 1/s)
constexpr double kPaperRatio = (200.0 / 75.0) * (200.0 / 75.0);  // θ ∝ γ̇² (Bagnold scaling), Sec. 2.1.1 rates
constexpr double kVa = 0.02, kVb = 0.08, kD = 64e-6;  // truth [m/s], [m/s], [m]
constexpr double kN = 6e11;                            // n_1 [1/m^3]

SyntheticTruth truth(double ratio) {
  SyntheticTruth t;
  t.sizes = 1;
  t.box_volume_m3 = 2e-12;
  for (int k = 0; k < 10; ++k) {  // 5 oscillations of (75, 200) 1/s, 1 s each
    SyntheticInterval iv;
    iv.sampled_time_s = 1.0;
    iv.shear_rate_s = k % 2 ? 200.0 : 75.0;
    iv.theta_m2_s2 = {k % 2 ? kThetaLo * ratio : kThetaLo};
    iv.number_density_m3 = {kN};
    t.intervals.push_back(iv);
  }
  t.v_a_crit_m_s = {kVa};
  t.v_b_crit_m_s = {kVb};
  t.d_coll_m = {kD};
  t.g0 = {1.0};
  return t;
}

struct Bias {
  double v_a, v_b, d;  // estimate / truth - 1
};

/// Infinite-sample pooled (paper) estimate: expected counts pooled, time-averaged θ.
/// [Kellogg2023, Sec. 2.1.3, Eqs. (17)-(19)]
Bias pooled_bias_analytic(double ratio) {
  const double s2lo = 2 * kThetaLo, s2hi = 2 * kThetaLo * ratio;  // σ² = 3θ/3 + 3θ/3 for singlets
  // the truth side from Eqs. 17-19 written out (verification/references/synthetic_events.h); the
  // inversions below are the extraction's own
  const double wlo = reference::paper_omega(kN, kN, kD, 1.0, s2lo, true);
  const double whi = reference::paper_omega(kN, kN, kD, 1.0, s2hi, true);
  const double psi_a = (wlo * reference::paper_psi_a(kVa, s2lo) + whi * reference::paper_psi_a(kVa, s2hi)) / (wlo + whi);
  const double psi_b = (wlo * reference::paper_psi_b(kVb, s2lo) + whi * reference::paper_psi_b(kVb, s2hi)) / (wlo + whi);
  const double s2 = 0.5 * (s2lo + s2hi);  // time average of θ (equal interval lengths)
  const double omega = 0.5 * (wlo + whi);
  return {kinetic::v_crit_from_psi_agglomeration(psi_a, s2) / kVa - 1,
          kinetic::v_crit_from_psi_breakage(psi_b, s2) / kVb - 1,
          kinetic::collision_diameter_from_omega(omega, kN, kN, 1.0, s2, true) / kD - 1};
}

}  // namespace

COHBENCH_VERIFICATION_CASE(V_EXT_004, "V-EXT-004", "extraction: bias of one time-averaged T vs per-interval") {
  CaseResult res;
  // 1. Analytic bias of the paper's recipe versus the temperature ratio.
  Table tab;
  tab.stamp_provenance("cohbench verify --filter V-EXT-004");
  tab.set_meta("truth", "v_a = 0.02 m/s, v_b = 0.08 m/s, d = 64 um, theta_lo = 3e-4 m^2/s^2, equal interval lengths");
  tab.add_column("theta_ratio", "-");
  tab.add_column("bias_v_a", "-");
  tab.add_column("bias_v_b", "-");
  tab.add_column("bias_d", "-");
  for (double r : {1.0, 1.25, 1.5, 2.0, 3.0, 4.0, 5.0, kPaperRatio, 10.0, 16.0, 25.0}) {
    const Bias b = pooled_bias_analytic(r);
    tab.add_row({r, b.v_a, b.v_b, b.d});
  }
  tab.write(ctx.out_dir / "V-EXT-004.csv");
  res.csv_files.push_back(ctx.out_dir / "V-EXT-004.csv");
  const Bias one = pooled_bias_analytic(1.0);
  res.add(check_abs("pooled bias of v_a at theta ratio 1", one.v_a, 0.0, 1e-12, "constant T: the recipe is exact"));
  res.add(check_abs("pooled bias of d at theta ratio 1", one.d, 0.0, 1e-12, "constant T: the recipe is exact"));
  const Bias paper = pooled_bias_analytic(kPaperRatio);

  // 2. Monte Carlo at the paper's ratio: pooled vs per-interval, many seeds of 10 replicates.
  const int seeds = ctx.depth == Depth::Quick ? 30 : ctx.depth == Depth::Default ? 200 : 1000;
  const SyntheticTruth t = truth(kPaperRatio);
  ExtractionParams pooled;
  pooled.g0 = G0Model::Ideal;
  pooled.bootstrap_resamples = 0;  // point estimates only
  ExtractionParams per = pooled;
  per.averaging = Averaging::PerInterval;
  double s[2][3] = {}, q[2][3] = {};
  for (int k = 0; k < seeds; ++k) {
    std::vector<ReplicateStats> reps;
    for (int r = 0; r < 10; ++r) {
      Rng rng = make_rng(ctx.seed + 104729u * static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(r));
      reps.push_back(reference::independent_synthetic_replicate(t, rng, r, ctx.seed + k));
    }
    int m = 0;
    for (const ExtractionParams* p : {&pooled, &per}) {
      // Keep the result alive: a reference into the temporary's vector dangles after this
      // statement (heap-use-after-free, found by ASan in ./run-tests' sanitizer stage).
      const auto inputs = extract_continuum_inputs(reps, *p);
      const auto& pr = inputs.pairs[0];
      const double v[3] = {pr.v_a_crit_m_s.value / kVa - 1, pr.v_b_crit_m_s.value / kVb - 1, pr.d_coll_m.value / kD - 1};
      for (int c = 0; c < 3; ++c) { s[m][c] += v[c]; q[m][c] += v[c] * v[c]; }
      ++m;
    }
    report_progress(ctx.progress, (k + 1.0) / seeds, "V-EXT-004 seeds");
  }
  const double ns = seeds;
  auto mean = [&](int m, int c) { return s[m][c] / ns; };
  auto se = [&](int m, int c) { return std::sqrt(std::max(0.0, q[m][c] / ns - mean(m, c) * mean(m, c)) / ns); };
  const char* names[3] = {"v_a,crit", "v_b,crit", "d_11"};
  const double expect[3] = {paper.v_a, paper.v_b, paper.d};
  for (int c = 0; c < 3; ++c) {
    res.add(check_abs(std::string("pooled (paper) MC bias of ") + names[c] + " = analytic", mean(0, c), expect[c],
                      4 * se(0, c) + 1e-3, "4 standard errors over seeds + 1e-3 finite-count bias allowance"));
    res.add(check_abs(std::string("per-interval MC bias of ") + names[c] + " = 0", mean(1, c), 0.0, 4 * se(1, c) + 1e-3,
                      "4 standard errors over seeds + 1e-3 finite-count bias allowance"));
  }
  res.notes.push_back("paper's ratio theta_hi/theta_lo = (200/75)^2 = " + std::to_string(kPaperRatio) +
                      ": analytic pooled bias v_a " + std::to_string(100 * paper.v_a) + " %, v_b " +
                      std::to_string(100 * paper.v_b) + " %, d " + std::to_string(100 * paper.d) + " %");
  return res;
}
