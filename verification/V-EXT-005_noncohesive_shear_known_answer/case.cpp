// V-EXT-005 — the paper's pipeline on its simplest known answer: `cohbench shear` replicates of
// the oscillating-shear scene with cohesion OFF, read back from their stats.json and extracted as
// `cohbench extract` does (never a side path). Without cohesion nothing can stick, every onset
// between two distinct bodies is a collision, and inverting Eq. (17) with the measured θ must give
// the particle diameter: d_11 = d_1. The cohesive paper scene is run as well and must count every
// onset between distinct bodies as one collision with one outcome.
//
// Run: cohbench verify --filter V-EXT-005 [--quick]
#include <algorithm>
#include <cmath>
#include <string>

#include "core/table.h"
#include "core/validate.h"
#include "dem/shear_run.h"
#include "extraction/continuum_inputs.h"
#include "extraction/replicate_stats.h"
#include "kinetic/radial_distribution.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kSigmas = 3.0;                // statistical acceptance
constexpr double kSoftnessAllowance = 0.003;   // soft-sphere effective-diameter shift (V-LE-002 README)
constexpr double kCountedFraction = 0.97;      // >= 97 % of the onsets counted as collisions
constexpr double kAim = 0.03;                  // d_11 within 3 % of d_1 (the original aim)
constexpr double kCap = 0.02;                  // fixed cap on the d_11 tolerance: 4 % in omega ~ d^2 (README)

struct Depthed {
  int replicates;
  double seconds_per_step;  // each of the two protocol steps (75 and 200 1/s)
  int oscillations;
  int particles;            // at the scene's eps_s (the box shrinks with N)
};
Depthed depth_of(Depth d) {
  if (d == Depth::Quick) return {2, 0.06, 1, 200};
  if (d == Depth::Default) return {2, 0.25, 2, 471};  // the depth the measured d_11 bias was first reproduced at
  return {10, 1.0, 5, 471};                           // the paper's ensemble
}

scene::Scene make_scene(bool cohesion, const Depthed& dd) {
  scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
  sc.set("cohesion.enabled", cohesion, "V-EXT-005");
  sc.set("shear.durations", std::vector<double>{dd.seconds_per_step, dd.seconds_per_step}, "V-EXT-005");
  sc.set("shear.oscillations", static_cast<std::int64_t>(dd.oscillations), "V-EXT-005");
  sc.set("shear.checkpoint_interval", 10.0, "V-EXT-005");
  sc.set("dem.particles", static_cast<std::int64_t>(dd.particles), "V-EXT-005");
  sc.validate();
  return sc;
}

struct RunAccount {
  double started = 0, counted = 0, contact_onsets = 0, bond_between = 0, overlapped = 0, next = 0;
  bool balanced = true;
};

