// Benchmark: the full eps_s sweep of the homogeneous continuum riser (6 values, 0.0075..0.02)
// per steady-state path — the transient (per stepper and tolerance) and the direct PTC-Newton
// solve (per residual tolerance) — with the error against a tightly converged reference
// reported as counters:
//   max_rel_err_phi, rel_err_J — worst over the sweep; rhs_evals — per sweep.
// The sweep is run serially (one eps_s after the other) so that the CPU time is the cost of six
// solves; BM_RiserSweepParallel times solve_sweep (OpenMP, one eps_s per thread) in wall time.
// Reference: the direct solve at residual 1e-12 (its error is below 1e-11; the transient
// reference of the earlier measurement, dopri5 rel tol 1e-10 / residual 1e-7, is within ~1e-8 of it:
// the counter ref_transient_vs_direct of BM_ReferenceAgreement).
// Build: cmake --build build/<dir> --target bench_riser_sweep
// Run:   build/<dir>/bench_riser_sweep --benchmark_counters_tabular=true
// Results: benchmarks/results/riser_speed_vs_error.md (with the command that made them).
#include <benchmark/benchmark.h>

#include <cmath>
#include <exception>
#include <string>

#include "continuum/riser_solver.h"

using namespace cohbench::continuum;

namespace {
const std::vector<double> kSweep = {0.0075, 0.01, 0.0125, 0.015, 0.0175, 0.02};

enum class Table { Sample, FullEnsemble };

const ContinuumInputs& inputs(Table t) {
  static const ContinuumInputs sample =
      read_continuum_inputs(std::string(COHBENCH_SOURCE_DIR) + "/reference-data/sample-continuum-inputs.csv", 5);
  static const ContinuumInputs full =
      read_continuum_inputs(std::string(COHBENCH_SOURCE_DIR) + "/reference-data/full-ensemble-continuum-inputs.csv", 5);
  return t == Table::Sample ? sample : full;
}

std::vector<RiserResult> serial_sweep(const RiserParams& base, Table t, const SteadyOptions& o) {
  std::vector<RiserResult> rs;
  for (double eps : kSweep) {
    RiserParams p = base;
    p.eps_s = eps;
    rs.push_back(solve_steady(RiserRhs(p, inputs(t)), o));
  }
  return rs;
}

const std::vector<RiserResult>& reference(Table t) {
  static std::vector<RiserResult> ref[2];
  auto& r = ref[t == Table::Sample ? 0 : 1];
  if (r.empty()) {
    SteadyOptions o;
    o.solver = SteadySolver::Steady;
    o.residual_tol = 1e-12;
    r = serial_sweep(RiserParams{}, t, o);
  }
  return r;
}

void report_errors(benchmark::State& state, const std::vector<RiserResult>& rs, Table t) {
  const auto& ref = reference(t);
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

void BM_Transient(benchmark::State& state, Table t, Stepper stepper, double tol, double steady_tol) {
  RiserParams p;
  p.stepper = stepper;
  p.rel_tol = tol;
  p.abs_tol = 1e-2 * tol;
  p.steady_tol = steady_tol;
  SteadyOptions o;
  o.solver = SteadySolver::Transient;
  std::vector<RiserResult> rs;
  for (auto _ : state) {
    try {
      rs = serial_sweep(p, t, o);
    } catch (const std::exception& e) {
      // e.g. a loose tolerance whose stepper chatter keeps the residual above steady_tol
      state.SkipWithError(e.what());
      return;
    }
    benchmark::DoNotOptimize(rs.data());
  }
  report_errors(state, rs, t);
}

void BM_Direct(benchmark::State& state, Table t, SteadySolver solver, double residual_tol) {
  SteadyOptions o;
  o.solver = solver;
  o.residual_tol = residual_tol;
  std::vector<RiserResult> rs;
  for (auto _ : state) {
    try {
      rs = serial_sweep(RiserParams{}, t, o);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    benchmark::DoNotOptimize(rs.data());
  }
  report_errors(state, rs, t);
  long iters = 0;
  for (const auto& r : rs) iters += r.newton_iterations;
  state.counters["newton_iterations"] = static_cast<double>(iters);
}

/// The sweep as `cohbench riser-continuum --sweep` runs it (solve_sweep, OpenMP), wall time.
void BM_SweepParallel(benchmark::State& state, Table t, SteadySolver solver) {
  SteadyOptions o;
  o.solver = solver;
  std::vector<RiserResult> rs;
  for (auto _ : state) {
    rs = solve_sweep(RiserParams{}, inputs(t), kSweep, o);
    benchmark::DoNotOptimize(rs.data());
  }
  report_errors(state, rs, t);
}

/// The earlier transient reference (dopri5, rel tol 1e-10, residual 1e-7) against the direct one.
void BM_ReferenceAgreement(benchmark::State& state, Table t) {
  RiserParams p;
  p.rel_tol = 1e-10;
  p.abs_tol = 1e-12;
  p.steady_tol = 1e-7;
  SteadyOptions o;
  o.solver = SteadySolver::Transient;
  std::vector<RiserResult> rs;
  for (auto _ : state) rs = serial_sweep(p, t, o);
  report_errors(state, rs, t);
}
}  // namespace

#define RISER_BENCH(table, T)                                                                                      \
  BENCHMARK_CAPTURE(BM_Transient, table##_dopri5_tol1e-6_res1e-5, T, Stepper::Dopri5, 1e-6, 1e-5)                 \
      ->Unit(benchmark::kMillisecond)->Iterations(2);                                                             \
  BENCHMARK_CAPTURE(BM_Transient, table##_dopri5_tol1e-8_res1e-6, T, Stepper::Dopri5, 1e-8, 1e-6)                 \
      ->Unit(benchmark::kMillisecond)->Iterations(2);                                                             \
  BENCHMARK_CAPTURE(BM_Transient, table##_msbdf_tol1e-8_res1e-6, T, Stepper::Msbdf, 1e-8, 1e-6)                   \
      ->Unit(benchmark::kMillisecond)->Iterations(1);                                                             \
  BENCHMARK_CAPTURE(BM_Direct, table##_steady_res1e-6, T, SteadySolver::Steady, 1e-6)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_Direct, table##_steady_res1e-8, T, SteadySolver::Steady, 1e-8)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_Direct, table##_steady_res1e-10, T, SteadySolver::Steady, 1e-10)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_Direct, table##_auto_res1e-10, T, SteadySolver::Auto, 1e-10)->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_SweepParallel, table##_auto_parallel, T, SteadySolver::Auto)                               \
      ->Unit(benchmark::kMillisecond)->UseRealTime();                                                             \
  BENCHMARK_CAPTURE(BM_SweepParallel, table##_transient_parallel, T, SteadySolver::Transient)                     \
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);                                              \
  BENCHMARK_CAPTURE(BM_ReferenceAgreement, table##_transient_reference_tol1e-10_res1e-7, T)                       \
      ->Unit(benchmark::kMillisecond)->Iterations(1);

RISER_BENCH(sample, Table::Sample)
RISER_BENCH(full_ensemble, Table::FullEnsemble)

BENCHMARK_MAIN();
