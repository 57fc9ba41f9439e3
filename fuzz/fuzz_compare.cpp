// libFuzzer target for `compare`: the table reader and compare_tables (core/table.h), which the
// command runs on the candidate and the reference file.
//
// Input: two CSV texts separated by the first NUL byte (candidate, then reference); without a
// NUL the input is compared with itself. Properties checked:
//   * no crash, no sanitizer report, no exception other than InvalidParameter from the reader;
//   * a table compared with itself passes with no excess and every cell compared;
//   * every reported excess has ratio > 1, lies inside the tables and names a reference column;
//   * `worst` holds one entry per compared column, sorted by ratio, descending;
//   * structure_ok is false exactly when structure_errors is non-empty.
// Build: cmake --preset fuzz && ninja -C build/fuzz fuzz_compare; run: build/fuzz/fuzz_compare fuzz/corpus/compare
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "core/table.h"

using cohbench::InvalidParameter;
using cohbench::Table;

namespace {
void check(const Table& cand, const Table& ref) {
  const auto r = cohbench::compare_tables(cand, ref);
  if (r.structure_ok != r.structure_errors.empty()) std::abort();
  const std::size_t nrows = std::min(cand.rows.size(), ref.rows.size());
  for (const auto& e : r.excesses) {
    if (!(e.ratio > 1.0) || e.row >= nrows || ref.column_index(e.column) < 0 || cand.column_index(e.column) < 0)
      std::abort();
  }
  for (std::size_t i = 1; i < r.worst.size(); ++i)
    if (r.worst[i - 1].ratio < r.worst[i].ratio) std::abort();
  std::size_t shared = 0;
  for (const auto& c : ref.columns)
    if (cand.column_index(c.name) >= 0) ++shared;
  if (nrows > 0 && r.worst.size() != shared) std::abort();
  if (r.cells_compared != shared * nrows) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const auto nul = all.find('\0');
  const std::string a = all.substr(0, nul), b = nul == std::string::npos ? a : all.substr(nul + 1);
  Table cand, ref;
  try {
    cand = Table::parse(a, "candidate.csv");
    ref = Table::parse(b, "reference.csv");
  } catch (const InvalidParameter& e) {
    if (std::string(e.what()).find(".csv") == std::string::npos) std::abort();
    return 0;
  }
  check(cand, ref);
  check(ref, cand);
  // a table compared with itself passes (duplicate column names compare the first of them
  // against each, so only tables with distinct names are held to it)
  bool distinct = true;
  for (std::size_t i = 0; i < cand.columns.size() && distinct; ++i)
    for (std::size_t k = i + 1; k < cand.columns.size(); ++k)
      if (cand.columns[i].name == cand.columns[k].name) distinct = false;
  if (distinct) {
    const auto self = cohbench::compare_tables(cand, cand);
    if (!self.passed() || self.cells_compared != cand.columns.size() * cand.rows.size()) std::abort();
  }
  return 0;
}
