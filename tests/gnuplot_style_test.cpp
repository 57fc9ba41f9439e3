// The figure style: the text compiled in (core/gnuplot_style.h) is the file the checkout's scripts
// load, and the scripts cohbench writes carry it and use its terminal.
#include <gtest/gtest.h>

#include <string>

#include "core/atomic_file.h"
#include "core/gnuplot_style.h"
#include "extraction/continuum_inputs.h"
#include "figure4/figure4.h"

namespace cohbench {
namespace {

std::string style_file() { return read_file(std::string(COHBENCH_SOURCE_DIR) + "/scripts/gnuplot/cohbench-style.gp"); }

TEST(GnuplotStyle, CompiledTextIsTheStyleFile) {
  EXPECT_EQ(gnuplot_style(), style_file());
  // what the scripts rely on
  for (const char* name : {"cb_term =", "cb_log =", "cb_title(s) =", "if (!exists(\"depth\"))"})
    EXPECT_NE(gnuplot_style().find(name), std::string::npos) << name;
}

// A written script begins with the style and sets no terminal of its own beyond the style's.
void expect_styled(const std::string& script, const std::string& what) {
  const std::size_t at = script.find(gnuplot_style());
  ASSERT_NE(at, std::string::npos) << what << " does not carry the style";
  const std::string rest = script.substr(at + gnuplot_style().size());
  EXPECT_EQ(rest.find("set terminal pngcairo"), std::string::npos) << what << " sets its own terminal";
  EXPECT_NE(rest.find("set terminal @cb_term size "), std::string::npos) << what;
}

TEST(GnuplotStyle, WrittenScriptsCarryIt) {
  expect_styled(extraction::figure3_gnuplot("c.csv", "f.png"), "figure3.gp");
  expect_styled(extraction::figure3_paper_gnuplot("c.csv", "f.png", 5), "figure3_paper.gp");
  const std::string f4 = figure4::gnuplot_script(5);
  expect_styled(f4, "figure4.gp");
  // both panels on a log axis with 10^n labels: J_2 ... J_5 lie decades below J_1
  const std::size_t b = f4.find("set output 'figure4b.png'");
  ASSERT_NE(b, std::string::npos);
  const std::size_t log = f4.find("set logscale y\nset format y cb_log");
  ASSERT_NE(log, std::string::npos);
  EXPECT_LT(log, b);
  EXPECT_EQ(f4.find("unset logscale y", log), std::string::npos);
}

}  // namespace
}  // namespace cohbench
