// Benchmark: collision integrators x steps per contact time -> restitution error (vs the adaptive
// reference at rel_tol 1e-12) and cost per step, for the paper's primaries at v = 0.01 m/s with
// damping (e_int = 0.97), with and without capillary cohesion (sqrt-chebyshev surrogate).
//
// Run:  build/<dir>/bench_collide_integrators --benchmark_counters_tabular=true
// Results: benchmarks/results/particle_collide_integrators.md (+ .csv, .gp, .png)
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "cohesion/capillary_surrogates.h"
#include "contact/binary_collision.h"

using namespace cohbench;

namespace {
const cohesion::CapillaryForceTable& table() {
  static const auto t = cohesion::CapillaryForceTable::build(
      std::make_shared<const cohesion::CapillaryBridge>(cohesion::CapillaryParams{}), cohesion::SurrogateKind::SqrtChebyshev);
  return t;
}
contact::CollisionSetup setup(bool cohesion) {
  contact::Body b{32e-6, 2500.0 * M_PI / 6.0 * std::pow(64e-6, 3), 10e6, 0.3};
  contact::CollisionSetup s;
  s.pair = contact::make_hertz_pair(b, b, 0.97, contact::DampingForce::Clipped);
  s.impact_speed = 0.01;
  s.cohesion = cohesion ? &table() : nullptr;
  return s;
}
double reference(bool cohesion) {
  static const double r0 = [] { auto s = setup(false); s.rel_tol = 1e-12; return contact::simulate_collision(s).restitution; }();
  static const double r1 = [] { auto s = setup(true); s.rel_tol = 1e-12; return contact::simulate_collision(s).restitution; }();
  return cohesion ? r1 : r0;
}
void run(benchmark::State& st, contact::Integrator in) {
  const bool coh = st.range(1) != 0;
  auto s = setup(coh);
  s.integrator = in;
  s.steps_per_tc = static_cast<int>(st.range(0));
  if (in == contact::Integrator::Adaptive) s.rel_tol = std::pow(10.0, -static_cast<double>(st.range(0)));
  long steps = 0;
  for (auto _ : st) {
    const contact::CollisionResult run_result = contact::simulate_collision(s);
    steps += run_result.steps;
    benchmark::DoNotOptimize(run_result);
  }
  const contact::CollisionResult r = contact::simulate_collision(s);  // the counters' run
  st.SetItemsProcessed(steps);
  st.counters["steps"] = static_cast<double>(r.steps);
  st.counters["force_evals"] = static_cast<double>(r.force_evaluations);
  st.counters["e"] = r.restitution;
  st.counters["e_err"] = std::abs(r.restitution - reference(coh));
  st.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void args(benchmark::internal::Benchmark* b) {
  for (int coh : {0, 1})
    for (int n : {25, 50, 100, 200, 400, 800, 1600, 3200}) b->Args({n, coh});
}
void args_adaptive(benchmark::internal::Benchmark* b) {
  for (int coh : {0, 1})
    for (int k : {4, 6, 8, 10, 12}) b->Args({k, coh});  // rel_tol = 10^-k
}
}  // namespace

static void BM_ForwardEuler(benchmark::State& st) { run(st, contact::Integrator::ForwardEuler); }
static void BM_SemiImplicitEuler(benchmark::State& st) { run(st, contact::Integrator::SemiImplicitEuler); }
static void BM_VelocityVerlet(benchmark::State& st) { run(st, contact::Integrator::VelocityVerlet); }
static void BM_Adaptive(benchmark::State& st) { run(st, contact::Integrator::Adaptive); }
BENCHMARK(BM_ForwardEuler)->Apply(args)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SemiImplicitEuler)->Apply(args)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_VelocityVerlet)->Apply(args)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Adaptive)->Apply(args_adaptive)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
