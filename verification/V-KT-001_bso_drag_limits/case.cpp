// V-KT-001 — BSO/Hill-Koch-Ladd drag (Kellogg et al. 2023 App. A, ERRATA): Stokes limit,
// continuity where the law is continuous, and the size of its designed jump at phi = 0.01.
//
// Run: cohbench verify --filter V-KT-001
// Expected: F(phi -> 0, Re -> 0) = 1; F continuous in Re at both transition Reynolds numbers
// (to 1e-9 relative); continuous in phi at 0.0953 (F3), 0.1 (F1), 0.4 (w) to the precision of the
// printed 4-digit coefficients; the jump at phi = 0.01 is reported (24 % at Re = 0.1, 10 % at
// Re = 0.5, none above the transition Reynolds number).
#include <cmath>
#include <string>

#include "core/table.h"
#include "core/validate.h"
#include "kinetic/drag_bso.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::kinetic;

namespace {
constexpr double kReTol = 1e-9;        // F2 + F3 Re meets the low-Re branch exactly at Re_t; 1e-12 step
constexpr double kCoefTol = 2e-3;      // printed coefficients carry 3-4 significant digits
constexpr double kStokesTol = 1e-6;    // F - 1 = O(sqrt(phi), Re) at phi = Re = 1e-12 .. 1e-9
constexpr double kStep = 1e-10;        // one-sided offset in phi

double jump(double phi0, double re) { return bso_drag(phi0 + kStep, re).F - bso_drag(phi0 - kStep, re).F; }
}  // namespace

COHBENCH_VERIFICATION_CASE(V_KT_001, "V-KT-001", "BSO/HKL drag: Stokes limit, continuity, jump at phi = 0.01") {
  CaseResult r;
  // 1. Stokes limit
  r.add(check_rel("F(0, 0)", bso_drag(0.0, 0.0).F, 1.0, 0.0, 0.0, "exact: dilute low-Re branch 1 + 3Re/8"));
  r.add(check_rel("F(1e-12, 1e-9)", bso_drag(1e-12, 1e-9).F, 1.0, kStokesTol, 0.0, "F - 1 = O(Re)"));
  // 2. Continuity in Re at the transitions, over phi
  double worst_re = 0;
  for (double phi : {0.0, 0.005, 0.01, 0.0125, 0.02, 0.05, 0.1, 0.2, 0.3, 0.39, 0.41, 0.5, 0.6}) {
    const double ret = bso_drag(phi, 0.0).re_transition;
    const double lo = bso_drag(phi, ret * (1 - 1e-12)).F, hi = bso_drag(phi, ret * (1 + 1e-12)).F;
    worst_re = std::max(worst_re, std::abs(hi - lo) / hi);
  }
  r.add(check_le("max relative step of F across Re_t (13 phi values)", worst_re, kReTol, "continuous by construction"));
  // 3. Continuity in phi where the law is designed continuous (Re = 0.5 and 20: both Re branches)
  for (double re : {0.5, 20.0}) {
    for (double phi0 : {0.0953, 0.1, 0.4}) {
      const double F = bso_drag(phi0, re).F;
      r.add(check_le("|jump of F|/F at phi = " + format_number(phi0) + ", Re = " + format_number(re),
                     std::abs(jump(phi0, re)) / F, kCoefTol, "printed 4-digit coefficients"));
    }
  }
  // 4. The designed jump at phi = 0.01 (dilute -> dense branch): reported, must be nonzero.
  Table t;
  t.add_column("phi", "-");
  t.add_column("re", "-");
  t.add_column("F", "-");
  for (double re : {0.1, 0.5, 2.0, 10.0}) {
    const double F0 = bso_drag(0.01, re).F;
    const double jmp = jump(0.01, re) / F0;
    r.notes.push_back("jump of F at phi = 0.01, Re = " + format_number(re) + ": " + format_number(100 * jmp) + " %");
    if (re == 0.5) r.add(check_ge("|jump| at phi = 0.01, Re = 0.5 (designed discontinuity)", std::abs(jmp), 1e-3,
                                  "BSO switches formula at phi = 0.01"));
  }
  const int n = ctx.depth == Depth::Quick ? 200 : 2000;
  for (double re : {0.1, 1.0, 10.0})
    for (int k = 0; k <= n; ++k) {
      const double phi = 0.001 + (0.05 - 0.001) * k / n;
      t.add_row({phi, re, bso_drag(phi, re).F});
    }
  t.stamp_provenance("cohbench verify --filter V-KT-001");
  const auto path = ctx.out_dir / "V-KT-001.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
