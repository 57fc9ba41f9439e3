// cohbench continuum — population balance (Eqs. 8-16); see population_balance.h.
#include "continuum/population_balance.h"

#include <cmath>

#include "core/validate.h"

namespace cohbench::continuum {

namespace {
/// Kronecker delta, Eq. (13), on 1-based sizes.
double kd(int a, int b) { return a == b ? 1.0 : 0.0; }  // [Kellogg2023, Eq. (13)]
}  // namespace

PbeSources pbe_sources(const Eigen::VectorXd& n, const Eigen::MatrixXd& beta, const Eigen::MatrixXd& alpha) {
  const int S = static_cast<int>(n.size());
  PbeSources s;
  s.birth_aggregation = Eigen::VectorXd::Zero(S);
  s.death_aggregation = Eigen::VectorXd::Zero(S);
  s.birth_breakage = Eigen::VectorXd::Zero(S);
  s.death_breakage = Eigen::VectorXd::Zero(S);
  // Loops run over 1-based sizes i, j, k as printed; n(i-1) is n_i.
  for (int i = 1; i <= S; ++i) {
    double ba = 0.0;
    for (int j = 1; j <= i - 1; ++j)  // [Kellogg2023, Eq. (9)]
      ba += 0.5 * (1.0 + kd(i - j, j)) * beta(i - j - 1, j - 1) * n(i - j - 1) * n(j - 1);
    s.birth_aggregation(i - 1) = ba;
    double da = 0.0;
    for (int j = 1; j <= S - i; ++j)  // [Kellogg2023, Eq. (10)] upper limit S - i (ERRATA)
      da += (1.0 + kd(i, j)) * beta(i - 1, j - 1) * n(i - 1) * n(j - 1);
    s.death_aggregation(i - 1) = da;
    double bb = 0.0;
    if (i == 1) {
      for (int j = 1; j <= S; ++j)
        for (int k = 1; k <= S; ++k)  // [Kellogg2023, Eq. (11)] with b_{j,k->1} = j + k, Eq. (14)
          bb += 0.5 * (1.0 + kd(j, k)) * alpha(j - 1, k - 1) * static_cast<double>(j + k) * n(j - 1) * n(k - 1);
    }
    s.birth_breakage(i - 1) = bb;
    double db = 0.0;
    for (int j = 1; j <= S; ++j)  // [Kellogg2023, Eq. (12)]
      db += (1.0 + kd(i, j)) * alpha(i - 1, j - 1) * n(i - 1) * n(j - 1);
    s.death_breakage(i - 1) = db;
  }
  // [Kellogg2023, Eq. (8)] homogeneous: dn_i/dt = B_a - D_a + B_b - D_b
  s.dndt = s.birth_aggregation - s.death_aggregation + s.birth_breakage - s.death_breakage;
  return s;
}

PairEvents pair_event_rates(const Eigen::VectorXd& n, const Eigen::MatrixXd& beta, const Eigen::MatrixXd& alpha) {
  const int S = static_cast<int>(n.size());
  PairEvents ev{Eigen::MatrixXd::Zero(S, S), Eigen::MatrixXd::Zero(S, S)};
  for (int j = 0; j < S; ++j)
    for (int k = j; k < S; ++k) {
      if ((j + 1) + (k + 1) <= S) ev.aggregation(j, k) = beta(j, k) * n(j) * n(k);  // [Eqs. (9)-(10), (15)]
      ev.breakage(j, k) = alpha(j, k) * n(j) * n(k);                                // [Eqs. (11)-(12), (16)]
    }
  return ev;
}

Eigen::VectorXd dndt_from_events(const PairEvents& ev) {
  const int S = static_cast<int>(ev.aggregation.rows());
  Eigen::VectorXd d = Eigen::VectorXd::Zero(S);
  for (int j = 0; j < S; ++j)
    for (int k = j; k < S; ++k) {
      const double a = ev.aggregation(j, k);
      if (a != 0.0) {
        d(j) -= a;
        d(k) -= a;
        d(j + k + 1) += a;  // size (j+1)+(k+1) has index j+k+1
      }
      const double b = ev.breakage(j, k);
      if (b != 0.0) {
        d(j) -= b;
        d(k) -= b;
        d(0) += b * static_cast<double>(j + k + 2);  // Eq. (14): all fragments are singlets
      }
    }
  return d;
}

double primary_number_density(const Eigen::VectorXd& n) {
  double m = 0.0;
  for (int i = 0; i < n.size(); ++i) m += static_cast<double>(i + 1) * n(i);
  return m;
}

double smoluchowski_constant_kernel(int size, double n0, double kernel_m3_s, double t_s) {
  require_in_range("smoluchowski.size", size, Range::at_least(1));
  require_in_range("smoluchowski.n0", n0, Range::positive(), "1/m^3");
  require_in_range("smoluchowski.kernel", kernel_m3_s, Range::non_negative(), "m^3/s");
  require_in_range("smoluchowski.t", t_s, Range::non_negative(), "s");
  const double half_tau = 0.5 * kernel_m3_s * n0 * t_s;  // tau/2, tau = K N0 t
  return n0 * std::pow(half_tau, size - 1) / std::pow(1.0 + half_tau, size + 1);  // [Smoluchowski1917]
}

Eigen::VectorXd singlet_breakage_exact(const Eigen::VectorXd& n0, double alpha_m3_s, double t_s) {
  require_in_range("singlet_breakage.n1(0)", n0(0), Range::positive(), "1/m^3");
  require_in_range("singlet_breakage.alpha", alpha_m3_s, Range::non_negative(), "m^3/s");
  const double M = primary_number_density(n0);
  const double e = std::exp(alpha_m3_s * M * t_s);
  const double denom = n0(0) * e + M - n0(0);  // = M exp(alpha * int_0^t n_1 dt')
  Eigen::VectorXd n(n0.size());
  n(0) = M * n0(0) * e / denom;  // logistic law, docs/theory-riser.md
  for (int i = 1; i < n0.size(); ++i) n(i) = n0(i) * M / denom;
  return n;
}

}  // namespace cohbench::continuum
