// V-EXT-003 — end to end: `cohbench shear` replicates (steady cohesive shear at one rate) ->
// extraction -> continuum inputs table + Figure 3; the extracted v_a,crit,1,1 compared with the
// head-on binary critical velocity of `cohbench collide --find-vcrit`.
//
// For frictionless spheres the sticking rule of a binary collision depends on the normal impact
// speed only, so if impacts in the sheared suspension were Maxwellian (Eq. 26) and pairwise, the
// extracted v_a,crit,1,1 would equal the binary v_crit. The ratio measures how far the DEM is from
// that: many-body contacts (a third particle bonded to either partner), the non-Maxwellian impact
// distribution of a sheared, cohesive gas and the finite sampling of episodes. The checks assert the
// pipeline (files, contract columns, finite estimates) and the comparison: with agglomerations
// observed, the binary v_crit lies in the extraction's 95 % interval widened by 10 % for the
// many-body and non-Maxwellian effects, and the ratio is within 35 % of 1 (default depth, ~30
// agglomerations among 32,000 1-1 collisions: seed 0 1.013 [0.971, 1.092], seed 1 1.162 [0.914,
// 1.289]); with none (the 2 x 4 ms of --quick) the extraction returns an upper bound, which must lie
// above the binary v_crit (measured 3.18 v_crit).
//
// Run: cohbench verify --filter V-EXT-003 [--quick]
#include <cmath>

#include "cohesion/capillary_surrogates.h"
#include "contact/binary_collision.h"
#include "core/atomic_file.h"
#include "core/table.h"
#include "core/validate.h"
#include "dem/shear_run.h"
#include "extraction/continuum_inputs.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
// Many-body contacts and a non-Maxwellian impact distribution move the extracted v_a,crit,1,1 away
// from the binary value (systematic allowance 10 %); the sampling of ~30 agglomerations adds about
// +-20 % (seeds 0 and 1: ratios 1.013 and 1.162). A wrong success factor, sigma^2 or episode logic
// moves the ratio by factors, not per cent.
constexpr double kSystematic = 0.10;
constexpr double kRatioTol = 0.35;
}  // namespace

