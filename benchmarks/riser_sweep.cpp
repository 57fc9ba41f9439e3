// Benchmark: the full eps_s sweep of the homogeneous continuum riser (6 values, 0.0075..0.02,
// sample inputs) per stepper and tolerance, with the error against a tight reference run
// (dopri5, rel tol 1e-10, steady residual 1e-7) reported as counters:
//   max_rel_err_phi, rel_err_J  — worst over the sweep; rhs_evals — per sweep.
// Build: cmake --build build/<dir> --target bench_riser_sweep
// Run:   build/<dir>/bench_riser_sweep --benchmark_counters_tabular=true
// Results: benchmarks/results/riser_speed_vs_error.md (with the command that made them).
#include <benchmark/benchmark.h>

#include <cmath>
#include <exception>

#include "continuum/riser_solver.h"

using namespace cohbench::continuum;

namespace {
const std::vector<double> kSweep = {0.0075, 0.01, 0.0125, 0.015, 0.0175, 0.02};

const ContinuumInputs& inputs() {
  static const ContinuumInputs in =
      read_continuum_inputs(std::string(COHBENCH_SOURCE_DIR) + "/reference-data/sample-continuum-inputs.csv", 5);
  return in;
}

const std::vector<RiserResult>& reference() {
  static const std::vector<RiserResult> ref = [] {
    RiserParams p;
    p.rel_tol = 1e-10;
    p.abs_tol = 1e-12;
    p.steady_tol = 1e-7;  // a 1e-9 / 1e-11 reference did not finish within 400 s on the shared 2-core machine
    return solve_sweep(p, inputs(), kSweep);
  }();
  return ref;
}

void BM_RiserSweep(benchmark::State& state, Stepper stepper, double tol, double steady_tol) {
  RiserParams p;
  p.stepper = stepper;
  p.rel_tol = tol;
  p.abs_tol = 1e-2 * tol;
  p.steady_tol = steady_tol;
  std::vector<RiserResult> rs;
  for (auto _ : state) {
    try {
      rs = solve_sweep(p, inputs(), kSweep);
    } catch (const std::exception& e) {
      // e.g. a loose tolerance whose stepper chatter keeps the residual above steady_tol
      state.SkipWithError(e.what());
      return;
    }
    benchmark::DoNotOptimize(rs.data());
  }
  const auto& ref = reference();
  double ephi = 0, ej = 0;
  long evals = 0;
  for (std::size_t k = 0; k < rs.size(); ++k) {
    for (int i = 0; i < 5; ++i) ephi = std::max(ephi, std::abs(rs[k].phi(i) - ref[k].phi(i)) / ref[k].phi(i));
    ej = std::max(ej, std::abs(rs[k].total_entrainment - ref[k].total_entrainment) / ref[k].total_entrainment);
    evals += rs[k].stats.rhs_evals;
  }
  state.counters["max_rel_err_phi"] = ephi;
  state.counters["rel_err_J"] = ej;
  state.counters["rhs_evals"] = static_cast<double>(evals);
}
}  // namespace

BENCHMARK_CAPTURE(BM_RiserSweep, dopri5_tol1e-4_res1e-4, Stepper::Dopri5, 1e-4, 1e-4)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_RiserSweep, dopri5_tol1e-6_res1e-5, Stepper::Dopri5, 1e-6, 1e-5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RiserSweep, dopri5_tol1e-8_res1e-6, Stepper::Dopri5, 1e-8, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RiserSweep, cash_karp54_tol1e-6_res1e-5, Stepper::CashKarp54, 1e-6, 1e-5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RiserSweep, cash_karp54_tol1e-8_res1e-6, Stepper::CashKarp54, 1e-8, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RiserSweep, msbdf_tol1e-6_res1e-5, Stepper::Msbdf, 1e-6, 1e-5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RiserSweep, msbdf_tol1e-8_res1e-6, Stepper::Msbdf, 1e-8, 1e-6)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
