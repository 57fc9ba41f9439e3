#include "core/table.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"

using namespace cohbench;

namespace {
Table sample() {
  Table t;
  t.add_column("x_m", "m", 1e-6, 1e-12);
  t.add_column("label", "-");
  t.add_text_row({"1.5", "a"});
  t.add_text_row({"0", "b"});
  t.stamp_provenance("test");
  return t;
}
}  // namespace

TEST(Table, RoundTripKeepsProvenanceAndTolerances) {
  const Table t = sample();
  const Table back = Table::parse(t.to_csv(), "mem");
  EXPECT_EQ(back.meta_value("generator"), "test");
  ASSERT_EQ(back.columns.size(), 2u);
  EXPECT_DOUBLE_EQ(back.columns[0].rel_tol, 1e-6);
  EXPECT_DOUBLE_EQ(back.columns[0].abs_tol, 1e-12);
  EXPECT_EQ(back.columns[0].unit, "m");
  EXPECT_EQ(back.rows, t.rows);
}

// The format has no quoting: a text cell with a comma would shift the row's later cells (the
// figure4_choices.csv label "Eq. 22 from v_a,crit,1,1" did), so adding one is refused.
TEST(Table, TextCellWithACommaOrLineBreakIsRefused) {
  Table t;
  t.add_column("choice", "-");
  t.add_column("value", "-");
  try {
    t.add_text_row({"Eq. 22 from v_a,crit,1,1", "1"});
    FAIL() << "a comma in a cell was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("column choice"), std::string::npos) << e.what();
  }
  EXPECT_THROW(t.add_text_row({"a", "1\n2"}), InvalidParameter);
  EXPECT_TRUE(t.rows.empty());
  t.add_text_row({"Eq. 22 from v_a_crit_11", "1"});
  EXPECT_EQ(Table::parse(t.to_csv(), "mem").rows, t.rows);
}

TEST(Table, CompareUsesRelativeToleranceWithAbsoluteFloor) {
  const Table ref = sample();
  Table cand = ref;
  EXPECT_TRUE(compare_tables(cand, ref).passed());
  cand.rows[0][0] = "1.5000014";  // rel 9.3e-7 < 1e-6
  cand.rows[1][0] = "5e-13";      // below the absolute floor
  EXPECT_TRUE(compare_tables(cand, ref).passed());
  cand.rows[0][0] = "1.50001";
  const auto r = compare_tables(cand, ref);
  EXPECT_FALSE(r.passed());
  ASSERT_EQ(r.excesses.size(), 1u);
  EXPECT_EQ(r.excesses[0].row, 0u);
  cand = ref;
  cand.rows[1][1] = "c";
  EXPECT_FALSE(compare_tables(cand, ref).passed());
  cand = ref;
  cand.rows.pop_back();
  EXPECT_FALSE(compare_tables(cand, ref).passed());
}

TEST(Table, CompareRefusesAFiniteValueAgainstAnInfinityWhateverTheTolerance) {
  // With rel_tol > 0 the allowance rel_tol * |inf| is infinite and |c - r| / allowance was
  // inf / inf = NaN, which compared as "inside tolerance": 1 matched inf, -inf matched inf.
  Table ref;
  ref.add_column("v", "-", 0.1, 0.0);
  for (const char* r : {"inf", "-inf"}) {
    ref.rows = {{r}};
    for (const char* c : {"1", "-1e300", "inf", "-inf", "nan"}) {
      Table cand = ref;
      cand.rows = {{c}};
      const auto res = compare_tables(cand, ref);
      const bool same = std::string(c) == r;
      EXPECT_EQ(res.passed(), same) << c << " vs " << r;
      ASSERT_EQ(res.worst.size(), 1u) << c << " vs " << r;  // every compared column reports its worst cell
      if (!same) {
        EXPECT_GT(res.worst[0].ratio, 1.0) << c << " vs " << r;
      }
    }
  }
}

TEST(Table, ParseErrorsNameTheLine) {
  try {
    Table::parse("a,b\n1,2\n3\n", "f.csv");
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Table::parse("# column: z | unit=m\na,b\n", "g.csv"), InvalidParameter);
  // '|' separates a "# column:" line's attributes: a header name holding one could not be
  // declared, and the table would not read back (found by fuzz_table)
  try {
    Table::parse("# note: x\na|b,c\n1,2\n", "h.csv");
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("h.csv:2: column name 'a|b'"), std::string::npos) << e.what();
  }
}

TEST(Table, ByteOrderMarkAndCrLfAreAccepted) {
  const std::string plain = "# column: x | unit=m | rel_tol=0.01 | abs_tol=0\nx,label\n1.5,a\n2,b\n";
  std::string crlf;
  for (char c : plain) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const Table a = Table::parse(plain, "plain.csv");
  for (const std::string& text : {"\xEF\xBB\xBF" + plain, crlf, "\xEF\xBB\xBF" + crlf}) {
    const Table b = Table::parse(text, "other.csv");
    ASSERT_EQ(b.columns.size(), 2u);
    EXPECT_EQ(b.columns[0].name, "x");  // not "\xEF\xBB\xBFx"
    EXPECT_EQ(b.columns[0].unit, "m");
    EXPECT_EQ(b.columns[0].rel_tol, 0.01);
    EXPECT_EQ(b.rows, a.rows);
  }
  // a mark anywhere but the start is data, not stripped
  const Table c = Table::parse("x,y\n1,\xEF\xBB\xBF" "2\n", "mid.csv");
  EXPECT_EQ(c.rows[0][1], "\xEF\xBB\xBF" "2");
}

TEST(AtomicFile, WritesCompleteFileAndLeavesNoTemporaries) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "cohbench_atomic_test";
  fs::remove_all(dir);
  write_file_atomic(dir / "a.txt", "hello");
  write_file_atomic(dir / "a.txt", "world");
  EXPECT_EQ(read_file(dir / "a.txt"), "world");
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  EXPECT_EQ(n, 1);
  fs::remove_all(dir);
}
