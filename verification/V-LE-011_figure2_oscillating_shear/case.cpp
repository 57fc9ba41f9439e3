// V-LE-011 — Figure 2 of the paper: shear rate gamma_dot(t) and granular temperature T(t) of the
// cohesive oscillating shear flow (steps between 75 and 200 1/s), and T following the rate.
//
// Run: cohbench verify --filter V-LE-011            (default: 200 particles, 1 oscillation of 2 x 50 ms)
//      cohbench verify --filter V-LE-011 --full     (the paper: 471 particles, 5 oscillations of 2 x 1 s; hours)
// Expected: gamma_dot(t) follows the protocol; at every depth, theta about the measured profile
// averaged over the second half of the 200 1/s interval of the last oscillation exceeds that of the
// 75 1/s interval by a depth's floor: 1.3 at --quick (2 x 10 ms, measured 1.57-1.95 over seeds
// 0-3), 3 at default (2 x 50 ms, measured 3.9-4.3 over seeds 0-2), 5 at --full (2 x 1 s; steady
// simple shear gives theta ~ gamma_dot^2, ratio 7.1).
#include <cmath>
#include <string>

#include "core/table.h"
#include "dem/shear_run.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
// theta ~ gamma_dot^2 in steady shear gives (200/75)^2 = 7.1. Intervals only a few relaxation
// times long stop short of it: the floor of each depth sits below its measured spread over seeds
// and well above 1, the ratio of a temperature that does not follow the rate.
double min_theta_ratio(Depth d) {
  switch (d) {
    case Depth::Quick: return 1.3;    // 2 x 10 ms, 64 particles: measured 1.66 (seed 0), 1.57-1.95 (seeds 1-3)
    case Depth::Default: return 3.0;  // 2 x 50 ms, 200 particles: measured 3.93 (seed 0), 4.29, 4.33 (seeds 1, 2)
    case Depth::Full: break;
  }
  return 5.0;  // 2 x 1 s, 471 particles: hundreds of relaxation times; 7.1 expected, not measured here
}

/// Mean of column `col` over rows with t in [t0, t1).
double window_mean(const Table& t, const std::string& col, double t0, double t1) {
  const auto ts = t.numeric_column("t_s");
  const auto v = t.numeric_column(col);
  double s = 0;
  int n = 0;
  for (std::size_t k = 0; k < ts.size(); ++k)
    if (ts[k] >= t0 && ts[k] < t1) {
      s += v[k];
      ++n;
    }
  return n > 0 ? s / n : NAN;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_LE_011, "V-LE-011", "Figure 2: gamma_dot(t) and T(t) of oscillating shear") {
  CaseResult r;
  // 1. Scene: the paper's at --full, reduced otherwise.
  scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
  double step_s = 1.0;
  if (ctx.depth == Depth::Quick) {
    sc.set("dem.particles", std::int64_t{64});
    step_s = 0.01;
    sc.set("shear.oscillations", std::int64_t{1});
  } else if (ctx.depth == Depth::Default) {
    sc.set("dem.particles", std::int64_t{200});
    step_s = 0.05;
    sc.set("shear.oscillations", std::int64_t{1});
  }
  sc.set("shear.durations", std::vector<double>{step_s, step_s});
  sc.set("shear.output_interval", step_s / 200.0);
  sc.set("shear.checkpoint_interval", step_s);
  sc.validate();
  // 2. Run one replicate.
  dem::ShearRunOptions o;
  o.seed = ctx.seed;
  o.threads = ctx.threads;
  o.out_dir = ctx.out_dir / "run";
  const auto res = dem::run_shear(sc, o, ctx.progress);
  // 3. Figure data and the check on the last oscillation.
  const Table ts = Table::read(o.out_dir / "timeseries.csv");
  Table fig;
  fig.add_column("t_s", "s");
  fig.add_column("shear_rate_1_s", "1/s");
  fig.add_column("theta_m2_s2", "m^2/s^2");
  fig.add_column("T_J", "J");
  const auto t = ts.numeric_column("t_s"), g = ts.numeric_column("shear_rate_1_s"),
             th = ts.numeric_column("theta_m2_s2"), T = ts.numeric_column("T_J");
  for (std::size_t k = 0; k < t.size(); ++k) fig.add_row({t[k], g[k], th[k], T[k]});
  fig.stamp_provenance("cohbench verify --filter V-LE-011 --" + std::string(depth_name(ctx.depth)));
  fig.set_meta("particles", std::to_string(res.summary.at("particles").get<int>()));
  fig.write(ctx.out_dir / "V-LE-011.csv");
  r.csv_files.push_back(ctx.out_dir / "V-LE-011.csv");
  const double t_end = res.summary.at("simulated_time_s").get<double>();
  const double lo_start = t_end - 2 * step_s, hi_start = t_end - step_s;  // last oscillation: 75 then 200
  // The protocol is followed exactly (panel a).
  bool protocol_ok = true;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double phase = std::fmod(t[k], 2 * step_s);
    const double want = phase < step_s ? 75.0 : 200.0;
    // rows exactly on a step boundary may carry either rate (sample after the step)
    if (std::abs(phase) > 1e-9 && std::abs(phase - step_s) > 1e-9) protocol_ok = protocol_ok && g[k] == want;
  }
  r.add(check_true("shear rate column follows the 75/200 1/s protocol", protocol_ok, "panel (a), exact"));
  bool finite = !th.empty();
  for (double x : th) finite = finite && std::isfinite(x) && x >= 0;
  r.add(check_true("theta(t) finite and non-negative", finite, "panel (b)"));
  // theta about the measured (least-squares) profile: the imposed-profile theta jumps by
  // (delta gamma_dot L)^2/36 at each step, before the flow has followed the new rate.
  const double th_lo = window_mean(ts, "theta_fit_m2_s2", lo_start + 0.5 * step_s, hi_start);
  const double th_hi = window_mean(ts, "theta_fit_m2_s2", hi_start + 0.5 * step_s, t_end + 1e-12);
  const double b_hi = window_mean(ts, "fitted_shear_rate_1_s", hi_start + 0.5 * step_s, t_end + 1e-12);
  r.add(check_ge("theta_fit(200/s) / theta_fit(75/s), second halves of the last oscillation", th_hi / th_lo,
                 min_theta_ratio(ctx.depth),
                 "theta ~ gamma_dot^2 (7.1 steady); floor of this depth below its measured seed spread, above 1"));
  r.notes.push_back("theta_fit(75/s) = " + std::to_string(th_lo) + " m^2/s^2, theta_fit(200/s) = " +
                    std::to_string(th_hi) + " m^2/s^2, measured shear rate in the 200/s half = " +
                    std::to_string(b_hi) + " 1/s, summary theta (imposed profile) = " +
                    res.summary.at("granular_temperature_m2_s2").at("mean").dump() + " +- " +
                    res.summary.at("granular_temperature_m2_s2").at("stderr").dump() +
                    ", particle-steps/s = " + res.summary.at("particle_steps_per_second").dump());
  return r;
}
