// V-LE-004 — non-cohesive steady simple shear under Lees-Edwards boundaries at 75 and 200 1/s:
// the steady granular temperature against the kinetic theory of Lun et al. (1984),
// theta = f2 d^2 gamma_dot^2 / f5, as a ratio (e the engine's measured restitution).
//
// Run: cohbench verify --filter V-LE-004
#include <cmath>

#include "core/table.h"
#include "dem/gas_runs.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kRelTol = 0.15;  // Lun 1984 (Navier-Stokes order, Maxwellian) in simple shear (README)
}

COHBENCH_VERIFICATION_CASE(V_LE_004, "V-LE-004", "steady simple shear: T vs Lun et al. (1984) at 75 and 200 1/s") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  Table t;
  t.add_column("shear_rate_1_s", "1/s");
  t.add_column("theta_dem_m2_s2", "m^2/s^2");
  t.add_column("theta_stderr_m2_s2", "m^2/s^2");
  t.add_column("theta_lun_m2_s2", "m^2/s^2");
  t.add_column("ratio", "-");
  std::vector<double> rates = quick ? std::vector<double>{200.0} : std::vector<double>{75.0, 200.0};
  for (double rate : rates) {
    dem::GasRunSpec spec;
    spec.particles = ctx.depth == Depth::Full ? 471 : 200;
    spec.restitution = 0.97;
    spec.shear_rate_1_s = rate;
    spec.steps_per_contact_time = quick ? 20.0 : 50.0;
    spec.seed = ctx.seed;
    spec.threads = ctx.threads;
    const double e_meas = dem::measured_restitution(spec, 0.1);
    const double th = dem::lun_simple_shear_theta(e_meas, spec.solids_fraction, spec.diameter_m, rate);
    // start at the predicted theta so that the warm-up only relaxes the distribution; the
    // relaxation time of theta is ~ 1/(A sqrt(theta)) (V-LE-003's A).
    const double tau = 1.0 / (dem::haff_cooling_constant(e_meas, spec.solids_fraction, spec.diameter_m) * std::sqrt(th));
    spec.theta0_m2_s2 = th;
    spec.warmup_s = (quick ? 1.0 : (ctx.depth == Depth::Full ? 3.0 : 1.0)) * tau;
    spec.duration_s = (quick ? 1.5 : (ctx.depth == Depth::Full ? 20.0 : 2.0)) * tau;
    spec.samples = 200;
    const auto run = dem::run_gas(spec, ctx.progress);
    const double ratio = run.mean_theta_m2_s2 / th;
    r.add(check_rel("theta_DEM / theta_Lun at " + std::to_string(static_cast<int>(rate)) + " 1/s", ratio, 1.0, kRelTol,
                    0.0, "Lun 1984 first-order Chapman-Enskog in simple shear, e = 0.97, eps = 0.1"));
    t.add_row({rate, run.mean_theta_m2_s2, run.stderr_theta_m2_s2, th, ratio});
    r.notes.push_back("rate " + std::to_string(rate) + ": theta " + std::to_string(run.mean_theta_m2_s2) + " +- " +
                      std::to_string(run.stderr_theta_m2_s2) + ", Lun " + std::to_string(th) + ", e_meas " +
                      std::to_string(e_meas) + ", tau " + std::to_string(tau) + " s");
  }
  t.stamp_provenance("cohbench verify --filter V-LE-004");
  const auto path = ctx.out_dir / "V-LE-004.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
