// V-PBE-003 — pure breakage to singlets (Eq. 14) against its analytic solution: with
// alpha_1j = alpha (j >= 2) and no aggregation, n_1 follows the logistic law
// dn_1/dt = alpha n_1 (M - n_1) and n_i(t) = n_i(0) M/(n_1(0) e^{alpha M t} + M - n_1(0)).
// A second run with a constant kernel for every pair checks that everything ends in singlets.
//
// Run: cohbench verify --filter V-PBE-003
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "continuum/population_balance.h"
#include "core/table.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::continuum;

namespace {
constexpr double kRelTol = 1e-8;   // dopri5 at tolerance 1e-12 over alpha M t <= 6
constexpr double kFinalTol = 1e-6; // constant kernel: remaining agglomerated mass after alpha M t = 40
}

COHBENCH_VERIFICATION_CASE(V_PBE_003, "V-PBE-003", "pure breakage to singlets matches the logistic solution") {
  CaseResult r;
  const int S = 5;
  const double N0 = 1e10, A = 1e-11;
  Eigen::VectorXd n0(S);
  n0 << 0.2e10, 0.15e10, 0.1e10, 0.05e10, 0.08e10;
  const double M = primary_number_density(n0);
  auto run = [&](const Eigen::MatrixXd& alpha, double t_end, Table* t, double* worst) {
    const Eigen::MatrixXd beta = Eigen::MatrixXd::Zero(S, S);
    using State = std::vector<double>;
    State x(S);
    for (int i = 0; i < S; ++i) x[i] = n0(i) / N0;
    auto sys = [&](const State& y, State& dy, double) {
      Eigen::VectorXd n(S);
      for (int i = 0; i < S; ++i) n(i) = y[i] * N0;
      const Eigen::VectorXd d = pbe_sources(n, beta, alpha).dndt;
      for (int i = 0; i < S; ++i) dy[i] = d(i) / N0;
    };
    namespace odeint = boost::numeric::odeint;
    double tprev = 0;
    const int levels = 6;
    for (int l = 1; l <= levels; ++l) {
      const double tt = t_end * l / levels;
      odeint::integrate_adaptive(odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<State>()), sys, x,
                                 tprev, tt, 1e-6);
      tprev = tt;
      if (t != nullptr) {
        const Eigen::VectorXd ex = singlet_breakage_exact(n0, A, tt);
        for (int i = 0; i < S; ++i) {
          const double e = std::abs(x[i] * N0 - ex(i)) / std::max(ex(i), 1e-300);
          if (ex(i) > 1e-6 * M) *worst = std::max(*worst, e);
          t->add_row({A * M * tt, i + 1.0, x[i] * N0, ex(i), e});
        }
      }
    }
    Eigen::VectorXd n(S);
    for (int i = 0; i < S; ++i) n(i) = x[i] * N0;
    return n;
  };
  Table t;
  t.add_column("alpha_M_t", "-");
  t.add_column("size", "-");
  t.add_column("n_numeric", "1/m^3");
  t.add_column("n_exact", "1/m^3");
  t.add_column("rel_error", "-");
  Eigen::MatrixXd a1 = Eigen::MatrixXd::Zero(S, S);
  for (int j = 1; j < S; ++j) a1(0, j) = a1(j, 0) = A;
  double worst = 0;
  run(a1, 6.0 / (A * M), &t, &worst);
  r.add(check_le("singlet-catalysed breakage: max rel. error (n_i > 1e-6 M)", worst, kRelTol, "ODE tolerance 1e-12"));
  const Eigen::VectorXd nf = run(Eigen::MatrixXd::Constant(S, S, A), 40.0 / (A * M), nullptr, nullptr);
  r.add(check_le("constant kernel: mass left in agglomerates after alpha M t = 40", 1.0 - nf(0) / M, kFinalTol,
                 "decays at least like exp(-alpha M t)"));
  r.add(check_rel("constant kernel: primaries conserved", primary_number_density(nf), M, 1e-10, 0, "ODE tolerance"));
  t.stamp_provenance("cohbench verify --filter V-PBE-003");
  t.write(ctx.out_dir / "V-PBE-003.csv");
  r.csv_files.push_back(ctx.out_dir / "V-PBE-003.csv");
  return r;
}
