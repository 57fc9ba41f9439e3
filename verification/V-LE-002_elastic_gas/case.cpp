// V-LE-002 — elastic gas (e = 1, no cohesion, no shear): total energy is conserved, and the
// measured collision rate inverted through Eq. (17) (square root restored, like pair counted once,
// Carnahan-Starling g0) returns the true particle diameter within its statistical error.
//
// Run: cohbench verify --filter V-LE-002
#include <algorithm>
#include <cmath>

#include "core/table.h"
#include "dem/gas_runs.h"
#include "kinetic/collision_frequency.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kSigmas = 3.0;             // statistical acceptance (Poisson error of the count)
constexpr double kSoftnessAllowance = 0.003;  // soft-sphere effective-diameter shift (README)
constexpr double kCap = 0.02;  // fixed cap on |d/d_true - 1|: 4 % in omega ~ d^2 (README)
}  // namespace

COHBENCH_VERIFICATION_CASE(V_LE_002, "V-LE-002", "elastic gas: energy conservation; Eq. 17 inversion returns d") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  dem::GasRunSpec spec;
  spec.particles = 471;  // quick as well: ~13,000 collisions in 20 ms keep 3 sigma inside the cap
  spec.restitution = 1.0;
  spec.theta0_m2_s2 = 1e-2;
  spec.duration_s = quick ? 0.02 : (ctx.depth == Depth::Full ? 0.2 : 0.04);
  spec.samples = 200;
  spec.seed = ctx.seed;
  spec.threads = ctx.threads;
  const auto run = dem::run_gas(spec, ctx.progress);
  // theta is constant in an elastic gas up to the elastic energy held in contacts; use the time
  // average of theta in sigma^2 = 2 theta (dof = 3 each, Eq. 17).
  const double sigma2 = kinetic::relative_velocity_variance(run.mean_theta_m2_s2, 3, run.mean_theta_m2_s2, 3);
  const double d_meas = kinetic::collision_diameter_from_omega_cs(run.collision_rate_m3_s, run.number_density_m3, sigma2);
  const double rel_stat = 0.5 / std::sqrt(run.collisions_total);  // d ~ omega^{1/2} (g0 varies slowly)
  const double tol = kSigmas * rel_stat + kSoftnessAllowance;
  r.add(check_le("statistical tolerance on d inside its cap (else inconclusive)", tol, kCap,
                 "3 sigma Poisson + 0.3% soft-sphere shift must resolve a 2% bias in d"));
  r.add(check_rel("collision diameter from Eq. 17 [m] (" + std::to_string(static_cast<long long>(run.collisions_total)) +
                      " collisions)",
                  d_meas, spec.diameter_m, std::min(tol, kCap), 0.0,
                  "3 sigma Poisson error of the count + 0.3% soft-sphere diameter shift"));
  r.add(check_le("max |E(t) - E(0)| / E(0)", run.max_energy_deviation_rel, quick ? 2e-3 : 5e-3,
                 "semi-implicit Euler at t_c/50: bounded error per contact, no secular drift (README)"));
  Table t;
  t.add_column("t_s", "s");
  t.add_column("theta_m2_s2", "m^2/s^2");
  t.add_column("energy_rel", "-");
  t.add_column("collisions", "-");
  for (std::size_t k = 0; k < run.t_s.size(); ++k)
    t.add_row({run.t_s[k], run.theta_m2_s2[k], run.energy_J[k] / run.energy_J[0], run.collisions[k]});
  t.set_meta("d_measured_m", std::to_string(d_meas));
  t.set_meta("collision_rate_m3_s", std::to_string(run.collision_rate_m3_s));
  t.stamp_provenance("cohbench verify --filter V-LE-002");
  const auto path = ctx.out_dir / "V-LE-002.csv";
  t.write(path);
  r.csv_files.push_back(path);
  r.notes.push_back("N = " + std::to_string(spec.particles) + ", dt = " + std::to_string(run.dt_s) +
                    " s, d_measured/d = " + std::to_string(d_meas / spec.diameter_m) + " +- " +
                    std::to_string(rel_stat) + " (1 sigma)");
  return r;
}
