// V-PBE-001 — the population balance conserves primary particles (sum_i i n_i) to round-off
// for arbitrary kernels and sizes (Eqs. 8-14, Eq. 10 corrected), the event form equals Eqs. 9-12
// literally, and the full riser model conserves mass and total momentum while it runs.
//
// Run: cohbench verify --filter V-PBE-001
// Expected: relative conservation errors ~1e-16 (kernels), ~1e-13 (riser run).
#include <cmath>
#include <random>

#include "continuum/population_balance.h"
#include "continuum/riser_solver.h"
#include "core/rng.h"
#include "core/table.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::continuum;

namespace {
constexpr double kRoundOff = 1e-13;    // sums of O(S^2) terms of similar size: a few hundred ulps
constexpr double kRunRoundOff = 1e-10; // accumulated over ~1e3-1e4 steps of round-off
}  // namespace

COHBENCH_VERIFICATION_CASE(V_PBE_001, "V-PBE-001", "population balance conserves sum i n_i; riser conserves mass and momentum") {
  CaseResult r;
  Rng rng = make_rng(ctx.seed, 1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Table t;
  t.add_column("sizes", "-");
  t.add_column("trial", "-");
  t.add_column("relative_mass_rate", "-");
  t.add_column("event_vs_literal", "-");
  double worst = 0, worst_ev = 0;
  for (int S : {1, 2, 5, 12, 40}) {
    for (int trial = 0; trial < (ctx.depth == Depth::Quick ? 5 : 50); ++trial) {
      Eigen::VectorXd n(S);
      Eigen::MatrixXd beta(S, S), alpha(S, S);
      for (int i = 0; i < S; ++i) n(i) = 1e10 * u01(rng);
      for (int i = 0; i < S; ++i)
        for (int j = i; j < S; ++j) {
          beta(i, j) = beta(j, i) = 1e-12 * u01(rng);
          alpha(i, j) = alpha(j, i) = 1e-12 * u01(rng);
        }
      const PbeSources s = pbe_sources(n, beta, alpha);
      // scale: the largest single gross rate, so the check is relative to what could cancel
      double scale = 0;
      for (int i = 0; i < S; ++i)
        scale += (i + 1.0) * (s.birth_aggregation(i) + s.death_aggregation(i) + s.birth_breakage(i) + s.death_breakage(i));
      const double rel = scale > 0 ? std::abs(primary_number_density(s.dndt)) / scale : 0.0;
      const Eigen::VectorXd ev = dndt_from_events(pair_event_rates(n, beta, alpha));
      const double rel_ev = scale > 0 ? (ev - s.dndt).cwiseAbs().maxCoeff() / scale : 0.0;
      worst = std::max(worst, rel);
      worst_ev = std::max(worst_ev, rel_ev);
      t.add_row({double(S), double(trial), rel, rel_ev});
    }
  }
  r.add(check_le("|d/dt sum i n_i| / gross rate, random kernels, S = 1..40", worst, kRoundOff,
                 "exact in exact arithmetic (Eq. 10 upper limit S - i); round-off only"));
  r.add(check_le("event form vs Eqs. 9-12 literal", worst_ev, kRoundOff, "same sums in another order"));

  // Full riser model on the sample inputs: mass and momentum over a run.
  RiserParams p;
  p.eps_s = 0.015;
  const ContinuumInputs in = read_continuum_inputs(std::string(COHBENCH_SOURCE_DIR) + "/reference-data/sample-continuum-inputs.csv", 5);
  const RiserRhs rhs(p, in);
  std::vector<double> z = rhs.initial_state();
  double dt = 1e-6;
  integrate_adaptive(rhs, Stepper::Dopri5, 1e-10, 1e-8, z, 0.0, ctx.depth == Depth::Quick ? 0.5 : 3.0, dt);
  r.add(check_le("riser run: |sum i n_i/N0 - 1|", std::abs(rhs.primary_fraction(z.data()) - 1.0), kRunRoundOff,
                 "births/deaths conserve mass exactly; stepper round-off only"));
  const double p_scale = p.rho_s * p.eps_s * p.gravity * 0.5;  // momentum gravity could give in 0.5 s
  r.add(check_le("riser run: |total momentum| / (rho_s eps_s g t)", std::abs(rhs.total_momentum(z.data())) / p_scale,
                 kRunRoundOff, "dP/H balances the weight; drag and births exchange momentum in pairs"));
  t.stamp_provenance("cohbench verify --filter V-PBE-001");
  t.write(ctx.out_dir / "V-PBE-001.csv");
  r.csv_files.push_back(ctx.out_dir / "V-PBE-001.csv");
  return r;
}
