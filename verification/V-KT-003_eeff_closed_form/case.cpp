// V-KT-003 — <e_eff> closed form e_int z e^z [K1(z) - K0(z)] against GSL adaptive quadrature over
// ten decades of z, the (1,1) lower-limit reading, and the hard cases of psi and <e_eff>
// (v_crit -> 0, theta -> 1e-12 m^2/s^2, e_int = 0.999999 and 1).
//
// Run: cohbench verify --filter V-KT-003
// Expected: closed form = quadrature to 1e-11 relative for 1e-5 <= z <= 1e5; asymptotes
// <e_eff> -> e_int (z -> 0), e_int sqrt(pi/(8z)) (z -> inf); psi finite with log psi_b exact.
#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/table.h"
#include "core/validate.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/effective_restitution.h"
#include "kinetic/success_factors.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::kinetic;

namespace {
constexpr double kQuadTol = 1e-11;   // QAGIU target 1e-12 on a smooth integrand
constexpr double kAsymTol = 1e-13;   // two-term asymptote; omitted term O(1/z^2) at z = 3e8
constexpr double kUlp = 1e-15;       // a few ulps
}  // namespace

COHBENCH_VERIFICATION_CASE(V_KT_003, "V-KT-003", "<e_eff>: closed form vs quadrature over ten decades, hard cases") {
  CaseResult r;
  Table t;
  for (const char* c : {"z", "closed", "quadrature", "rel_error", "quad_abs_err_estimate"}) t.add_column(c, "-");
  const int per_decade = ctx.depth == Depth::Quick ? 4 : 20;
  const double s2 = 2e-4, e = 0.9;
  double worst = 0, worst_z = 0;
  for (int k = 0; k <= 10 * per_decade; ++k) {
    const double z = std::pow(10.0, -5.0 + static_cast<double>(k) / per_decade);
    const double vc = std::sqrt(4 * z * s2);
    double err = 0;
    const double c = mean_e_eff(vc, s2, e), q = mean_e_eff_quadrature(vc, s2, e, vc, &err);
    const double rel = std::abs(c - q) / q;
    if (rel > worst) worst = rel, worst_z = z;
    t.add_row({z, c, q, rel, err});
  }
  r.add(check_le("max |closed - quadrature|/quadrature, z in [1e-5, 1e5] (worst at z = " + format_number(worst_z) + ")",
                 worst, kQuadTol, "QAGIU at 1e-12 relative"));
  // (1,1) reading: lower limit below and above v_c
  for (double L : {0.0, 0.01, 0.03}) {
    const double vc = 0.02;
    r.add(check_rel("singlet reading L = " + format_number(L) + " m/s: combined vs quadrature",
                    mean_e_eff(vc, s2, e, L), mean_e_eff_quadrature(vc, s2, e, L), kQuadTol, 0.0, "QAGIU at 1e-12"));
  }
  // Asymptotics
  r.add(check_rel("v_crit = 0: <e_eff> = e_int", mean_e_eff(0.0, s2, e), e, kUlp, 0.0, "z = 0 exactly"));
  r.add(check_rel("z = 1e-12: <e_eff> -> e_int", mean_e_eff(std::sqrt(4e-12 * s2), s2, e), e, 1e-9, 0.0,
                  "G(z) = 1 - O(z ln z)"));
  const double s2_cold = relative_velocity_variance(1e-12, 3, 1e-12, 3);
  const double zc = eeff_z(0.05, s2_cold);
  // two-term asymptote by hand: G = sqrt(pi/(8z)) (1 - 3/(8z) + O(z^-2)) (A&S 9.7.2 with nu = 0, 1)
  r.add(check_rel("theta = 1e-12: <e_eff> vs e_int sqrt(pi/(8z)) (1 - 3/(8z)) (z = " + format_number(zc) + ")",
                  mean_e_eff(0.05, s2_cold, e), e * std::sqrt(constants::kPi / (8 * zc)) * (1 - 3 / (8 * zc)), kAsymTol, 0.0,
                  "omitted O(z^-2) ~ 1e-17, rounding ~1e-15"));
  r.add(check_true("e_int = 1: <e_eff> finite and = G(z)", std::isfinite(mean_e_eff(0.02, s2, 1.0)) &&
                                                               mean_e_eff(0.02, s2, 1.0) == eeff_shape(eeff_z(0.02, s2)),
                   "Eq. 23 with Eq. 25 substituted stays finite at e_int = 1"));
  r.add(check_rel("e_int = 0.999999: <e_eff>/<e_eff>(1) = e_int", mean_e_eff(0.02, s2, 0.999999) / mean_e_eff(0.02, s2, 1.0),
                  0.999999, kUlp, 0.0, "linear in e_int"));
  // psi hard cases
  r.add(check_true("theta = 1e-12: psi_a = 1, psi_b = 0, log psi_b finite",
                   psi_agglomeration(0.05, s2_cold) == 1.0 && psi_breakage(0.05, s2_cold) == 0.0 &&
                       std::isfinite(log_psi_breakage(0.05, s2_cold)),
                   "log space never underflows"));
  r.add(check_rel("log psi_b at theta = 1e-12", log_psi_breakage(0.05, s2_cold), -0.0025 / (2 * s2_cold), kUlp, 0.0, "exact"));
  r.add(check_rel("v_crit = 1e-12 m/s: psi_a = x (expm1)", psi_agglomeration(1e-12, s2), 1e-24 / (2 * s2), 1e-12, 0.0,
                  "1 - exp(-x) would be 0"));
  r.add(check_rel("round trip v_crit from log psi_b at theta = 1e-12", v_crit_from_log_psi_breakage(log_psi_breakage(0.05, s2_cold), s2_cold),
                  0.05, kUlp, 0.0, "log1p/sqrt"));
  t.stamp_provenance("cohbench verify --filter V-KT-003");
  const auto path = ctx.out_dir / "V-KT-003.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
