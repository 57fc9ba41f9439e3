// Benchmarks of src/kinetic: cost per closure evaluation, and <e_eff> closed form vs quadrature
// (speed and error; the error is reported as the counter rel_err against the other method).
//
// Build: cmake --build build/<dir> --target bench_kinetic_closures
// Run:   build/<dir>/bench_kinetic_closures --benchmark_counters_tabular=true
// Results: benchmarks/results/kinetic_closures.md
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/constants.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/drag_bso.h"
#include "kinetic/effective_restitution.h"
#include "kinetic/iddir_arastoopour.h"
#include "kinetic/success_factors.h"

using namespace cohbench::kinetic;

namespace {
constexpr double kSigma2 = 2e-4;

double vc_for_z(double z) { return std::sqrt(4 * z * kSigma2); }

std::vector<IaSpecies> mixture() {
  std::vector<IaSpecies> s;
  for (int k = 1; k <= 5; ++k) {
    const double d = 64e-6 * std::cbrt(double(k)), vol = cohbench::constants::kPi * d * d * d / 6;
    s.push_back({d, 2500 * vol, 0.002 / vol, 2500 * vol * 1e-4});
  }
  return s;
}
}  // namespace

static void BM_CollisionFrequency(benchmark::State& st) {
  double th = 1e-4;
  for (auto _ : st) {
    const double s2 = relative_velocity_variance(th, 3, th, 6);
    benchmark::DoNotOptimize(collision_frequency(1e12, 3e11, 70e-6, 1.2, s2, false));
    th += 1e-18;
  }
}
BENCHMARK(BM_CollisionFrequency);

static void BM_SuccessFactors(benchmark::State& st) {
  double v = 0.02;
  for (auto _ : st) {
    benchmark::DoNotOptimize(psi_agglomeration(v, kSigma2) + log_psi_breakage(v, kSigma2));
    v += 1e-15;
  }
}
BENCHMARK(BM_SuccessFactors);

static void BM_BsoDrag(benchmark::State& st) {
  double re = 1.0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(bso_drag(0.0125, re).F);
    re += 1e-12;
  }
}
BENCHMARK(BM_BsoDrag);

static void BM_EeffClosedForm(benchmark::State& st) {
  const double z = std::pow(10.0, static_cast<double>(st.range(0)));
  const double vc = vc_for_z(z);
  for (auto _ : st) benchmark::DoNotOptimize(mean_e_eff(vc, kSigma2, 0.9));
  const double c = mean_e_eff(vc, kSigma2, 0.9), q = mean_e_eff_quadrature(vc, kSigma2, 0.9, vc);
  st.counters["log10_z"] = static_cast<double>(st.range(0));
  st.counters["rel_err_vs_quad"] = std::abs(c - q) / q;
}
BENCHMARK(BM_EeffClosedForm)->DenseRange(-5, 5, 2);

static void BM_EeffQuadrature(benchmark::State& st) {
  const double z = std::pow(10.0, static_cast<double>(st.range(0)));
  const double vc = vc_for_z(z);
  double err = 0;
  for (auto _ : st) benchmark::DoNotOptimize(mean_e_eff_quadrature(vc, kSigma2, 0.9, vc, &err));
  st.counters["log10_z"] = static_cast<double>(st.range(0));
  st.counters["qagiu_err_est"] = err;
}
BENCHMARK(BM_EeffQuadrature)->DenseRange(-5, 5, 2);

static void BM_IaHomogeneous5(benchmark::State& st) {
  const auto s = mixture();
  const std::vector<std::vector<double>> e(5, std::vector<double>(5, 0.9));
  const RSeriesOptions opt{st.range(0) == 0 ? RSeriesMode::Printed : RSeriesMode::Exact, 3};
  for (auto _ : st) benchmark::DoNotOptimize(ia_homogeneous(s, e, opt).N[0][4]);
  st.counters["exact_series"] = static_cast<double>(st.range(0));
}
BENCHMARK(BM_IaHomogeneous5)->Arg(0)->Arg(1);

BENCHMARK_MAIN();
