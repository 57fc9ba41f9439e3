// cohbench verify — the registry of verification cases and the checks they report.
//
// A case lives in verification/<ID>_<slug>/ (README.md, case.cpp, plot.gp) and registers
// itself from case.cpp with COHBENCH_VERIFICATION_CASE. `cohbench verify` runs every registered
// case (or those matching --filter), prints one row per case and writes out/verify/report.md;
// CTest runs each case at --quick depth through the same runner (label "verification").
//
// A case returns a CaseResult holding one or more Checks. The row printed for the case shows its
// worst check (largest error/tolerance ratio); the case passes when every check passes.
//
//   COHBENCH_VERIFICATION_CASE(V_CON_002, "V-CON-002", "Hertz contact time matches theory") {
//     // ctx.depth, ctx.out_dir, ctx.seed, ctx.progress
//     cohbench::verify::CaseResult r;
//     r.add(cohbench::verify::check_rel("contact time", measured, exact, kRelTol, 0.0,
//                                       "O(dt^2) with dt = t_c/200"));
//     r.csv_files.push_back(...);   // written by the case under ctx.out_dir
//     return r;
//   }
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/progress.h"

namespace cohbench::verify {

enum class Depth { Quick, Default, Full };
const char* depth_name(Depth d);

struct CaseContext {
  Depth depth = Depth::Default;
  std::filesystem::path out_dir;      ///< this case's own output folder (exists when run() starts)
  std::uint64_t seed = 0;
  ProgressSink* progress = nullptr;   ///< may be null
  int threads = 1;                    ///< threads the case may use
};

/// One comparison inside a case.
struct Check {
  std::string what;           ///< the quantity checked
  std::string kind;           ///< "rel", "abs", "order", "bound", "bool"
  double measured = 0;
  double reference = 0;
  double error = 0;           ///< |measured-reference| (abs), relative error (rel), |order-expected| (order)
  double tolerance = 0;       ///< allowed error
  std::string reason;         ///< why this tolerance (one line)
  bool passed = false;
  double ratio() const;       ///< error / tolerance (inf if tolerance = 0 and error > 0)
};

/// |m - r| <= max(rel_tol*|r|, abs_floor). error = |m-r|/|r| (or |m-r| if r == 0).
Check check_rel(std::string what, double measured, double reference, double rel_tol,
                double abs_floor, std::string reason);
/// |m - r| <= abs_tol.
Check check_abs(std::string what, double measured, double reference, double abs_tol, std::string reason);
/// Observed order of accuracy: |observed - expected| <= tol.
Check check_order(std::string what, double observed, double expected, double tol, std::string reason);
/// measured <= bound (e.g. an energy drift bound). reference = bound.
Check check_le(std::string what, double measured, double bound, std::string reason);
/// measured >= bound.
Check check_ge(std::string what, double measured, double bound, std::string reason);
/// A property that holds or not.
Check check_true(std::string what, bool ok, std::string reason);

struct CaseResult {
  std::vector<Check> checks;
  std::vector<std::string> notes;                 ///< extra lines for the report
  std::vector<std::filesystem::path> csv_files;   ///< data files the case wrote (for plot.gp)
  void add(Check c) { checks.push_back(std::move(c)); }
  bool passed() const;
  const Check* worst() const;  ///< largest ratio (failed first); null if no checks
};

struct Case {
  std::string id;          ///< "V-CON-002"
  std::string title;       ///< what is checked (one line)
  std::string area;        ///< CON, COH, LE, KT, PBE, MMS, INF, EXT
  std::string source_dir;  ///< verification/<dir> (for README.md and plot.gp)
  std::function<CaseResult(const CaseContext&)> run;
};

/// Registers a case; called by COHBENCH_VERIFICATION_CASE at static-initialisation time.
bool register_case(Case c);
/// All cases, sorted by id.
std::vector<Case> registered_cases();

}  // namespace cohbench::verify

#define COHBENCH_VERIFY_CAT2(a, b) a##b
#define COHBENCH_VERIFY_CAT(a, b) COHBENCH_VERIFY_CAT2(a, b)
/// Defines and registers a verification case. SYMBOL is a C identifier (V_CON_002), ID the
/// printed id ("V-CON-002"), TITLE what is checked. The body receives `const CaseContext& ctx`
/// and returns a CaseResult. The source folder is taken from __FILE__.
#define COHBENCH_VERIFICATION_CASE(SYMBOL, ID, TITLE)                                              \
  static ::cohbench::verify::CaseResult COHBENCH_VERIFY_CAT(run_, SYMBOL)(                         \
      const ::cohbench::verify::CaseContext& ctx);                                                 \
  [[maybe_unused]] static const bool COHBENCH_VERIFY_CAT(registered_, SYMBOL) =                    \
      ::cohbench::verify::register_case({ID, TITLE, std::string(ID).substr(2, std::string(ID).find('-', 2) - 2), \
                                         ::std::filesystem::path(__FILE__).parent_path().string(),  \
                                         &COHBENCH_VERIFY_CAT(run_, SYMBOL)});                      \
  static ::cohbench::verify::CaseResult COHBENCH_VERIFY_CAT(run_, SYMBOL)(                         \
      [[maybe_unused]] const ::cohbench::verify::CaseContext& ctx)
