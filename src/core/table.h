// cohbench core — plain-text CSV tables with provenance and per-column tolerances.
//
// Format (documented for users in docs/reference-data.md):
//   # cohbench-table: 1
//   # generator: <command that made it>
//   # commit: <git commit>
//   # date: <UTC ISO-8601>
//   # <any other key>: <value>
//   # column: <name> | unit=<unit> | rel_tol=<r> | abs_tol=<a>
//   name1,name2,...
//   v11,v12,...
// Every data column should have one "# column:" line; a column without one is compared exactly.
// Cells are numbers (shortest round-trip) or text without commas.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace cohbench {

struct TableColumn {
  std::string name;
  std::string unit;        ///< "-" for dimensionless, "" if unknown
  double rel_tol = 0.0;    ///< relative tolerance for `compare`
  double abs_tol = 0.0;    ///< absolute floor for `compare`
};

struct Table {
  std::vector<std::pair<std::string, std::string>> meta;  ///< "# key: value" lines, in order
  std::vector<TableColumn> columns;
  std::vector<std::vector<std::string>> rows;

  void add_column(std::string name, std::string unit, double rel_tol = 0.0, double abs_tol = 0.0);
  void add_row(const std::vector<double>& values);          ///< formats with shortest round-trip
  void add_text_row(std::vector<std::string> cells);  ///< throws InvalidParameter on a comma or line break in a cell
  void set_meta(const std::string& key, const std::string& value);  ///< replaces or appends
  std::string meta_value(const std::string& key) const;             ///< "" if absent
  int column_index(const std::string& name) const;                  ///< -1 if absent
  /// Numeric column (throws InvalidParameter if a cell is not a number).
  std::vector<double> numeric_column(const std::string& name) const;

  /// Sets generator, commit and date lines (provenance) in this order at the front.
  void stamp_provenance(const std::string& generator);

  std::string to_csv() const;
  /// Parses the format above; throws InvalidParameter with "<origin>:<line>: ..." on errors.
  static Table parse(const std::string& text, const std::string& origin);
  static Table read(const std::filesystem::path& path);
  /// Atomic write (core/atomic_file.h).
  void write(const std::filesystem::path& path) const;
};

/// Current UTC time as ISO-8601 ("2026-12-13T11:30:00Z").
std::string utc_timestamp();
/// The git commit the binary was built from (written at build time by cmake/write_commit.cmake;
/// "-dirty" when tracked files differ from it, "unknown" outside a checkout).
std::string build_commit();

// ---- comparison (`cohbench compare`) -------------------------------------
struct CellExcess {
  std::size_t row = 0;          ///< 0-based data row
  std::string column;
  std::string candidate, reference;
  double abs_err = 0, allowed = 0;  ///< |c - r| and max(rel_tol*|r|, abs_tol); ratio = abs_err/allowed
  double ratio = 0;             ///< > 1 means out of tolerance; +inf for text or NaN mismatch
};
struct CompareResult {
  bool structure_ok = true;            ///< same columns and row count
  std::vector<std::string> structure_errors;
  std::vector<CellExcess> excesses;    ///< every cell out of tolerance
  std::vector<CellExcess> worst;       ///< worst cell per column (also inside tolerance), sorted by ratio desc
  std::size_t cells_compared = 0;
  bool passed() const { return structure_ok && excesses.empty(); }
};
/// Compares candidate against reference, column by column, with the reference's tolerances.
CompareResult compare_tables(const Table& candidate, const Table& reference);

}  // namespace cohbench
