// V-LE-004 — non-cohesive steady simple shear under Lees-Edwards boundaries at 75 and 200 1/s:
// the steady granular temperature against the kinetic theory of Lun et al. (1984),
// theta = f2 d^2 gamma_dot^2 / f5, as a ratio (e the engine's measured restitution). The ratio is
// the mean over independent replicas (seeds derive_seed(seed, k)); its standard error is the
// replica scatter / sqrt(R), which the block error of one run understated (README).
//
// Run: cohbench verify --filter V-LE-004
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/rng.h"
#include "core/table.h"
#include "core/validate.h"
#include "dem/gas_runs.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
// README "Tolerance and its cap": Lun et al. (1984) is first-order Chapman-Enskog about a
// Maxwellian; in simple shear at e = 0.97, eps = 0.1 its temperature is good to about 5 % ...
constexpr double kTheoryAllowance = 0.05;
constexpr double kSigmas = 3.0;  // ... + 3 standard errors of the replica mean ...
constexpr double kCap = 0.10;    // ... inside a fixed cap of 10 % on theta_DEM / theta_Lun
}

COHBENCH_VERIFICATION_CASE(V_LE_004, "V-LE-004", "steady simple shear: T vs Lun et al. (1984) (200 1/s at --quick; 75 and 200 1/s)") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  Table t;
  t.add_column("shear_rate_1_s", "1/s");
  t.add_column("theta_dem_m2_s2", "m^2/s^2");
  t.add_column("theta_stderr_m2_s2", "m^2/s^2");
  t.add_column("theta_lun_m2_s2", "m^2/s^2");
  t.add_column("ratio", "-");
  t.add_column("replicas", "-");
  t.add_column("ratio_stderr", "-");
  // Replicas: enough that 3 standard errors of the mean fit inside the cap beside the theory
  // allowance (one replica's ratio scatters ~5 %): 8 (quick), 12 (default), 3 (full: 20
  // relaxation times of N = 471 each).
  const int replicas = quick ? 8 : (ctx.depth == Depth::Full ? 3 : 12);
  std::vector<double> rates = quick ? std::vector<double>{200.0} : std::vector<double>{75.0, 200.0};
  for (double rate : rates) {
    dem::GasRunSpec spec;
    spec.particles = ctx.depth == Depth::Full ? 471 : 200;
    spec.restitution = 0.97;
    spec.shear_rate_1_s = rate;
    spec.steps_per_contact_time = quick ? 20.0 : 50.0;
    spec.threads = ctx.threads;
    const double e_meas = dem::measured_restitution(spec, 0.1);
    const double th = dem::lun_simple_shear_theta(e_meas, spec.solids_fraction, spec.diameter_m, rate);
    // start at the predicted theta so that the warm-up only relaxes the distribution; the
    // relaxation time of theta is ~ 1/(A sqrt(theta)) (V-LE-003's A).
    const double tau = 1.0 / (dem::haff_cooling_constant(e_meas, spec.solids_fraction, spec.diameter_m) * std::sqrt(th));
    spec.theta0_m2_s2 = th;
    spec.warmup_s = (quick ? 2.0 : (ctx.depth == Depth::Full ? 3.0 : 1.0)) * tau;
    spec.duration_s = (quick ? 3.0 : (ctx.depth == Depth::Full ? 20.0 : 2.0)) * tau;
    spec.samples = 200;
    std::vector<double> thetas, block_err;
    for (int k = 0; k < replicas; ++k) {
      spec.seed = derive_seed(ctx.seed, static_cast<std::uint64_t>(k));
      const auto run = dem::run_gas(spec, ctx.progress);
      thetas.push_back(run.mean_theta_m2_s2);
      block_err.push_back(run.stderr_theta_m2_s2);
    }
    const double n = static_cast<double>(replicas);
    const double mean = std::accumulate(thetas.begin(), thetas.end(), 0.0) / n;
    double var = 0;
    for (double x : thetas) var += (x - mean) * (x - mean);
    const double se = std::sqrt(var / (n - 1) / n);  // replica scatter (R >= 3)
    const double ratio = mean / th;
    const double tol = kTheoryAllowance + kSigmas * se / th;
    const std::string at = std::to_string(static_cast<int>(rate)) + " 1/s";
    r.add(check_le("tolerance at " + at + " inside its 10% cap (else inconclusive)", tol, kCap,
                   "5% theory + 3 standard errors of the replica mean must resolve a 10% error in theta"));
    r.add(check_rel("theta_DEM / theta_Lun at " + at + " (mean of " + std::to_string(replicas) + ")", ratio, 1.0,
                    std::min(tol, kCap), 0.0,
                    "5% (Lun 1984 first-order Chapman-Enskog in simple shear, e = 0.97, eps = 0.1) + 3 SE " +
                        format_number(se / th)));
    t.add_row({rate, mean, se, th, ratio, n, se / th});
    std::string each;
    for (std::size_t k = 0; k < thetas.size(); ++k)
      each += (k ? ", " : "") + std::to_string(thetas[k] / th) + " (block +- " + std::to_string(block_err[k] / th) + ")";
    r.notes.push_back("rate " + std::to_string(rate) + ": theta " + std::to_string(mean) + " +- " + std::to_string(se) +
                      " (" + std::to_string(replicas) + " replicas), Lun " + std::to_string(th) + ", e_meas " +
                      std::to_string(e_meas) + ", tau " + std::to_string(tau) + " s; ratio per replica: " + each);
  }
  t.stamp_provenance("cohbench verify --filter V-LE-004");
  const auto path = ctx.out_dir / "V-LE-004.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
