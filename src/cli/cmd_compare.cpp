// `cohbench compare CANDIDATE REFERENCE` — column-by-column check of a CSV against reference data,
// with the reference's per-column tolerances (relative with an absolute floor).
#include <iomanip>
#include <iostream>

#include "cli/command.h"
#include "core/table.h"
#include "core/validate.h"

namespace cohbench::cli {

COHBENCH_COMMAND(compare, "compare", "check a CSV against a reference-data file, column by column") {
  CommonFlags f;
  OptionParser p("cohbench compare CANDIDATE.csv REFERENCE.csv [--worst N] [--json]",
                 "Compares every column that the reference declares (by name; rows in order) with the\n"
                 "reference's tolerances: a cell passes when |c - r| <= max(rel_tol*|r|, abs_tol). Text\n"
                 "cells must match exactly. Prints the worst rows; exits 1 on any excess.\n"
                 "The format is documented in docs/reference-data.md.",
                 f, kOptJson);
  std::vector<std::string> files;
  int worst_n = 10;
  p.options().add_options()("files", po::value<std::vector<std::string>>(&files), "CANDIDATE REFERENCE")(
      "worst", po::value<int>(&worst_n)->value_name("N"), "rows to print (default 10)");
  p.positional("files", 2);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (files.size() != 2) throw UsageError("compare needs two files: CANDIDATE REFERENCE");
  require_in_range("--worst", worst_n, Range::at_least(0));
  const Table cand = Table::read(files[0]);
  const Table ref = Table::read(files[1]);
  const CompareResult r = compare_tables(cand, ref);
  auto cell_json = [](const CellExcess& e) {
    return Json{{"row", e.row + 1}, {"column", e.column}, {"candidate", e.candidate}, {"reference", e.reference},
                {"abs_error", e.abs_err}, {"allowed", e.allowed}, {"ratio", e.ratio}};
  };
  if (f.json) {
    Json j{{"passed", r.passed()}, {"cells_compared", r.cells_compared}, {"excess_count", r.excesses.size()},
           {"structure_errors", r.structure_errors}};
    Json w = Json::array();
    for (const auto& e : r.worst) w.push_back(cell_json(e));
    j["worst_per_column"] = w;
    Json ex = Json::array();
    for (std::size_t i = 0; i < r.excesses.size() && static_cast<int>(i) < worst_n; ++i) ex.push_back(cell_json(r.excesses[i]));
    j["excesses"] = ex;
    print_json(j);
  } else {
    for (const auto& s : r.structure_errors) std::cout << "structure: " << s << "\n";
    std::cout << "compared " << r.cells_compared << " cells in " << ref.columns.size() << " columns: "
              << (r.passed() ? "PASS" : "FAIL") << " (" << r.excesses.size() << " out of tolerance)\n";
    std::cout << "worst cell per column (ratio = |c-r| / allowed; > 1 fails):\n";
    std::cout << "  " << std::left << std::setw(24) << "column" << std::setw(7) << "row" << std::setw(24) << "candidate"
              << std::setw(24) << "reference" << "ratio\n";
    for (const auto& e : r.worst)
      std::cout << "  " << std::setw(24) << e.column << std::setw(7) << (e.row + 1) << std::setw(24) << e.candidate
                << std::setw(24) << e.reference << format_number(e.ratio) << "\n";
    if (!r.excesses.empty()) {
      std::cout << "worst rows out of tolerance:\n";
      for (std::size_t i = 0; i < r.excesses.size() && static_cast<int>(i) < worst_n; ++i) {
        const auto& e = r.excesses[i];
        std::cout << "  row " << (e.row + 1) << " column " << e.column << ": candidate " << e.candidate
                  << ", reference " << e.reference << ", |diff| " << format_number(e.abs_err) << " > allowed "
                  << format_number(e.allowed) << "\n";
      }
    }
  }
  return r.passed() ? kExitOk : kExitFailed;
}

}  // namespace cohbench::cli
