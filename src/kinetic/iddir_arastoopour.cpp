#include "kinetic/iddir_arastoopour.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_hyperg.h>

#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"
#include "kinetic/radial_distribution.h"

namespace cohbench::kinetic {

namespace {
using constants::kPi;
const double kSqrtPi = std::sqrt(kPi);

/// One R-series: R = pref/(A^a D^b) (1 + k1 x + k2 x^2 + ...), x = B^2/(A D).
struct RSpec {
  double pref;        ///< leading coefficient as printed
  double a, b;        ///< powers of A and D in the leading term
  bool odd;           ///< odd series (multiplies B): k_n = 4^n (a)_n (b)_n/(2n+1)!
  double printed_k1;  ///< printed B^2 coefficient / pref
  double printed_k2;  ///< printed B^4 coefficient / pref
};
// [Kellogg2023, App. B] R0..R10 as printed (coefficients divided by the leading one).
constexpr RSpec kR[11] = {
    {1.0, 1.5, 2.5, false, 15.0 / 2.0, 175.0 / 8.0},            // R0
    {1.0, 1.5, 3.0, false, 9.0, 30.0 / 2.0},                    // R1 (rule: 30)
    {0.5, 1.5, 2.0, false, 3.0 / 0.5, (15.0 / 2.0) / 0.5},      // R2
    {1.0, 1.5, 3.5, false, 21.0 / 2.0, 315.0 / 8.0},            // R3
    {3.0, 2.5, 3.5, true, (35.0 / 2.0) / 3.0, (441.0 / 8.0) / 3.0},  // R4
    {1.0, 2.5, 3.0, true, 5.0, 14.0},                           // R5
    {1.0, 3.5, 3.0, true, 7.0, 126.0 / 5.0},                    // R6
    {1.5, 2.5, 4.0, true, 10.0 / 1.5, 35.0 / 1.5},              // R7
    {0.5, 1.5, 4.0, false, 6.0 / 0.5, 25.0 / 0.5},              // R8
    {1.0, 2.5, 3.0, false, 15.0, 70.0},                         // R9
    {1.0, 2.5, 2.5, false, 25.0 / 2.0, 1225.0 / 24.0},          // R10
};
constexpr int kR1 = 1;
constexpr double kR1RuleK2 = 30.0;

/// Rule coefficient k_n (k_0 = 1).
double rule_k(const RSpec& s, int n) {
  double k = 1.0;
  for (int m = 1; m <= n; ++m) {
    const double den = s.odd ? (2.0 * m) * (2.0 * m + 1.0) : (2.0 * m - 1.0) * (2.0 * m);
    k *= 4.0 * (s.a + m - 1.0) * (s.b + m - 1.0) / den;
  }
  return k;
}

void check_abd(double A, double B, double D) {
  require_in_range("A_ij", A, Range::positive(), "kg/J");
  require_in_range("D_ij", D, Range::positive(), "kg/J");
  require(std::isfinite(B), "B_ij", format_number(B), "must be finite");
  require(B * B < A * D, "B_ij^2/(A_ij D_ij)", format_number(B * B / (A * D)), "must be < 1");
}

double pair_lead(const RSpec& s, double A, double D) { return s.pref / (std::pow(A, s.a) * std::pow(D, s.b)); }

Eigen::Matrix3d deviatoric_sym(const Eigen::Matrix3d& g) {
  return 0.5 * (g + g.transpose()) - (g.trace() / 3.0) * Eigen::Matrix3d::Identity();
}
}  // namespace

void validate(const IaSpecies& s, int index) {
  const std::string p = "IaSpecies[" + std::to_string(index) + "].";
  require_in_range(p + "d", s.d, Range::positive(), "m");
  require_in_range(p + "m", s.m, Range::positive(), "kg");
  require_in_range(p + "n", s.n, Range::non_negative(), "1/m^3");
  require_in_range(p + "T", s.T, Range::positive(), "J");
}

IaPairParams ia_pair_params(const IaSpecies& i, const IaSpecies& j) {
  validate(i, 0);
  validate(j, 1);
  IaPairParams p;
  p.m0 = i.m + j.m;                                                          // [Kellogg2023, App. B]
  p.d_ij = 0.5 * (i.d + j.d);                                                // [Kellogg2023, App. B]
  p.A = (i.m * j.T + j.m * i.T) / (2.0 * i.T * j.T);                         // A_ij
  p.B = i.m * j.m * (j.T - i.T) / (2.0 * p.m0 * i.T * j.T);                  // B_ij
  p.D = i.m * j.m * (j.m * j.T + i.m * i.T) / (2.0 * p.m0 * p.m0 * i.T * j.T);  // D_ij
  p.x = p.B * p.B / (p.A * p.D);
  return p;
}

std::array<double, 11> r_series(double A, double B, double D, const RSeriesOptions& opt) {
  check_abd(A, B, D);
  const double x = B * B / (A * D);
  std::array<double, 11> r{};
  for (int k = 0; k < 11; ++k) {
    const RSpec& s = kR[k];
    const double lead = pair_lead(s, A, D);
    switch (opt.mode) {
      case RSeriesMode::Printed:  // [Kellogg2023, App. B] truncated after B^4 as printed
        r[k] = lead * (1.0 + s.printed_k1 * x + s.printed_k2 * x * x);
        break;
      case RSeriesMode::PrintedR1Rule:
        r[k] = lead * (1.0 + s.printed_k1 * x + (k == kR1 ? kR1RuleK2 : s.printed_k2) * x * x);
        break;
      case RSeriesMode::Terms: {
        require_in_range("RSeriesOptions.terms", opt.terms, Range::closed(1, 200));
        double sum = 0, xn = 1;
        for (int n = 0; n < opt.terms; ++n, xn *= x) sum += rule_k(s, n) * xn;
        r[k] = lead * sum;
        break;
      }
      case RSeriesMode::Exact: {
        // sum_n k_n x^n = 2F1(a, b; c; x), c = 1/2 (even) or 3/2 (odd) (rule above)
        gsl_sf_result res;
        gsl_error_handler_t* old = gsl_set_error_handler_off();
        const int st = gsl_sf_hyperg_2F1_e(s.a, s.b, s.odd ? 1.5 : 0.5, x, &res);
        gsl_set_error_handler(old);
        if (st != GSL_SUCCESS)
          throw NumericalFailure("r_series: 2F1 failed for R" + std::to_string(k) + " at x = " + format_number(x));
        r[k] = lead * res.val;
        break;
      }
      default:
        throw InvalidParameter("RSeriesOptions.mode: unknown value");
    }
  }
  return r;
}

std::array<double, 11> r_series_next_term(double A, double B, double D) {
  check_abd(A, B, D);
  const double x = B * B / (A * D);
  std::array<double, 11> t{};
  for (int k = 0; k < 11; ++k) t[k] = pair_lead(kR[k], A, D) * rule_k(kR[k], 3) * x * x * x;
  return t;
}

double ia_prefactor(const IaSpecies& i, const IaSpecies& j, double g_ij) {
  require_in_range("g_ij", g_ij, Range::positive());
  const double m0 = i.m + j.m;
  const double mm_tt = (i.m / i.T) * (j.m / j.T);  // m_i m_j/(T_i T_j) = 1/(theta_i theta_j)
  return mm_tt * std::sqrt(mm_tt) * (i.m * j.m / m0) * i.n * j.n * g_ij;  // [Kellogg2023, App. B]
}

double ia_kinetic_pressure(const IaSpecies& i) {
  validate(i, 0);
  return i.n * i.T;  // [Kellogg2023, App. B] rho_i eps_i T_i/m_i = n_i T_i
}

namespace {
struct PairEval {
  IaPairParams p;
  std::array<double, 11> R;
  double K;  // ia_prefactor
};
PairEval eval_pair(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij, const RSeriesOptions& opt) {
  require_in_range("e_ij", e_ij, Range::closed(0.0, 1.0));
  PairEval e;
  e.p = ia_pair_params(i, j);
  e.R = r_series(e.p.A, e.p.B, e.p.D, opt);
  e.K = ia_prefactor(i, j, g_ij);
  return e;
}
}  // namespace

double ia_collisional_pressure(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                               const RSeriesOptions& opt) {
  const PairEval e = eval_pair(i, j, g_ij, e_ij, opt);
  const double d = e.p.d_ij;
  return d * d * d / 48.0 * e.K * (1.0 + e_ij) * kPi * e.R[0];  // [Kellogg2023, App. B] (d^3 erratum)
}

double ia_drag_coefficient(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                           const RSeriesOptions& opt) {
  const PairEval e = eval_pair(i, j, g_ij, e_ij, opt);
  const double d = e.p.d_ij;
  return d * d / 4.0 * e.K * (1.0 + e_ij) * kSqrtPi * e.R[2];  // [Kellogg2023, App. B] F_D, sqrt(pi) R2 term
}

double ia_energy_exchange(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                          const RSeriesOptions& opt) {
  const PairEval e = eval_pair(i, j, g_ij, e_ij, opt);
  const double d = e.p.d_ij;
  // [Kellogg2023, App. B] N_ij, gradient-free terms
  const double brace = e.p.B * kSqrtPi * e.R[5] + (e_ij - 1.0) * (j.m / e.p.m0) * (kSqrtPi / 6.0) * e.R[1];
  return 0.75 * d * d * (e_ij + 1.0) * e.K * brace;
}

Eigen::Matrix3d ia_collisional_pressure_tensor(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                                               const IaGradients& gr, const RSeriesOptions& opt) {
  const PairEval e = eval_pair(i, j, g_ij, e_ij, opt);
  const double d = e.p.d_ij;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d shear = 1.2 * (deviatoric_sym(gr.grad_v_j) / j.T + deviatoric_sym(gr.grad_v_i) / i.T);
  const double div = gr.grad_v_j.trace() / j.T + gr.grad_v_i.trace() / i.T;
  // [Kellogg2023, App. B] P_c,ij (d^3 erratum)
  const Eigen::Matrix3d bracket =
      kPi * e.R[0] * I - kSqrtPi * d * (i.m * j.m / e.p.m0) / 3.0 * (shear + div * I) * e.R[1];
  return d * d * d / 48.0 * e.K * (1.0 + e_ij) * bracket;
}

Eigen::Vector3d ia_drag_force(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                              const IaGradients& gr, const RSeriesOptions& opt) {
  const PairEval e = eval_pair(i, j, g_ij, e_ij, opt);
  const double d = e.p.d_ij, m0 = e.p.m0;
  require(i.n > 0 && j.n > 0, "n_i, n_j", format_number(i.n) + ", " + format_number(j.n),
          "must be > 0 for the gradient of ln(n_j/n_i)");
  const Eigen::Vector3d grad_ln_n = gr.grad_n_j / j.n - gr.grad_n_i / i.n;   // grad ln(n_j/n_i)
  const Eigen::Vector3d grad_ln_T = gr.grad_T_i / i.T - gr.grad_T_j / j.T;   // grad ln(T_i/T_j)
  const Eigen::Vector3d mgt = j.m * gr.grad_T_j / (j.T * j.T) - i.m * gr.grad_T_i / (i.T * i.T);
  const Eigen::Vector3d gt = gr.grad_T_j / (j.T * j.T) - gr.grad_T_i / (i.T * i.T);
  const double mm = i.m * j.m;
  // [Kellogg2023, App. B] F_D,ij
  const Eigen::Vector3d brace = kSqrtPi * e.R[2] * (gr.v_j - gr.v_i) +
                                d * kPi / 12.0 * e.R[0] * (grad_ln_n - 1.5 * grad_ln_T) +
                                d * kPi / 16.0 *
                                    (mgt * e.R[10] + 5.0 * mm / (192.0 * m0 * m0) * mgt * e.R[3] +
                                     5.0 * mm / (96.0 * m0) * e.p.B * gt * e.R[4]);
  return d * d / 4.0 * e.K * (1.0 + e_ij) * brace;
}

double ia_energy_exchange_full(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                               const IaGradients& gr, const RSeriesOptions& opt) {
  const PairEval e = eval_pair(i, j, g_ij, e_ij, opt);
  const double d = e.p.d_ij, m0 = e.p.m0, B = e.p.B;
  const double div_i = gr.grad_v_i.trace(), div_j = gr.grad_v_j.trace();
  const double mdiv = j.m * div_j / j.T - i.m * div_i / i.T;
  const double tdiv = div_j / j.T - div_i / i.T;
  const double mm = i.m * j.m;
  // [Kellogg2023, App. B] N_ij (B_ip, d_ip read as B_ij, d_ij: erratum)
  const double brace =
      B * kSqrtPi * e.R[5] + 3.0 * d * kPi / 40.0 * mdiv * e.R[10] + B * d * kPi / 4.0 * (mm / m0) * tdiv * e.R[4] +
      (e_ij - 1.0) * (j.m / m0) *
          (kSqrtPi / 6.0 * e.R[1] + B * d * kPi / 16.0 * mdiv * e.R[4] - d * kPi / 48.0 * (mm / m0) * tdiv * e.R[3]);
  return 0.75 * d * d * (e_ij + 1.0) * e.K * brace;
}

Eigen::Vector3d ia_collisional_heat_flux(const IaSpecies& i, const IaSpecies& j, double g_ij, double e_ij,
                                         const IaGradients& gr, const RSeriesOptions& opt) {
  const PairEval e = eval_pair(i, j, g_ij, e_ij, opt);
  const double d = e.p.d_ij, m0 = e.p.m0, B = e.p.B;
  require(i.n > 0 && j.n > 0, "n_i, n_j", format_number(i.n) + ", " + format_number(j.n),
          "must be > 0 for the gradient of ln(n_j/n_i)");
  const Eigen::Vector3d dn = (gr.grad_n_j / j.n - gr.grad_n_i / i.n) + 1.5 * (gr.grad_T_i / i.T - gr.grad_T_j / j.T);
  const Eigen::Vector3d mgt = j.m * gr.grad_T_j / (j.T * j.T) - i.m * gr.grad_T_i / (i.T * i.T);
  const Eigen::Vector3d gt_minus = gr.grad_T_j / (j.T * j.T) - gr.grad_T_i / (i.T * i.T);
  const Eigen::Vector3d gt_plus = gr.grad_T_j / (j.T * j.T) + gr.grad_T_i / (i.T * i.T);
  const double mm = i.m * j.m;
  // [Kellogg2023, App. B] q_c,ij (grad ln(T_i/T_j) restored: erratum)
  const Eigen::Vector3d first = d * kSqrtPi / 16.0 *
                                (B * dn * e.R[5] + B / 8.0 * mgt * e.R[6] + B * mm / (m0 * m0) * mgt * e.R[7] +
                                 mm / (2.0 * m0) * gt_minus * e.R[9]);
  const Eigen::Vector3d second =
      i.m / (8.0 * m0) * (1.0 - e_ij) *
      (d * kPi / 6.0 * dn * e.R[1] + 0.3 * kPi * (gr.v_i - gr.v_j) * e.R[0] + d * kSqrtPi / 8.0 * mgt * e.R[9] +
       d * kSqrtPi / 2.0 * (i.m * i.m / (m0 * m0)) * mgt * e.R[8] + d * kSqrtPi * B * (mm / m0) * gt_plus * e.R[7]);
  // prefactor d^3 (m_i m_j/(2 m0)) ... = d^3/2 * ia_prefactor
  return d * d * d / 2.0 * (1.0 + e_ij) * e.K * (first + second);
}

IaHomogeneous ia_homogeneous(const std::vector<IaSpecies>& sizes, const std::vector<std::vector<double>>& e_ij,
                             const RSeriesOptions& opt) {
  const std::size_t S = sizes.size();
  require(S >= 1, "IA sizes", std::to_string(S), "at least one size is needed");
  require(e_ij.size() == S, "e_ij rows", std::to_string(e_ij.size()), "must equal the number of sizes");
  std::vector<double> d(S), eps(S);
  for (std::size_t k = 0; k < S; ++k) {
    validate(sizes[k], static_cast<int>(k));
    require(e_ij[k].size() == S, "e_ij columns", std::to_string(e_ij[k].size()), "must equal the number of sizes");
    d[k] = sizes[k].d;
    eps[k] = sizes[k].n * kPi * d[k] * d[k] * d[k] / 6.0;
  }
  IaHomogeneous h;
  h.g0 = lebowitz_g0_matrix(d, eps);  // [Kellogg2023, App. B] (eps_g = 1 - sum eps: erratum)
  auto zero = std::vector<std::vector<double>>(S, std::vector<double>(S, 0.0));
  h.drag_coefficient = h.N = h.collisional_pressure = h.truncation_x = zero;
  h.kinetic_pressure.resize(S);
  for (std::size_t a = 0; a < S; ++a) {
    h.kinetic_pressure[a] = ia_kinetic_pressure(sizes[a]);
    for (std::size_t b = 0; b < S; ++b) {
      const double e = e_ij[a][b];
      h.drag_coefficient[a][b] = ia_drag_coefficient(sizes[a], sizes[b], h.g0[a][b], e, opt);
      h.N[a][b] = ia_energy_exchange(sizes[a], sizes[b], h.g0[a][b], e, opt);
      h.collisional_pressure[a][b] = ia_collisional_pressure(sizes[a], sizes[b], h.g0[a][b], e, opt);
      h.truncation_x[a][b] = ia_pair_params(sizes[a], sizes[b]).x;
    }
  }
  return h;
}

}  // namespace cohbench::kinetic
