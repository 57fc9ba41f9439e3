// V-EXT-002 — DEM elastic gas through the extraction: replicates of an elastic, cohesionless gas
// (dem::run_gas, e = 1, no shear), their collisions counted by the shear pipeline's tracker
// (dem::EventTracker, as `cohbench shear` counts them), are turned into per-replicate statistics and extracted; the
// collision cylinder diameter d_11 from Eq. (17) inverted (Lebowitz g0 at the measured ε, the
// extraction's default) must equal the true particle diameter.
//
// Run: cohbench verify --filter V-EXT-002 [--quick]
#include <algorithm>
#include <cmath>

#include "core/table.h"
#include "core/validate.h"
#include "dem/gas_runs.h"
#include "extraction/continuum_inputs.h"
#include "kinetic/radial_distribution.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kSigmas = 3.0;                 // statistical acceptance from the bootstrap CI
constexpr double kSoftnessAllowance = 0.003;    // soft-sphere effective-diameter shift (V-LE-002 README)
constexpr double kCountedFraction = 0.97;       // >= 97 % of onsets counted as collisions
// Fixed cap on |d_11/d - 1| (README): Eq. (17) gives omega ~ d^2, so 2 % in d is 4 % in the
// collision frequency, the size of the physical effects the extraction exists to resolve (the
// soft-sphere singlet depletion found here was 2 %). The tolerance (3 sigma + the known shifts)
// must fit inside it, else the case is inconclusive.
constexpr double kCap = 0.02;
}  // namespace