COHBENCH_VERIFICATION_CASE(V_EXT_003, "V-EXT-003", "extraction end to end: steady cohesive shear vs binary v_crit") {
  CaseResult res;
  const bool quick = ctx.depth == Depth::Quick;
  // 1. Scene: one steady shear rate, cohesion on, the paper's particles.
  scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
  const int replicates = quick ? 2 : ctx.depth == Depth::Default ? 3 : 10;
  sc.set("shear.rates", std::vector<double>{200.0}, "V-EXT-003");
  sc.set("shear.durations", std::vector<double>{quick ? 0.004 : ctx.depth == Depth::Default ? 0.03 : 0.5}, "V-EXT-003");
  sc.set("shear.oscillations", std::int64_t{1}, "V-EXT-003");
  sc.set("shear.output_interval", quick ? 1e-4 : 1e-3, "V-EXT-003");
  sc.set("shear.checkpoint_interval", 1.0, "V-EXT-003");
  if (quick) sc.set("dem.particles", std::int64_t{64}, "V-EXT-003 quick");
  sc.validate();

  // 2. Replicates (each an independent seed, as `cohbench shear --replicate K`).
  std::vector<extraction::ReplicateStats> reps;
  for (int k = 0; k < replicates; ++k) {
    dem::ShearRunOptions opt;
    opt.seed = ctx.seed;
    opt.replicate = k;
    opt.out_dir = ctx.out_dir / ("replicate_" + std::to_string(k));
    opt.threads = ctx.threads;
    dem::run_shear(sc, opt, nullptr);
    reps.push_back(extraction::read_replicate_stats(opt.out_dir));
    report_progress(ctx.progress, (k + 1.0) / (replicates + 1.0), "V-EXT-003 shear replicates");
  }

  // 3. Extraction -> table + Figure 3 script (plot.gp runs it).
  extraction::ExtractionParams p;
  p.bootstrap_resamples = quick ? 200 : 2000;
  p.seed = ctx.seed;
  const auto x = extraction::extract_continuum_inputs(reps, p);
  const Table tab = extraction::to_table(x, "cohbench verify --filter V-EXT-003");
  tab.write(ctx.out_dir / "continuum_inputs.csv");
  write_file_atomic(ctx.out_dir / "figure3.gp", extraction::figure3_gnuplot("continuum_inputs.csv", "V-EXT-003.png"));
  res.csv_files.push_back(ctx.out_dir / "continuum_inputs.csv");

  // 4. Binary head-on critical velocity (as `cohbench collide --find-vcrit`).
  const contact::ContactParams cp = contact::contact_params(sc);
  const auto table = cohesion::CapillaryForceTable::from_scene(sc);
  contact::CollisionSetup s;
  s.pair = contact::primary_pair(cp);
  s.cohesion = &table;
  s.impact_speed = 0.01;
  const double v_bin = contact::find_critical_velocity(s).critical_velocity;

  const auto& p11 = x.pairs[0];
  const double ratio = p11.v_a_crit_m_s.value / v_bin;
  res.add(check_true("table has one row per pair i <= j <= S", tab.rows.size() == static_cast<std::size_t>(extraction::pair_count(x.sizes)),
                     "contract of the continuum inputs table"));
  for (const char* c : {"i", "j", "v_a_crit_m_s", "v_b_crit_m_s", "d_coll_m"})
    res.add(check_true(std::string("column ") + c + " present", tab.column_index(c) >= 0, "contract read by the riser"));
  res.add(check_ge("1-1 collisions observed", p11.collisions, 1, "steady shear at 200 1/s must produce collisions"));
  res.add(check_true("v_a,crit,1,1 finite or flagged as a bound", std::isfinite(p11.v_a_crit_m_s.value) ||
                                                                     p11.v_a_crit_m_s.censor != extraction::Censor::None,
                     "never a silent value"));
  res.add(check_true("d_11 finite", std::isfinite(p11.d_coll_m.value), "the singlet pair collides"));
  switch (p11.v_a_crit_m_s.censor) {
    case extraction::Censor::None:
      res.add(check_rel("extracted v_a,crit,1,1 / binary head-on v_crit", ratio, 1.0, kRatioTol, 0.0,
                        "pairwise Maxwellian impacts give 1; seeds 0, 1 measured 1.013, 1.162"));
      res.add(check_true("binary v_crit inside the 95 % interval of v_a,crit,1,1 widened by 10 %",
                         p11.v_a_crit_m_s.lo <= (1 + kSystematic) * v_bin && v_bin <= (1 + kSystematic) * p11.v_a_crit_m_s.hi,
                         "sampling interval plus the many-body/non-Maxwellian allowance"));
      break;
    case extraction::Censor::UpperBound:  // no agglomeration observed: v_a,crit,1,1 <= hi
      res.add(check_ge("extraction's upper bound on v_a,crit,1,1 / binary v_crit", p11.v_a_crit_m_s.hi / v_bin, 1.0,
                       "no 1-1 agglomeration seen: the bound must not exclude the binary v_crit; measured 3.18"));
      break;
    case extraction::Censor::LowerBound:  // every impact stuck: v_a,crit,1,1 >= lo
      res.add(check_le("extraction's lower bound on v_a,crit,1,1 / binary v_crit", p11.v_a_crit_m_s.lo / v_bin, 1.0,
                       "every 1-1 impact stuck: the bound must not exclude the binary v_crit"));
      break;
    case extraction::Censor::Undetermined:
      res.add(check_true("v_a,crit,1,1 determined", false, "1-1 collisions were observed, so it is determined"));
      break;
  }
  res.notes.push_back("binary head-on v_crit = " + format_number(v_bin) + " m/s; extracted v_a,crit,1,1 = " +
                      format_number(p11.v_a_crit_m_s.value) + " m/s [" + format_number(p11.v_a_crit_m_s.lo) + ", " +
                      format_number(p11.v_a_crit_m_s.hi) + "] (" + extraction::to_string(p11.v_a_crit_m_s.censor) +
                      "); ratio = " + format_number(ratio) + "; collisions 1-1 = " + format_number(p11.collisions) +
                      ", agglomerations = " + format_number(p11.agglomerations) + ", theta_1 = " +
                      format_number(p11.theta_i_m2_s2) + " m^2/s^2; d_11 = " + format_number(p11.d_coll_m.value) + " m");
  return res;
}
