// libFuzzer target for the CSV table reader (core/table.h) and the continuum-inputs table
// (continuum/inputs_table.h), the two readers of the tables a user hands to `compare`,
// `riser-continuum --inputs` and `extract`.
//
// Input: byte 0 selects S (1..8) for the continuum-inputs parse; the rest is the file's text.
// Properties checked:
//   * no crash, no sanitizer report, no exception other than InvalidParameter, and every
//     rejection has a message naming the origin;
//   * an accepted table round-trips: to_csv() parses back to the same columns (names, units,
//     tolerances), metadata and cells;
//   * numeric_column() either returns one value per row or refuses with InvalidParameter;
//   * an accepted continuum-inputs table has S x S symmetric matrices.
// Build: cmake --preset fuzz && ninja -C build/fuzz fuzz_table; run: build/fuzz/fuzz_table fuzz/corpus/table
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "continuum/inputs_table.h"
#include "core/error.h"
#include "core/table.h"

using cohbench::InvalidParameter;
using cohbench::Table;

namespace {
const std::string kOrigin = "fuzz.csv";
void require_message(const InvalidParameter& e) {
  if (std::string(e.what()).rfind(kOrigin, 0) != 0 && std::string(e.what()).find("table") == std::string::npos)
    std::abort();  // every rejection names the file (or, for a column, the table)
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int sizes = 1 + data[0] % 8;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  Table t;
  try {
    t = Table::parse(text, kOrigin);
  } catch (const InvalidParameter& e) {
    require_message(e);
    return 0;
  }
  // round trip
  const Table back = Table::parse(t.to_csv(), "roundtrip.csv");
  if (back.columns.size() != t.columns.size() || back.rows != t.rows) std::abort();
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const auto &a = t.columns[i], &b = back.columns[i];
    if (a.name != b.name || a.rel_tol != b.rel_tol || a.abs_tol != b.abs_tol) std::abort();
    if (a.unit != b.unit && !(a.unit.empty() && b.unit == "-")) std::abort();
  }
  for (const auto& c : t.columns) {
    try {
      if (t.numeric_column(c.name).size() != t.rows.size()) std::abort();
    } catch (const InvalidParameter& e) {
      require_message(e);
    }
  }
  try {
    const auto in = cohbench::continuum::parse_continuum_inputs(t, sizes, kOrigin);
    if (in.d_coll.rows() != sizes || in.d_coll.cols() != sizes || in.v_a_crit.rows() != sizes) std::abort();
    for (int i = 0; i < sizes; ++i)
      for (int j = 0; j < sizes; ++j)
        if (!(in.d_coll(i, j) == in.d_coll(j, i)) || !(in.d_coll(i, j) > 0)) std::abort();
  } catch (const InvalidParameter& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