COHBENCH_VERIFICATION_CASE(V_EXT_002, "V-EXT-002", "extraction: DEM elastic gas gives d_11 = true diameter") {
  CaseResult res;
  const bool quick = ctx.depth == Depth::Quick;
  // quick: 4 x 200 x 14 ms (~15,000 collisions, Poisson 0.4 % on d); default 5 x 471 x 20 ms
  // (~62,000); full 10 x 471 x 20 ms: each depth's 3 sigma + shifts inside kCap (README).
  const int replicates = quick ? 4 : ctx.depth == Depth::Default ? 5 : 10;
  std::vector<extraction::ReplicateStats> reps;
  dem::GasRunSpec spec;
  spec.particles = quick ? 200 : 471;
  spec.restitution = 1.0;
  spec.theta0_m2_s2 = 1e-2;
  spec.duration_s = quick ? 0.014 : 0.02;
  spec.samples = 100;
  spec.threads = ctx.threads;
  spec.track_collisions = true;  // collisions counted by the shear pipeline's tracker
  double box_volume = 0;
  double tracked = 0, onsets = 0, non_rebounds = 0;
  for (int k = 0; k < replicates; ++k) {
    spec.seed = ctx.seed + static_cast<std::uint64_t>(k);
    const dem::GasRunResult run = dem::run_gas(spec, nullptr);
    // 1. The run as a one-interval, one-size replicate (what `cohbench shear` writes for S = 1).
    extraction::ReplicateStats r;
    r.source = "run_gas seed " + std::to_string(spec.seed);
    r.seed = spec.seed;
    r.replicate = k;
    r.sizes = 1;
    r.particles = spec.particles;
    box_volume = std::pow(run.box_length_m, 3);
    r.box_volume_m3 = box_volume;
    r.particle_diameter_m = spec.diameter_m;
    r.particle_mass_kg = spec.density_kg_m3 * M_PI * std::pow(spec.diameter_m, 3) / 6.0;
    extraction::IntervalStats iv;
    iv.sampled_time_s = spec.duration_s;
    iv.exposure_m3_s = spec.duration_s * box_volume;
    // theta of all particles, theta_1 and n_1 of the singlets (bodies of one particle), as
    // `cohbench shear` writes them: the tracker's (1,1) collisions are those between two bodies
    // that are singlets at the onset, so they pair with n_1, not with N/V (a particle touching
    // another is part of a two-particle body while the contact lasts; pairing the (1,1) count with
    // N/V made the count 4 % low against Eq. 17 and d_11 2 % low: README, "Finding").
    iv.theta_particle_m2_s2 = run.mean_theta_m2_s2;
    iv.theta_by_size_m2_s2 = {run.mean_singlet_theta_m2_s2};
    iv.number_density_m3 = {run.mean_singlet_number_density_m3};
    extraction::PairCounts c;  // from dem::EventTracker, the counts `cohbench shear` writes
    c.collisions = run.tracked_collisions;
    c.agglomerations = run.tracked_agglomerations;
    c.breakages = run.tracked_breakages;
    c.rebounds = run.tracked_rebounds;
    iv.pairs = {c};
    tracked += run.tracked_collisions + run.tracked_with_clusters;
    onsets += run.collisions_total;
    non_rebounds += run.tracked_agglomerations + run.tracked_breakages;
    r.intervals.push_back(iv);
    reps.push_back(std::move(r));
    report_progress(ctx.progress, (k + 1.0) / replicates, "V-EXT-002 gas replicates");
  }
  extraction::ExtractionParams p;
  p.bootstrap_resamples = 1000;
  p.seed = ctx.seed;
  const auto x = extraction::extract_continuum_inputs(reps, p);
  const auto& d = x.pairs[0].d_coll_m;
  // Lebowitz (Percus-Yevick) g0 vs Carnahan-Starling (the accurate hard-sphere value) at the
  // gas's eps: d scales as g0^{-1/2}, so the PY reading shifts d by this known amount.
  const double phi = spec.solids_fraction;
  const double g_py = kinetic::lebowitz_g0({spec.diameter_m}, {phi}, 0, 0);
  const double shift = std::abs(std::sqrt(kinetic::carnahan_starling_g0(phi) / g_py) - 1.0);
  // sigma: the larger of the bootstrap over replicates and the Poisson error of the count (a few
  // replicates can make the bootstrap interval too narrow by chance).
  const double half_ci = 0.5 * (d.hi - d.lo) / d.value / 1.96;  // ~1 sigma, relative
  const double poisson = 0.5 / std::sqrt(std::max(1.0, x.pairs[0].collisions));
  const double tol = kSigmas * std::max(half_ci, poisson) + kSoftnessAllowance + shift;
  res.add(check_le("statistical tolerance on d_11 inside its cap (else inconclusive)", tol, kCap,
                   "3 sigma + 0.3% soft-sphere + PY-vs-CS g0 shift must resolve a 2% bias; more replicates if not"));
  res.add(check_rel("d_11 from the extraction [m]", d.value, spec.diameter_m, std::min(tol, kCap), 0.0,
                    "3 sigma (max of bootstrap, Poisson) + 0.3% soft-sphere shift + PY-vs-CS g0 shift " +
                        format_number(shift) + ", capped at 2%"));
  res.add(check_ge("tracked collisions / engine contact onsets", tracked / onsets, kCountedFraction,
                   "every onset between distinct bodies is one collision; multi-contacts and "
                   "contacts re-formed within one sample interval make the rest"));
  res.add(check_true("no (1,1) agglomeration or breakage in an elastic non-cohesive gas", non_rebounds == 0,
                     "two singlets can only rebound"));
  res.add(check_true("v_a and v_b flagged (no agglomeration, no breakage)",
                     x.pairs[0].v_a_crit_m_s.censor == extraction::Censor::UpperBound &&
                         x.pairs[0].v_b_crit_m_s.censor == extraction::Censor::LowerBound,
                     "censored cells are reported as bounds"));
  Table t;
  t.stamp_provenance("cohbench verify --filter V-EXT-002");
  t.add_column("replicate", "-");
  t.add_column("collisions", "-");
  t.add_column("theta_m2_s2", "m^2/s^2");
  for (const auto& r : reps) t.add_row({static_cast<double>(r.replicate), r.intervals[0].pairs[0].collisions,
                                        r.intervals[0].theta_particle_m2_s2});
  t.set_meta("d_11_m", format_number(d.value) + " [" + format_number(d.lo) + ", " + format_number(d.hi) + "]");
  t.write(ctx.out_dir / "V-EXT-002.csv");
  res.csv_files.push_back(ctx.out_dir / "V-EXT-002.csv");
 res.notes.push_back("tracked collisions " + format_number(tracked) + " of " + format_number(onsets) +
                      " engine onsets (" + format_number(tracked / onsets) + ")");
  res.notes.push_back("d_11/d = " + format_number(d.value / spec.diameter_m) + ", 95% CI [" +
                      format_number(d.lo / spec.diameter_m) + ", " + format_number(d.hi / spec.diameter_m) + "], g0 PY " +
                      format_number(g_py) + ", tolerance " + format_number(tol) + " (cap " + format_number(kCap) + ")");
  double n1 = 0, n_all = 0;
  for (const auto& r : reps) n1 += r.intervals[0].number_density_m3[0] / static_cast<double>(reps.size());
  n_all = spec.particles / box_volume;
  res.notes.push_back("singlet number density n_1 / (N/V) = " + format_number(n1 / n_all) +
                      " (particles in contact are two-particle bodies while it lasts)");
  return res;
}
