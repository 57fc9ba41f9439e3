// V-PBE-002 — Smoluchowski constant-kernel aggregation (breakage off, S large) against the
// analytic solution n_k(t) = N0 (tau/2)^(k-1)/(1 + tau/2)^(k+1), tau = K N0 t.
//
// Run: cohbench verify --filter V-PBE-002
// Expected: max relative error over k <= 8, tau in [0.5, 4] below 1e-7 (ODE tolerance 1e-12).
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "continuum/population_balance.h"
#include "core/table.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::continuum;

namespace {
constexpr double kRelTol = 1e-7;  // dopri5 at rel/abs tol 1e-12 over tau <= 4, plus truncation at S = 80 (< 1e-15)
}

COHBENCH_VERIFICATION_CASE(V_PBE_002, "V-PBE-002", "constant-kernel aggregation matches Smoluchowski's solution") {
  CaseResult r;
  const int S = 80;
  const double N0 = 1e10, K = 1e-11;  // [1/m^3], [m^3/s]; tau = K N0 t = 0.1 t
  Eigen::MatrixXd beta(S, S), alpha = Eigen::MatrixXd::Zero(S, S);
  for (int i = 0; i < S; ++i)
    for (int j = 0; j < S; ++j) beta(i, j) = K / (i == j ? 2.0 : 1.0);  // beta = K/(1 + delta_ij)
  using State = std::vector<double>;
  State x(S, 0.0);
  x[0] = 1.0;  // n / N0
  auto sys = [&](const State& y, State& dy, double) {
    Eigen::VectorXd n(S);
    for (int i = 0; i < S; ++i) n(i) = y[i] * N0;
    const Eigen::VectorXd d = pbe_sources(n, beta, alpha).dndt;
    for (int i = 0; i < S; ++i) dy[i] = d(i) / N0;
  };
  namespace odeint = boost::numeric::odeint;
  Table t;
  t.add_column("tau", "-");
  t.add_column("k", "-");
  t.add_column("n_numeric", "1/m^3");
  t.add_column("n_exact", "1/m^3");
  t.add_column("rel_error", "-");
  double worst = 0, tprev = 0;
  for (double tau : {0.5, 1.0, 2.0, 4.0}) {
    const double tt = tau / (K * N0);
    odeint::integrate_adaptive(odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<State>()), sys, x, tprev,
                               tt, 1e-3);
    tprev = tt;
    for (int k = 1; k <= 8; ++k) {
      const double ex = smoluchowski_constant_kernel(k, N0, K, tt);
      const double num = x[k - 1] * N0;
      const double e = std::abs(num - ex) / ex;
      worst = std::max(worst, e);
      t.add_row({tau, double(k), num, ex, e});
    }
  }
  r.add(check_le("max rel. error n_k, k <= 8, tau <= 4", worst, kRelTol, "ODE tolerance 1e-12; truncation tail < 1e-15"));
  t.stamp_provenance("cohbench verify --filter V-PBE-002");
  t.write(ctx.out_dir / "V-PBE-002.csv");
  r.csv_files.push_back(ctx.out_dir / "V-PBE-002.csv");
  return r;
}
