// V-MMS-001 — method of manufactured solutions on the full riser ODE system (S = 3, every term
// on: aggregation, breakage, births/deaths carrying momentum and energy, IA drag and N_ij, BSO
// gas drag, gravity, dP/H). Manufactured n_i(t), u_i(t), theta_i(t), u_g(t); forcing
// s(t) = dz*/dt - f(z*(t)) with dz*/dt derived analytically (product rule) and re-derived
// independently by a 4th-order central difference of z*(t). Observed orders of the fixed-step
// Euler (1) and RK4 (4) over 4 levels (ratio 2); error vs tolerance of dopri5 and msbdf.
// The forcing calls the riser's own right-hand side, so those checks verify the steppers; the
// right-hand side itself is checked against an independently written one (Eqs. 20, 27-28 with
// App. A coded in verification/references/app_a_drag.h) at several states with collisions off.
//
// Run: cohbench verify --filter V-MMS-001
#include <cmath>

#include "../references/app_a_drag.h"
#include "continuum/riser_solver.h"
#include "core/table.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::continuum;

namespace {
constexpr double kOrderTolEuler = 0.1;  // asymptotic levels, smooth solution
constexpr double kOrderTolRk4 = 0.3;    // RK4 pre-asymptotic at the coarsest level
constexpr double kMinSlope = 0.75;   // measured 0.83 (msbdf), 0.98 (dopri5)
constexpr double kDerivTol = 1e-6;      // FD4 with h = 1e-5 s: truncation ~(omega h)^4, round-off ~1e-16/h
constexpr int S = 3;
constexpr double kPeriod = 0.05;  // [s]
constexpr double kEnd = 0.02;     // [s]

/// The manufactured solution and its derivative share these constants (deal.II SolutionBase).
struct Manufactured {
  double c[S] = {0.5, 0.15, 0.4 / 3.0};  // n_k / N0 mean values (sum k c_k = 1)
  double w = 2 * M_PI / kPeriod;
  double n(int k, double t) const { return c[k] * (1 + 0.1 * std::sin(w * t + k)); }
  double dn(int k, double t) const { return c[k] * 0.1 * w * std::cos(w * t + k); }
  double u(int k, double t) const { return 0.1 * std::sin(w * t + 0.5 * k) - 0.05 * k; }
  double du(int k, double t) const { return 0.1 * w * std::cos(w * t + 0.5 * k); }
  double th(int k, double t) const { return 1e-3 * (1 + 0.3 * std::cos(w * t + k)); }
  double dth(int k, double t) const { return -1e-3 * 0.3 * w * std::sin(w * t + k); }
  double ug(double t) const { return 0.3 + 0.05 * std::cos(w * t); }
  double dug(double t) const { return -0.05 * w * std::sin(w * t); }
  std::vector<double> z(double t) const {
    std::vector<double> s(3 * S + 1);
    for (int k = 0; k < S; ++k) {
      s[k] = n(k, t);
      s[S + k] = (k + 1) * n(k, t) * u(k, t);
      s[2 * S + k] = (k + 1) * n(k, t) * th(k, t);
    }
    s[3 * S] = ug(t);
    return s;
  }
  std::vector<double> dz(double t) const {  // product rule
    std::vector<double> s(3 * S + 1);
    for (int k = 0; k < S; ++k) {
      s[k] = dn(k, t);
      s[S + k] = (k + 1) * (dn(k, t) * u(k, t) + n(k, t) * du(k, t));
      s[2 * S + k] = (k + 1) * (dn(k, t) * th(k, t) + n(k, t) * dth(k, t));
    }
    s[3 * S] = dug(t);
    return s;
  }
  double scale(int idx) const {  // amplitude of each component, for the error norm
    const int k = idx % S;
    if (idx == 3 * S) return 0.3;
    if (idx < S) return c[k];
    if (idx < 2 * S) return (k + 1) * c[k] * 0.15;
    return (k + 1) * c[k] * 1e-3;
  }
};

/// The homogeneous riser's right-hand side with aggregation, breakage, solid-solid drag and N_ij
/// off, written from the paper independently of src/continuum: for size k (d_k = d_1 k^{1/3},
/// m_k = k m_1, eps_k = k n_k v_1), Eq. 20: d(n_k m_k u_k)/dt = eps_k dP/H - n_k m_k g +
/// K_g,k (u_g - u_k); Eq. 21: d(n_k T_k)/dt = 0; Eqs. 27-28: eps_g rho_g du_g/dt = eps_g dP/H -
/// eps_g rho_g g - sum_k K_g,k (u_g - u_k), with dP/H = g (rho_s eps_s + rho_g eps_g) the weight of
/// the suspension. State as RiserRhs: z_k = n_k/N0, z_{S+k} = k z_k u_k, z_{2S+k} = k z_k theta_k,
/// z_{3S} = u_g (N0 = eps_s/v_1). Returns dz/dt and, per component, the sum of the absolute sizes
/// of its terms (the scale a discrepancy is measured against).
void independent_rhs(const RiserParams& p, const std::vector<double>& z, std::vector<double>& dz,
                     std::vector<double>& size) {
  const double v1 = M_PI * p.d1 * p.d1 * p.d1 / 6.0, m1 = p.rho_s * v1, n0 = p.eps_s / v1;
  const double eps_g = 1.0 - p.eps_s, g = p.gravity;
  const double dpdh = g * (p.rho_s * p.eps_s + p.rho_g * eps_g);
  const double ug = z[3 * S];
  dz.assign(z.size(), 0.0);
  size.assign(z.size(), 0.0);
  double gas_drag = 0, gas_drag_size = 0;
  for (int k = 0; k < S; ++k) {
    const double i = k + 1.0;
    const double n = z[k] * n0, u = z[S + k] / (i * z[k]), d = p.d1 * std::cbrt(i), m = i * m1, eps = i * z[k] * p.eps_s;
    const double re = reference::app_a_reynolds(p.rho_g, p.mu_g, p.eps_s, ug - u, d);
    const double K = reference::app_a_volumetric(p.mu_g, p.eps_s, eps, d, reference::app_a_F(p.eps_s, re));
    const double terms[3] = {eps * dpdh, -n * m * g, K * (ug - u)};
    dz[S + k] = (terms[0] + terms[1] + terms[2]) / (n0 * m1);
    size[S + k] = (std::fabs(terms[0]) + std::fabs(terms[1]) + std::fabs(terms[2])) / (n0 * m1);
    gas_drag += K * (ug - u);
    gas_drag_size += std::fabs(K * (ug - u));
  }
  dz[3 * S] = (eps_g * dpdh - eps_g * p.rho_g * g - gas_drag) / (eps_g * p.rho_g);
  size[3 * S] = (eps_g * dpdh + eps_g * p.rho_g * g + gas_drag_size) / (eps_g * p.rho_g);
  for (int k = 0; k < S; ++k) size[k] = size[2 * S + k] = size[S + k];  // terms that must vanish
}

double error_norm(const Manufactured& m, const std::vector<double>& z, double t) {
  const std::vector<double> ex = m.z(t);
  double e = 0;
  for (std::size_t i = 0; i < z.size(); ++i) e = std::max(e, std::abs(z[i] - ex[i]) / m.scale(static_cast<int>(i)));
  return e;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_MMS_001, "V-MMS-001", "manufactured solution of the full riser ODEs: orders and tolerances") {
  CaseResult r;
  const Manufactured m;
  RiserParams p;
  p.sizes = S;
  p.eps_s = 0.015;
  const ContinuumInputs in =
      read_continuum_inputs(std::string(COHBENCH_SOURCE_DIR) + "/reference-data/sample-continuum-inputs.csv", S);
  const RiserRhs plain(p, in);
  RiserRhs forced = plain;
  forced.forcing = [plain, m](double t, double* s) {
    const std::vector<double> zs = m.z(t), dzs = m.dz(t);
    std::vector<double> f(zs.size());
    plain(zs.data(), f.data(), t);
    for (std::size_t i = 0; i < zs.size(); ++i) s[i] = dzs[i] - f[i];
  };
  // 0. The right-hand side against the independent one, collisions off, at the manufactured states
  // of four times and on both sides of the drag's branch switch at phi = 0.01.
  {
    double worst = 0;
    for (double eps_s : {0.0075, 0.015, 0.03}) {
      RiserParams q = p;
      q.eps_s = eps_s;
      q.aggregation = q.breakage = q.solid_drag = q.collisional_energy = false;
      const RiserRhs rhs(q, in);
      for (double tt : {0.0, 0.007, 0.013, 0.02}) {
        const std::vector<double> zs = m.z(tt);
        std::vector<double> a(zs.size()), b, size;
        rhs(zs.data(), a.data(), tt);
        independent_rhs(q, zs, b, size);
        for (std::size_t i = 0; i < zs.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / size[i]);
      }
    }
    r.add(check_le("rhs vs independent Eqs. 20, 27-28 + App. A (collisions off), max |diff| / term size", worst, 1e-9,
                   "same equations written twice: rounding, and the empty-size weight 1e-12"));
  }
  // 1. Re-derivation of dz*/dt by a 4th-order central difference.
  double worst_d = 0;
  const double h = 1e-5;
  for (double t : {0.0, 0.007, 0.013, 0.02}) {
    const auto a = m.dz(t), zp1 = m.z(t + h), zm1 = m.z(t - h), zp2 = m.z(t + 2 * h), zm2 = m.z(t - 2 * h);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double fd = (-zp2[i] + 8 * zp1[i] - 8 * zm1[i] + zm2[i]) / (12 * h);
      worst_d = std::max(worst_d, std::abs(fd - a[i]) / (m.scale(static_cast<int>(i)) * m.w));
    }
  }
  r.add(check_le("dz*/dt analytic vs FD4 re-derivation (relative to amplitude*omega)", worst_d, kDerivTol,
                 "FD4, h = 1e-5 s"));
  // 2. Fixed-step orders.
  Table t;
  t.add_column("stepper", "-");
  t.add_column("level", "-");
  t.add_column("h_s", "s");
  t.add_column("error", "-");
  t.add_column("observed_order", "-");
  for (auto [st, n0, expected, tol] : {std::tuple{Stepper::Euler, 100L, 1.0, kOrderTolEuler},
                                       std::tuple{Stepper::Rk4, 10L, 4.0, kOrderTolRk4}}) {
    double prev = 0, order = 0;
    for (int l = 0; l < 4; ++l) {
      const long N = n0 << l;
      std::vector<double> z = m.z(0.0);
      integrate_fixed(forced, st, z, 0.0, kEnd, N);
      const double e = error_norm(m, z, kEnd);
      order = l > 0 ? std::log2(prev / e) : 0.0;
      t.add_text_row({to_string(st), std::to_string(l), format_number(kEnd / N), format_number(e), l > 0 ? format_number(order) : ""});
      prev = e;
    }
    r.add(check_order(std::string("observed order ") + to_string(st) + " (finest pair)", order, expected, tol,
                      "4 levels, ratio 2, smooth manufactured solution"));
  }
  // 3. Adaptive: error vs tolerance.
  for (Stepper st : {Stepper::Dopri5, Stepper::Msbdf}) {
    double e_loose = 0, e_tight = 0;
    for (double tol : {1e-6, 1e-8, 1e-10}) {
      std::vector<double> z = m.z(0.0);
      double dt = 1e-5;
      const IntegrationStats s = integrate_adaptive(forced, st, tol, tol, z, 0.0, kEnd, dt);
      const double e = error_norm(m, z, kEnd);
      t.add_text_row({to_string(st), "tol=" + format_number(tol), "", format_number(e), std::to_string(s.rhs_evals) + " evals"});
      if (tol == 1e-6) e_loose = e;
      if (tol == 1e-10) e_tight = e;
    }
    // Tolerance proportionality: error ~ C tol^k with k near 1 for a well-behaved controller.
    const double slope = std::log10(e_loose / std::max(e_tight, 1e-300)) / 4.0;
    r.add(check_ge(std::string(to_string(st)) + ": slope d log(error)/d log(tol), tol 1e-6 -> 1e-10", slope, kMinSlope,
                   "error must fall (nearly) in proportion to the tolerance"));
    r.notes.push_back(std::string(to_string(st)) + ": global error at tol 1e-10 = " + format_number(e_tight));
    if (st == Stepper::Dopri5)
      r.add(check_le("dopri5: error at tol 1e-10", e_tight, 1e-7, "global error <~ 1e3 x local tolerance"));
  }
  t.stamp_provenance("cohbench verify --filter V-MMS-001");
  t.write(ctx.out_dir / "V-MMS-001.csv");
  r.csv_files.push_back(ctx.out_dir / "V-MMS-001.csv");
  return r;
}
