// `cohbench compare CANDIDATE REFERENCE` — column-by-column check of a CSV against reference data,
// with the reference's per-column tolerances (relative with an absolute floor).
//
// Report, as a test tool gives it: every failing cell with its row's inputs (the reference's
// columns declared rel_tol = abs_tol = 0), candidate, reference, absolute and relative error and
// the tolerance used; identical failures (same column, candidate and reference) grouped into one
// line; a warning when the reference declares no tolerance at all (arguments likely swapped);
// the exact number of columns compared; and header problems (quoting, ';' or tab separators, a
// byte-order mark, CRLF line ends) explained from the files' raw header lines.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/command.h"
#include "core/table.h"
#include "core/validate.h"

namespace cohbench::cli {

namespace {

/// A header problem found in a file's raw first lines: what it is and how to fix it.
struct HeaderProblem {
  std::string file, problem, hint;
};

/// Reads the raw bytes up to and including the first line that does not start with '#' (the
/// header line of the format in docs/reference-data.md) and names what would break it.
std::vector<HeaderProblem> header_problems(const std::string& path) {
  std::vector<HeaderProblem> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::string line;
  bool first = true, crlf = false;
  std::string header;
  while (std::getline(in, line)) {
    if (first) {
      first = false;
      if (line.rfind("\xEF\xBB\xBF", 0) == 0) {
        out.push_back({path, "starts with a UTF-8 byte-order mark (bytes EF BB BF)",
                       "save it as plain UTF-8 without BOM (Excel: 'CSV UTF-8' adds one; Python: encoding='utf-8', "
                       "not 'utf-8-sig'), or the first column's name carries the mark and matches no column"});
        line.erase(0, 3);
      }
    }
    if (!line.empty() && line.back() == '\r') {
      crlf = true;
      line.pop_back();
    }
    if (line.empty() || line[0] == '#') continue;
    header = line;
    break;
  }
  if (crlf)
    out.push_back({path, "has Windows line ends (CRLF)",
                   "convert with `sed -i 's/\\r$//' FILE` (or dos2unix), or the last column's name and cells "
                   "carry a carriage return"});
  if (header.empty()) return out;
  const auto n = [&](char c) { return std::count(header.begin(), header.end(), c); };
  if (n('"') > 0 || n('\'') > 0)
    out.push_back({path, "has quoted column names (header: " + header + ")",
                   "write the names bare: the format has no quoting, so \"F\" is a different name from F "
                   "(Python csv: quoting=csv.QUOTE_NONE; pandas: to_csv(..., quoting=csv.QUOTE_NONE))"});
  if (n(';') > n(','))
    out.push_back({path, "separates its header with ';' (header: " + header + ")",
                   "separate the columns with ',' and write numbers with a '.' decimal point (pandas: "
                   "to_csv(..., sep=','); a spreadsheet: export with the comma separator)"});
  if (n('\t') > n(','))
    out.push_back({path, "separates its header with tabs",
                   "separate the columns with ',' (pandas: to_csv(..., sep=','))"});
  return out;
}

bool to_double(const std::string& s, double& x) {
  if (s.empty()) return false;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

/// Relative error |c - r| / |r| of a numeric cell; NaN (JSON null, "n/a") for a text cell.
double relative_error(const CellExcess& e) {
  double c = 0, r = 0;
  if (!to_double(e.candidate, c) || !to_double(e.reference, r)) return NAN;
  if (e.abs_err == 0) return 0.0;
  if (!std::isfinite(e.abs_err) || r == 0) return HUGE_VAL;
  return e.abs_err / std::fabs(r);
}

/// Short form of an error or tolerance (3 significant digits).
std::string short_number(double x) {
  if (std::isnan(x)) return "n/a";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << std::setprecision(3) << x;
  return s.str();
}

/// Identical failures: same column, same candidate and reference text.
struct ExcessGroup {
  CellExcess first;  ///< the group's first (worst-ordered) cell
  std::vector<std::size_t> rows;  ///< 0-based data rows
};

}  // namespace

COHBENCH_COMMAND(compare, "compare", "check a CSV against a reference-data file, column by column") {
  CommonFlags f;
  OptionParser p("cohbench compare CANDIDATE.csv REFERENCE.csv [--worst N] [--json]",
                 "Compares every column that the reference declares (by name; rows in order) with the\n"
                 "reference's tolerances: a cell passes when |c - r| <= max(rel_tol*|r|, abs_tol). Text\n"
                 "cells must match exactly. Prints the worst cell per column and the cells out of\n"
                 "tolerance with their row's inputs (the reference's columns with rel_tol = abs_tol = 0),\n"
                 "absolute and relative error and the tolerance used; identical failures are grouped.\n"
                 "Warns when the reference declares no tolerances (arguments likely swapped) and\n"
                 "explains header problems (quotes, ';' or tab separators, byte-order mark, CRLF).\n"
                 "Exits 1 on any excess. The format is documented in docs/reference-data.md.",
                 f, kOptJson);
  std::vector<std::string> files;
  int worst_n = 10;
  p.options().add_options()("files", po::value<std::vector<std::string>>(&files), "CANDIDATE REFERENCE")(
      "worst", po::value<int>(&worst_n)->value_name("N"), "failure lines (groups) to print (default 10)");
  p.positional("files", 2);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (files.size() != 2) throw UsageError("compare needs two files: CANDIDATE REFERENCE");
  require_in_range("--worst", worst_n, Range::at_least(0));

  std::vector<HeaderProblem> problems = header_problems(files[0]);
  for (auto& h : header_problems(files[1])) problems.push_back(std::move(h));
  auto print_problems = [&](std::ostream& os) {
    for (const auto& h : problems) os << "header: " << h.file << " " << h.problem << "\n  hint: " << h.hint << "\n";
  };
  Table cand, ref;
  try {
    cand = Table::read(files[0]);
    ref = Table::read(files[1]);
  } catch (const InvalidParameter&) {
    print_problems(std::cerr);  // the likely reason a file does not parse
    throw;
  }
  const CompareResult r = compare_tables(cand, ref);

  // Inputs: the reference's exact columns, when the reference declares any tolerance at all.
  bool has_tolerances = false;
  for (const auto& c : ref.columns) has_tolerances = has_tolerances || c.rel_tol > 0 || c.abs_tol > 0;
  bool cand_has_tolerances = false;
  for (const auto& c : cand.columns) cand_has_tolerances = cand_has_tolerances || c.rel_tol > 0 || c.abs_tol > 0;
  std::vector<std::size_t> input_cols;
  if (has_tolerances)
    for (std::size_t c = 0; c < ref.columns.size(); ++c)
      if (ref.columns[c].rel_tol == 0 && ref.columns[c].abs_tol == 0) input_cols.push_back(c);
  std::vector<std::string> missing;
  for (const auto& c : ref.columns)
    if (cand.column_index(c.name) < 0) missing.push_back(c.name);
  const std::size_t columns_compared = ref.columns.size() - missing.size();
  std::vector<std::string> warnings;
  if (!has_tolerances)
    warnings.push_back(
        "the reference " + files[1] + " declares no tolerances (every column rel_tol = abs_tol = 0), so every cell "
        "must match exactly" +
        std::string(cand_has_tolerances ? "; the candidate " + files[0] + " does declare tolerances" : "") +
        ": the arguments are likely swapped (cohbench compare CANDIDATE REFERENCE)");

  auto column_of = [&](const std::string& name) -> const TableColumn& {
    return ref.columns[static_cast<std::size_t>(ref.column_index(name))];
  };
  auto inputs_json = [&](std::size_t row, const std::string& skip) {
    Json in = Json::object();
    if (row < ref.rows.size())
      for (std::size_t c : input_cols)
        if (ref.columns[c].name != skip) in[ref.columns[c].name] = ref.rows[row][c];
    return in;
  };
  auto inputs_text = [&](std::size_t row, const std::string& skip) {
    std::string s;
    std::size_t shown = 0;
    if (row < ref.rows.size())
      for (std::size_t c : input_cols) {
        if (ref.columns[c].name == skip) continue;
        if (shown == 8) {
          s += ", ...";
          break;
        }
        s += (shown++ ? ", " : "") + ref.columns[c].name + "=" + ref.rows[row][c];
      }
    return s;
  };
  auto cell_json = [&](const CellExcess& e) {
    const TableColumn& col = column_of(e.column);
    return Json{{"row", e.row + 1}, {"column", e.column}, {"candidate", e.candidate}, {"reference", e.reference},
                {"abs_error", e.abs_err}, {"allowed", e.allowed}, {"ratio", e.ratio},
                {"rel_error", relative_error(e)}, {"rel_tol", col.rel_tol}, {"abs_tol", col.abs_tol},
                {"inputs", inputs_json(e.row, e.column)}};
  };

  // Group identical failures, keeping the worst-first order of their first cells.
  std::vector<ExcessGroup> groups;
  {
    std::map<std::tuple<std::string, std::string, std::string>, std::size_t> index;
    for (const auto& e : r.excesses) {
      const auto key = std::make_tuple(e.column, e.candidate, e.reference);
      const auto it = index.find(key);
      if (it == index.end()) {
        index.emplace(key, groups.size());
        groups.push_back({e, {e.row}});
      } else {
        groups[it->second].rows.push_back(e.row);
      }
    }
    for (auto& g : groups) std::sort(g.rows.begin(), g.rows.end());
  }

  if (f.json) {
    Json j{{"passed", r.passed()}, {"cells_compared", r.cells_compared}, {"excess_count", r.excesses.size()},
           {"structure_errors", r.structure_errors}};
    Json w = Json::array();
    for (const auto& e : r.worst) w.push_back(cell_json(e));
    j["worst_per_column"] = w;
    Json ex = Json::array();
    for (std::size_t i = 0; i < r.excesses.size() && static_cast<int>(i) < worst_n; ++i) ex.push_back(cell_json(r.excesses[i]));
    j["excesses"] = ex;
    j["columns_compared"] = columns_compared;
    j["columns_in_reference"] = ref.columns.size();
    j["columns_missing"] = missing;
    Json in = Json::array();
    for (std::size_t c : input_cols) in.push_back(ref.columns[c].name);
    j["input_columns"] = in;
    j["reference_has_tolerances"] = has_tolerances;
    j["warnings"] = warnings;
    Json hp = Json::array();
    for (const auto& h : problems) hp.push_back(Json{{"file", h.file}, {"problem", h.problem}, {"hint", h.hint}});
    j["header_problems"] = hp;
    j["excess_group_count"] = groups.size();
    Json gs = Json::array();
    for (std::size_t i = 0; i < groups.size() && static_cast<int>(i) < worst_n; ++i) {
      Json g = cell_json(groups[i].first);
      g.erase("row");
      g["count"] = groups[i].rows.size();
      Json rows = Json::array();
      for (std::size_t row : groups[i].rows) rows.push_back(row + 1);
      g["rows"] = rows;
      g["inputs"] = inputs_json(groups[i].rows.front(), groups[i].first.column);  // of the first row
      gs.push_back(g);
    }
    j["excess_groups"] = gs;
    print_json(j);
  } else {
    print_problems(std::cout);
    for (const auto& s : warnings) std::cout << "warning: " << s << "\n";
    for (const auto& s : r.structure_errors) std::cout << "structure: " << s << "\n";
    std::cout << "compared " << r.cells_compared << " cells in " << columns_compared << " columns";
    if (!missing.empty()) std::cout << " (" << missing.size() << " of the reference's " << ref.columns.size() << " missing)";
    std::cout << ": " << (r.passed() ? "PASS" : "FAIL") << " (" << r.excesses.size() << " out of tolerance";
    if (groups.size() != r.excesses.size()) std::cout << ", " << groups.size() << " distinct";
    std::cout << ")\n";
    if (!input_cols.empty()) {
      std::cout << "inputs (columns compared exactly, rel_tol = abs_tol = 0):";
      for (std::size_t c : input_cols) std::cout << " " << ref.columns[c].name;
      std::cout << "\n";
    }
    std::cout << "worst cell per column (ratio = |c-r| / allowed; > 1 fails):\n";
    std::cout << "  " << std::left << std::setw(24) << "column" << std::setw(7) << "row" << std::setw(24) << "candidate"
              << std::setw(24) << "reference" << "ratio\n";
    for (const auto& e : r.worst)
      std::cout << "  " << std::setw(24) << e.column << std::setw(7) << (e.row + 1) << std::setw(24) << e.candidate
                << std::setw(24) << e.reference << format_number(e.ratio) << "\n";
    if (!groups.empty()) {
      std::cout << "cells out of tolerance, worst first (allowed = max(rel_tol*|reference|, abs_tol); "
                   "identical failures on one line):\n";
      for (std::size_t i = 0; i < groups.size() && static_cast<int>(i) < worst_n; ++i) {
        const auto& g = groups[i];
        const auto& e = g.first;
        const TableColumn& col = column_of(e.column);
        if (g.rows.size() == 1) {
          std::cout << "  row " << (e.row + 1);
        } else {
          std::cout << "  " << g.rows.size() << " rows (";
          for (std::size_t k = 0; k < g.rows.size() && k < 12; ++k) std::cout << (k ? ", " : "") << (g.rows[k] + 1);
          if (g.rows.size() > 12) std::cout << ", ...";
          std::cout << ")";
        }
        std::cout << " column " << e.column << ": candidate " << e.candidate << ", reference " << e.reference;
        if (std::isnan(relative_error(e)))
          std::cout << " (text must match exactly)\n";
        else
          std::cout << ", |diff| " << short_number(e.abs_err) << ", rel " << short_number(relative_error(e))
                    << " > allowed " << short_number(e.allowed) << " (rel_tol " << short_number(col.rel_tol)
                    << ", abs_tol " << short_number(col.abs_tol) << ")\n";
        for (std::size_t k = 0; k < g.rows.size() && k < 3; ++k) {
          const std::string in = inputs_text(g.rows[k], e.column);
          if (!in.empty()) std::cout << "      inputs of row " << (g.rows[k] + 1) << ": " << in << "\n";
        }
      }
      if (groups.size() > static_cast<std::size_t>(worst_n))
        std::cout << "  ... " << (groups.size() - static_cast<std::size_t>(worst_n))
                  << " more (--worst N prints more)\n";
    }
  }
  return r.passed() ? kExitOk : kExitFailed;
}

}  // namespace cohbench::cli