std::vector<extraction::ReplicateStats> run_replicates(const scene::Scene& sc, const CaseContext& ctx,
                                                       const std::string& tag, int replicates, RunAccount& acc,
                                                       double progress0, double progress1) {
  std::vector<extraction::ReplicateStats> reps;
  for (int k = 0; k < replicates; ++k) {
    dem::ShearRunOptions opt;
    opt.seed = ctx.seed;
    opt.replicate = k;
    opt.threads = ctx.threads;
    opt.out_dir = ctx.out_dir / (tag + "_r" + std::to_string(k));
    const auto r = dem::run_shear(sc, opt, nullptr);
    const Json& a = r.stats.at("collision_accounting");
    acc.started += a.at("collisions_started").get<double>();
    acc.counted += a.at("collisions_in_table").get<double>() + a.at("collisions_above_S").get<double>();
    acc.contact_onsets += a.at("contact_onsets").get<double>();
    acc.bond_between += a.at("bond_onsets_between_bodies").get<double>();
    acc.overlapped += a.at("overlapped_collisions").get<double>();
    acc.next += a.at("decided_next_collision").get<double>();
    acc.balanced = acc.balanced && a.at("balanced").get<bool>();
    reps.push_back(extraction::read_replicate_stats(opt.out_dir));  // what `cohbench extract` reads
    report_progress(ctx.progress, progress0 + (progress1 - progress0) * (k + 1.0) / replicates, "V-EXT-005 " + tag);
  }
  return reps;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_EXT_005, "V-EXT-005",
                           "shear -> extract, cohesion off: d_11 = d_1, no agglomeration; every onset counted") {
  CaseResult res;
  const Depthed dd = depth_of(ctx.depth);
  // 1. Non-cohesive oscillating shear through the shear pipeline and the extraction.
  const scene::Scene off = make_scene(false, dd);
  RunAccount a_off;
  auto reps = run_replicates(off, ctx, "off", dd.replicates, a_off, 0.0, 0.6);
  // Eq. 17 holds cell by cell (each (replicate, interval) at its own theta): the per-interval
  // extraction inverts it so. The paper's pooled recipe inverts it once at the pooled theta, which
  // the oscillation between 75 and 200 1/s biases by a computable factor (Jensen: the mean of
  // sqrt(theta) is below sqrt of the mean), checked below as well.
  extraction::ExtractionParams p = extraction::extraction_params(off);
  p.bootstrap_resamples = ctx.depth == Depth::Quick ? 400 : 2000;
  p.seed = ctx.seed;
  extraction::ExtractionParams pc = p;
  pc.averaging = extraction::Averaging::PerInterval;
  const auto x = extraction::extract_continuum_inputs(reps, pc);
  const auto xp = extraction::extract_continuum_inputs(reps, p);
  const Table tab = extraction::to_table(x, "cohbench verify --filter V-EXT-005 (extraction.averaging=per-interval)");
  tab.write(ctx.out_dir / "continuum_inputs_cohesion_off.csv");
  res.csv_files.push_back(ctx.out_dir / "continuum_inputs_cohesion_off.csv");
  extraction::to_table(xp, "cohbench verify --filter V-EXT-005 (extraction.averaging=pooled)")
      .write(ctx.out_dir / "continuum_inputs_cohesion_off_pooled.csv");
  const auto& p11 = x.pairs[0];
  const double d1 = off.real("particle.diameter");
  const double d = p11.d_coll_m.value;
  // Statistical tolerance: the larger of the bootstrap half-width (over replicates) and the Poisson
  // error of the collision count (d ~ omega^{1/2}); plus the soft-sphere shift and the known shift
  // of the Lebowitz (Percus-Yevick) g0 against Carnahan-Starling at the scene's eps.
  const double half_ci = 0.5 * (p11.d_coll_m.hi - p11.d_coll_m.lo) / d / 1.96;
  const double poisson = 0.5 / std::sqrt(std::max(1.0, p11.collisions));
  const double eps = off.real("shear.solids_fraction");
  const double g_py = kinetic::lebowitz_g0({d1}, {eps}, 0, 0);
  const double g_shift = std::abs(std::sqrt(kinetic::carnahan_starling_g0(eps) / g_py) - 1.0);
  const double tol = kSigmas * std::max(half_ci, poisson) + kSoftnessAllowance + g_shift;
  res.add(check_le("statistical tolerance on d_11 inside its cap (else inconclusive)", tol, kCap,
                   "3 sigma + 0.3% soft-sphere + PY-vs-CS g0 shift must resolve a 2% bias in d_11"));
  res.add(check_rel("d_11 from shear -> extract (per-interval), cohesion off [m]", d, d1, std::min(tol, kCap), 0.0,
                    "3 sigma (max of bootstrap, Poisson) + 0.3 % soft-sphere shift + PY-vs-CS g0 shift " +
                        format_number(g_shift)));
  res.add(check_le("|d_11 / d_1 - 1| (the 3 % aim)", std::abs(d / d1 - 1.0), kAim, "aim: within 3 %"));
  // Pooled: d_pool^2 / d^2 = sum_k E_k n_k^2 sqrt(theta_k) / (sum_k E_k n_pool^2 sqrt(theta_pool)),
  // k over (replicate, interval) cells (g0 and sizes fixed: a non-cohesive gas at one eps).
  double sE = 0, sEn = 0, sEnt = 0, sEn2rt = 0;
  for (const auto& r : reps)
    for (const auto& iv : r.intervals) {
      const double n = iv.number_density_m3[0], th = iv.theta_by_size_m2_s2[0];
      if (!(n > 0) || !std::isfinite(th)) continue;
      sE += iv.exposure_m3_s;
      sEn += iv.exposure_m3_s * n;
      sEnt += iv.exposure_m3_s * n * th;
      sEn2rt += iv.exposure_m3_s * n * n * std::sqrt(th);
    }
  const double n_pool = sEn / sE, th_pool = sEnt / sEn;
  const double jensen = std::sqrt(sEn2rt / (sE * n_pool * n_pool * std::sqrt(th_pool)));
  const double dp = xp.pairs[0].d_coll_m.value;
  res.add(check_rel("pooled d_11 / per-interval d_11 = the Jensen factor of the oscillation", dp / d, jensen,
                    kSigmas * poisson + 1e-3, 0.0, "the pooled recipe's known bias (V-EXT-004), 3 sigma + 0.1 %"));
  double agglomerations = 0;
  for (const auto& pr : x.pairs) agglomerations += pr.agglomerations;
  res.add(check_true("no agglomeration counted without cohesion", agglomerations == 0,
                     "nothing can stick (" + format_number(agglomerations) + " counted)"));
  res.add(check_true("v_a,crit,1,1 reported as a bound (censored), not a value",
                     p11.v_a_crit_m_s.censor == extraction::Censor::UpperBound, "zero agglomerations"));
  res.add(check_true("collision accounting balances (cohesion off)", a_off.balanced,
                     "in table + above S + pending = started, every decided collision one outcome"));
  res.add(check_ge("counted collisions / collision onsets (cohesion off)", a_off.counted / a_off.started,
                   kCountedFraction, "every onset between distinct bodies is one collision"));
  res.add(check_ge("collision onsets / engine contact onsets (cohesion off)", a_off.started / a_off.contact_onsets,
                   kCountedFraction, "bond = contact without cohesion: the engine's raw count"));

  // 2. The cohesive paper scene: every onset between distinct bodies counted.
  const scene::Scene on = make_scene(true, dd);
  RunAccount a_on;
  run_replicates(on, ctx, "on", dd.replicates, a_on, 0.6, 1.0);
  res.add(check_true("collision accounting balances (cohesion on)", a_on.balanced, "as above"));
  res.add(check_ge("counted collisions / collision onsets (cohesion on)", a_on.counted / a_on.started,
                   kCountedFraction, "every onset between distinct bodies is one collision"));

  Table t;
  t.stamp_provenance("cohbench verify --filter V-EXT-005");
  for (const char* c : {"cohesion", "collision_onsets", "counted", "contact_onsets", "bond_onsets_between_bodies",
                        "overlapped", "decided_next_collision"})
    t.add_column(c, "-");
  t.add_row({0.0, a_off.started, a_off.counted, a_off.contact_onsets, a_off.bond_between, a_off.overlapped, a_off.next});
  t.add_row({1.0, a_on.started, a_on.counted, a_on.contact_onsets, a_on.bond_between, a_on.overlapped, a_on.next});
  t.set_meta("d_11_m", format_number(d) + " [" + format_number(p11.d_coll_m.lo) + ", " + format_number(p11.d_coll_m.hi) + "]");
  t.write(ctx.out_dir / "V-EXT-005.csv");
  res.csv_files.push_back(ctx.out_dir / "V-EXT-005.csv");
  res.notes.push_back("cohesion off, pooled (the paper's recipe): d_11/d_1 = " + format_number(dp / d1) +
                      ", Jensen factor of the oscillation " + format_number(jensen));
  res.notes.push_back("cohesion off, per-interval: d_11/d_1 = " + format_number(d / d1) + " [" + format_number(p11.d_coll_m.lo / d1) +
                      ", " + format_number(p11.d_coll_m.hi / d1) + "], 1-1 collisions " + format_number(p11.collisions) +
                      ", theta_1 = " + format_number(p11.theta_i_m2_s2) + " m^2/s^2, tolerance " + format_number(tol));
  res.notes.push_back("cohesion off: counted " + format_number(a_off.counted) + " of " + format_number(a_off.started) +
                      " collision onsets; onsets / engine contact onsets = " +
                      format_number(a_off.started / a_off.contact_onsets) + "; overlapped " +
                      format_number(a_off.overlapped / a_off.started));
  res.notes.push_back("cohesion on: counted " + format_number(a_on.counted) + " of " + format_number(a_on.started) +
                      " collision onsets; onsets / engine contact onsets = " +
                      format_number(a_on.started / a_on.contact_onsets) + "; overlapped " +
                      format_number(a_on.overlapped / a_on.started) + "; decided by the next collision " +
                      format_number(a_on.next / a_on.started));
  return res;
}
