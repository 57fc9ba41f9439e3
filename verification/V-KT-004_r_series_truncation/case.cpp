// V-KT-004 — size of the R-series truncation (Kellogg et al. 2023 App. B: R0..R10 truncated after
// the B^4 term) on the paper's five-size riser mixtures: next (B^6) term and the full series
// (2F1 sum of the coefficient rule), pair by pair, and the effect on the riser closures C_ij, N_ij.
//
// Run: cohbench verify --filter V-KT-004
// Expected: the rule reproduces the printed 3-term sums (except R1's B^4 coefficient); the exact
// sum equals the 150-term rule sum; the truncation sizes are reported (tens of per cent for
// equal theta across sizes 1 and 5, zero at equal T).
#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/table.h"
#include "core/validate.h"
#include "kinetic/iddir_arastoopour.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::kinetic;

namespace {
constexpr double kD1 = 64e-6, kRho = 2500;
constexpr double kRound = 1e-12;   // same series summed two ways
constexpr double kSumTol = 1e-9;   // 150 terms of a series with ratio <= 0.35: remainder < 1e-60; 2F1 accuracy
}  // namespace

COHBENCH_VERIFICATION_CASE(V_KT_004, "V-KT-004", "IA R-series: truncation after B^4 vs next term and exact sum") {
  CaseResult r;
  Table t;
  for (const char* c : {"i", "j", "x", "next_over_printed_R2", "exact_over_printed_R2", "next_over_printed_R5",
                        "exact_over_printed_R5", "exact_over_printed_R1", "printed_r1_over_rule_r1"})
    t.add_column(c, "-");
  // Riser state: equal theta (the paper's initial condition T_i/m_i = 1e-4 m^2/s^2): T_i = m_i theta.
  const double theta = 1e-4;
  std::vector<IaSpecies> s;
  for (int k = 1; k <= 5; ++k) {
    const double d = kD1 * std::cbrt(static_cast<double>(k)), vol = constants::kPi * d * d * d / 6;
    s.push_back({d, kRho * vol, 0.002 / vol, kRho * vol * theta});
  }
  double worst_rule = 0, worst_exact = 0, max_next_r2 = 0, max_exact_r2 = 0, max_next_r5 = 0, max_exact_r1 = 0;
  // The omitted part of a series of positive terms is at least its first term: per pair and for R2,
  // R5, (exact - printed) >= next term >= 0. least_margin = min over pairs of (exact - printed -
  // next) / printed.
  double least_margin = 1.0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const IaPairParams p = ia_pair_params(s[i], s[j]);
      const auto pr = r_series(p.A, p.B, p.D, {RSeriesMode::Printed, 3});
      const auto r1 = r_series(p.A, p.B, p.D, {RSeriesMode::PrintedR1Rule, 3});
      const auto t3 = r_series(p.A, p.B, p.D, {RSeriesMode::Terms, 3});
      const auto many = r_series(p.A, p.B, p.D, {RSeriesMode::Terms, 150});
      const auto ex = r_series(p.A, p.B, p.D, {RSeriesMode::Exact, 0});
      const auto nt = r_series_next_term(p.A, p.B, p.D);
      for (int k = 0; k < 11; ++k) {
        worst_rule = std::max(worst_rule, std::abs(r1[k] - t3[k]) / t3[k]);
        worst_exact = std::max(worst_exact, std::abs(ex[k] - many[k]) / ex[k]);
      }
      max_next_r2 = std::max(max_next_r2, nt[2] / pr[2]);
      max_exact_r2 = std::max(max_exact_r2, ex[2] / pr[2] - 1);
      max_next_r5 = std::max(max_next_r5, nt[5] / pr[5]);
      max_exact_r1 = std::max(max_exact_r1, ex[1] / pr[1] - 1);
      for (int k : {2, 5}) least_margin = std::min(least_margin, std::min((ex[k] - pr[k] - nt[k]) / pr[k], nt[k] / pr[k]));
      t.add_row({double(i + 1), double(j + 1), p.x, nt[2] / pr[2], ex[2] / pr[2], nt[5] / pr[5], ex[5] / pr[5],
                 ex[1] / pr[1], pr[1] / t3[1]});
    }
  r.add(check_le("rule (3 terms, R1 rule) vs printed-with-R1-rule, max rel. diff", worst_rule, kRound,
                 "the coefficient rule reproduces the printed terms"));
  r.add(check_le("exact 2F1 vs 150-term sum, max rel. diff", worst_exact, kSumTol, "same series"));
  r.notes.push_back("equal theta = 1e-4 m^2/s^2, sizes 1..5: max next-term/printed R2 = " + format_number(max_next_r2) +
                    ", exact/printed - 1 for R2 = " + format_number(max_exact_r2) + ", R5 next/printed = " +
                    format_number(max_next_r5) + ", R1 exact/printed - 1 = " + format_number(max_exact_r1));
  // Effect on the riser closures: C_ij and N_ij, printed vs exact
  const std::vector<std::vector<double>> e9(5, std::vector<double>(5, 0.9));
  const IaHomogeneous hp = ia_homogeneous(s, e9, {RSeriesMode::Printed, 3});
  const IaHomogeneous he = ia_homogeneous(s, e9, {RSeriesMode::Exact, 0});
  double dc = 0, dn = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      dc = std::max(dc, std::abs(he.drag_coefficient[i][j] / hp.drag_coefficient[i][j] - 1));
      if (hp.N[i][j] != 0) dn = std::max(dn, std::abs(he.N[i][j] / hp.N[i][j] - 1));
    }
  r.add(check_ge("R2, R5 per pair: exact - printed >= next term >= 0 (min, / printed)", least_margin, -kRound,
                 "the truncated remainder of a positive series is at least its first omitted term"));
  r.add(check_rel("max |C_exact/C_printed - 1| = max (R2 exact/printed - 1)", dc, max_exact_r2, 1e-9, 0,
                  "App. B: F_D,ij = d^2/4 K (1 + e) sqrt(pi) R2, so C carries R2's truncation unchanged"));
  r.notes.push_back("riser closures, exact vs printed series: max |C_exact/C_printed - 1| = " + format_number(dc) +
                    ", max |N_exact/N_printed - 1| = " + format_number(dn));
  r.add(check_ge("truncation is visible on the 1-5 pair (next term > 1e-3 of R2)", max_next_r2, 1e-3,
                 "x = B^2/(AD) = 0.31 for sizes 1 and 5 at equal theta"));
  // Equal T (energy equipartition): B = 0, truncation exact
  std::vector<IaSpecies> eq = s;
  for (auto& q : eq) q.T = s[0].T;
  const IaPairParams p15 = ia_pair_params(eq[0], eq[4]);
  r.add(check_abs("equal T: x = B^2/(AD) for sizes 1, 5", p15.x, 0.0, 0.0, "B_ij = 0 exactly"));
  t.stamp_provenance("cohbench verify --filter V-KT-004");
  const auto path = ctx.out_dir / "V-KT-004.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
