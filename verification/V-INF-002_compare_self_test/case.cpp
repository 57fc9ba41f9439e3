// V-INF-002 — compare self-test: `cohbench compare` passes the shipped reference file against a
// fresh regeneration, passes a copy perturbed inside the tolerance, and catches a copy perturbed
// outside it, a changed text cell, a missing column and a missing row.
//
// Run: cohbench verify --filter V-INF-002
#include <filesystem>

#include "core/table.h"
#include "core/validate.h"
#include "scene_derived.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

COHBENCH_VERIFICATION_CASE(V_INF_002, "V-INF-002", "compare: reference round trip, perturbations caught") {
  CaseResult r;
  const Table fresh = scene_derived_table();
  const std::filesystem::path shipped = std::filesystem::path(COHBENCH_SOURCE_DIR) / "reference-data/scene-derived.csv";
  const Table ref = Table::read(shipped);
  const auto base = compare_tables(fresh, ref);
  r.add(check_true("fresh regeneration matches reference-data/scene-derived.csv", base.passed(),
                   "rel_tol 1e-12: same formulas, same inputs"));
  const int vc = ref.column_index("value");
  Table inside = ref, outside = ref, text = ref, fewer = ref;
  const double v0 = std::stod(ref.rows[0][static_cast<std::size_t>(vc)]);
  inside.rows[0][static_cast<std::size_t>(vc)] = format_number(v0 * (1 + 5e-13));
  outside.rows[0][static_cast<std::size_t>(vc)] = format_number(v0 * (1 + 1e-9));
  text.rows[1][0] = "renamed";
  fewer.rows.pop_back();
  Table no_col = ref;
  no_col.columns.erase(no_col.columns.begin() + vc);
  for (auto& row : no_col.rows) row.erase(row.begin() + vc);
  r.add(check_true("perturbation 5e-13 (inside rel_tol 1e-12) passes", compare_tables(inside, ref).passed(), "tolerance honoured"));
  const auto out_res = compare_tables(outside, ref);
  r.add(check_true("perturbation 1e-9 (outside) is caught at row 1", !out_res.passed() && out_res.excesses.size() == 1 &&
                                                                         out_res.excesses[0].row == 0,
                   "worst row reported"));
  r.add(check_true("changed text cell is caught", !compare_tables(text, ref).passed(), "text compared exactly"));
  r.add(check_true("missing row is caught", !compare_tables(fewer, ref).passed(), "structure check"));
  r.add(check_true("missing column is caught", !compare_tables(no_col, ref).passed(), "structure check"));
  fresh.write(ctx.out_dir / "scene-derived.csv");
  r.csv_files.push_back(ctx.out_dir / "scene-derived.csv");
  r.notes.push_back("reference file generator: " + ref.meta_value("generator") + " (commit " + ref.meta_value("commit") + ")");
  return r;
}
