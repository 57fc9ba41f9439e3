// Benchmark: exact capillary force vs surrogates — cost per evaluation (ns) beside the accuracy
// (max relative error on [D_min, D_r], cohesive-energy error) as Google Benchmark counters.
//
// Run:  build/<dir>/bench_capillary_surrogates --benchmark_counters_tabular=true
// Results: benchmarks/results/particle_capillary_surrogates.md (+ .csv, .gp, .png)
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "cohesion/capillary_surrogates.h"

using namespace cohbench::cohesion;

namespace {
const std::shared_ptr<const CapillaryBridge>& exact() {
  static const auto e = std::make_shared<const CapillaryBridge>(CapillaryParams{});
  return e;
}
/// 1024 separations spread over [D_min, D_r] (golden-ratio sequence: no cache-friendly order).
const std::vector<double>& samples() {
  static const std::vector<double> s = [] {
    std::vector<double> v(1024);
    const double a = exact()->min_separation(), b = exact()->rupture_distance();
    double u = 0.5;
    for (auto& d : v) {
      u = std::fmod(u + 0.6180339887498949, 1.0);
      d = a + (b - a) * u;
    }
    return v;
  }();
  return s;
}
void accuracy_counters(benchmark::State& st, const CapillaryForceTable& t) {
  const auto& ex = *exact();
  double worst = 0;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const double d = ex.min_separation() + (ex.rupture_distance() - ex.min_separation()) * i / n;
    worst = std::max(worst, std::abs(t.force(d) / ex.force(d) - 1));
  }
  st.counters["max_rel_err"] = worst;
  st.counters["energy_rel_err"] = std::abs(t.cohesive_energy() / ex.cohesive_energy() - 1);
}
void run(benchmark::State& st, SurrogateKind k, int order) {
  const auto t = CapillaryForceTable::build(exact(), k, order);
  const auto& s = samples();
  for (auto _ : st) {
    double acc = 0;
    for (double d : s) acc += t.force(d);
    benchmark::DoNotOptimize(acc);
  }
  st.SetItemsProcessed(st.iterations() * static_cast<long>(s.size()));
  st.counters["s_per_eval"] =
      benchmark::Counter(static_cast<double>(st.iterations() * s.size()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  accuracy_counters(st, t);
}
}  // namespace

static void BM_Exact(benchmark::State& st) { run(st, SurrogateKind::Exact, 0); }
static void BM_Polynomial5(benchmark::State& st) { run(st, SurrogateKind::Polynomial5, 5); }
static void BM_SqrtChebyshev(benchmark::State& st) { run(st, SurrogateKind::SqrtChebyshev, static_cast<int>(st.range(0))); }
BENCHMARK(BM_Exact)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Polynomial5)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SqrtChebyshev)->Arg(4)->Arg(6)->Arg(8)->Arg(10)->Arg(12)->Arg(16)->Arg(24)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
