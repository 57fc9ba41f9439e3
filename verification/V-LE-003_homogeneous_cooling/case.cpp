// V-LE-003 — homogeneous cooling (no shear, no cohesion, e < 1): theta(t) follows Haff's law
// theta0 / (1 + A sqrt(theta0) t / 2)^2 with the kinetic-theory cooling constant
// A = (8/sqrt(pi)) (1 - e^2) eps_s g0 / d (Lun et al. 1984 dissipation, Carnahan-Starling g0),
// e the restitution the engine actually produces (measured head-on).
//
// Run: cohbench verify --filter V-LE-003
#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "core/table.h"
#include "core/validate.h"
#include "dem/gas_runs.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
// README "Tolerance and its cap": the kinetic theory's own accuracy at eps = 0.1, e = 0.9 (CS g0
// to 0.1 %, first Sonine correction to the cooling rate -0.3 %, the engine's collision rate
// within 1 % of Enskog: V-EXT-002), and the precollisional velocity correlations that Enskog's
// molecular chaos omits (a slower cooling by a few per cent at this density; measured here
// 3.3 +- 0.6 % over 8 replicas) ...
constexpr double kTheoryAllowance = 0.03;
constexpr double kSigmas = 3.0;  // ... + 3 standard errors of the replica mean ...
constexpr double kCap = 0.05;    // ... inside a fixed cap of 5 % on the rate and on theta(t_end)
}

COHBENCH_VERIFICATION_CASE(V_LE_003, "V-LE-003", "homogeneous cooling: Haff's law with the kinetic-theory rate") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  dem::GasRunSpec spec;
  spec.particles = ctx.depth == Depth::Full ? 2000 : 471;
  // independent seeds, slopes averaged; enough of them that 3 standard errors of the mean fit
  // inside the cap with the theory allowance (the slope of one N = 471 run scatters ~2.5 %)
  const int replicas = quick ? 8 : 16;
  spec.restitution = 0.9;
  spec.theta0_m2_s2 = 1e-2;
  spec.seed = ctx.seed;
  spec.threads = ctx.threads;
  const double e_meas = dem::measured_restitution(spec, 0.1);
  const double a = dem::haff_cooling_constant(e_meas, spec.solids_fraction, spec.diameter_m);
  // run until theta has dropped by ~ 4 (A sqrt(theta0) t / 2 = 1), after one collision time of
  // warm-up to let the velocity distribution relax from the initial Gaussian.
  const double t_end = 2.0 / (a * std::sqrt(spec.theta0_m2_s2));
  spec.warmup_s = 0.05 * t_end;
  spec.duration_s = t_end;
  spec.samples = 100;
  // Least-squares slope of theta^{-1/2} against t: Haff's law predicts A/2 exactly.
  auto slope_of = [](const dem::GasRunResult& run) {
    const std::size_t n = run.t_s.size();
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double y = 1.0 / std::sqrt(run.theta_m2_s2[k]);
      st += run.t_s[k];
      sy += y;
      stt += run.t_s[k] * run.t_s[k];
      sty += run.t_s[k] * y;
    }
    return (n * sty - st * sy) / (n * stt - st * st);
  };
  std::vector<double> slopes, ends;  // per replica: slope / (A/2), theta(t_end) / Haff
  dem::GasRunResult run;
  for (int k = 0; k < replicas; ++k) {
    spec.seed = ctx.seed + static_cast<std::uint64_t>(k);
    run = dem::run_gas(spec, ctx.progress);
    slopes.push_back(slope_of(run) / (0.5 * a));
    const double pred = run.theta0_sampled_m2_s2 /
                        std::pow(1.0 + 0.5 * a * std::sqrt(run.theta0_sampled_m2_s2) * run.t_s.back(), 2);
    ends.push_back(run.theta_m2_s2.back() / pred);
    r.notes.push_back("replica " + std::to_string(k) + ": slope ratio " + std::to_string(slopes.back()) +
                      ", theta(t_end) ratio " + std::to_string(ends.back()));
  }
  // mean and standard error of the mean over the replicas
  auto mean_se = [](const std::vector<double>& v) {
    const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double ss = 0;
    for (double x : v) ss += (x - m) * (x - m);
    return std::pair<double, double>{m, std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()))};
  };
  const auto [slope, slope_se] = mean_se(slopes);
  const auto [end_ratio, end_se] = mean_se(ends);
  const double tol_slope = kTheoryAllowance + kSigmas * slope_se, tol_end = kTheoryAllowance + kSigmas * end_se;
  const std::size_t n = run.t_s.size();
  r.add(check_le("tolerance on the rate inside its 5% cap (else inconclusive)", tol_slope, kCap,
                 "3% theory + 3 standard errors of the replica mean must resolve a 5% error in the cooling rate"));
  r.add(check_le("tolerance on theta(t_end) inside its 5% cap (else inconclusive)", tol_end, kCap,
                 "as for the rate: at A sqrt(theta0) t/2 = 1, theta(t_end) errs by as much as the rate"));
  r.add(check_rel("d theta^{-1/2}/dt / (A/2) (Haff, Lun 1984 rate), mean of " + std::to_string(replicas) + " replicas",
                  slope, 1.0, std::min(tol_slope, kCap), 0.0,
                  "3% (Enskog at eps_s = 0.1, e = 0.9, Sonine -0.3%, velocity correlations) + 3 SE " + format_number(slope_se)));
  r.add(check_rel("theta(t_end) / Haff prediction (replica mean)", end_ratio, 1.0, std::min(tol_end, kCap), 0.0,
                  "3% theory + 3 SE " + format_number(end_se) + " (its error equals the rate's at t_end)"));
  Table t;
  t.add_column("t_s", "s");
  t.add_column("theta_m2_s2", "m^2/s^2");
  t.add_column("haff_m2_s2", "m^2/s^2");
  for (std::size_t k = 0; k < n; ++k)
    t.add_row({run.t_s[k], run.theta_m2_s2[k],
               run.theta0_sampled_m2_s2 / std::pow(1.0 + 0.5 * a * std::sqrt(run.theta0_sampled_m2_s2) * run.t_s[k], 2)});
  t.set_meta("restitution_measured", std::to_string(e_meas));
  t.stamp_provenance("cohbench verify --filter V-LE-003");
  const auto path = ctx.out_dir / "V-LE-003.csv";
  t.write(path);
  r.csv_files.push_back(path);
  r.notes.push_back("measured head-on restitution " + std::to_string(e_meas) + " (nominal 0.9); slope ratio " +
                    std::to_string(slope) + " +- " + std::to_string(slope_se) + " (SE of " + std::to_string(replicas) + ")");
  return r;
}
