// `cohbench verify` — runs the registered verification cases, prints one row per case and writes
// out/verify/report.md with every check, its tolerance and reason, and each case's figure.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "cli/command.h"
#include "cli/process.h"
#include "cli/run_folder.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/table.h"
#include "core/validate.h"
#include "verify/classification.h"
#include "verify/registry.h"

namespace cohbench::cli {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  verify::Case c;
  verify::CaseResult result;
  double seconds = 0;
  std::string error;  // exception text, if the case threw
  std::string figure; // relative path of the PNG, if made
  bool passed() const { return error.empty() && result.passed(); }
};

std::string shorten(const std::string& s, std::size_t n) { return s.size() <= n ? s : s.substr(0, n - 1) + "~"; }

std::string fmt(double x) {
  std::ostringstream os;
  os << std::setprecision(4) << x;
  return os.str();
}

std::string error_text(const verify::Check& c) {
  if (c.kind == "bool") return c.passed ? "holds" : "violated";
  if (c.kind == "order") return "order " + fmt(c.measured);
  return fmt(c.error);
}
std::string tol_text(const verify::Check& c) {
  if (c.kind == "bool") return "-";
  if (c.kind == "order") return fmt(c.reference) + "+-" + fmt(c.tolerance);
  if (c.kind == "bound") return "<= " + fmt(c.reference);
  if (c.kind == "bound>=") return ">= " + fmt(c.reference);
  return (c.kind == "rel" ? "rel " : "abs ") + fmt(c.tolerance);
}

void write_checks_csv(const Outcome& o, const fs::path& dir) {
  Table t;
  t.set_meta("case", o.c.id);
  t.set_meta("title", o.c.title);
  t.add_column("check", "-");
  t.add_column("kind", "-");
  t.add_column("measured", "");
  t.add_column("reference", "");
  t.add_column("error", "");
  t.add_column("tolerance", "");
  t.add_column("passed", "-");
  for (const auto& c : o.result.checks) {
    std::string what = c.what;
    std::replace(what.begin(), what.end(), ',', ';');
    t.add_text_row({what, c.kind, format_number(c.measured), format_number(c.reference), format_number(c.error),
                    format_number(c.tolerance), c.passed ? "1" : "0"});
  }
  t.stamp_provenance("cohbench verify --filter '^" + o.c.id + "$'");
  t.write(dir / "checks.csv");
}

std::string run_plot(const Outcome& o, const fs::path& case_out_rel, verify::Depth depth) {
  const fs::path case_out = fs::absolute(case_out_rel);
  const fs::path script = fs::path(o.c.source_dir) / "plot.gp";
  if (!fs::exists(script)) return "";
  const fs::path png = case_out / (o.c.id + ".png");
  // gnuplot runs in the case's folder with an argument vector (no shell); casedir is '.', that
  // folder, so that no path text ever enters gnuplot's own command language. depth names the
  // run's depth for the titles (the shared style's cb_title).
  const bool ok = run_gnuplot(case_out, script.string(), case_out / "plot.log",
                              {"-e", "casedir='.'; caseid='" + o.c.id + "'; depth='" +
                                         verify::depth_name(depth) + "'"});
  if (!ok || !fs::exists(png)) return "";
  return png.string();
}

}  // namespace

COHBENCH_COMMAND(verify, "verify", "run the verification suite and write out/verify/report.md") {
  CommonFlags f;
  OptionParser p("cohbench verify [--quick | --full] [--filter REGEX] [--list] [--jobs N] [--out DIR] [--json]",
                 "Runs every registered verification case (analytic, manufactured solution, hard case,\n"
                 "paper comparison) and prints one row per case: id, what is checked, measured, reference,\n"
                 "error, tolerance or observed order, wall time, PASS/FAIL. Writes DIR/report.md (default\n"
                 "out/verify) with every check and each case's figure. Exit 1 if any case fails.\n"
                 "Depths: --quick (CI, about 2 minutes), default (about 5 minutes on 2 cores), --full (paper scale).",
                 f, kOptJson | kOptOut | kOptSeed | kOptQuick);
  bool full = false, list = false, no_plots = false, overwrite = false;
  std::string filter;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  p.options().add_options()("full", po::bool_switch(&full), "paper-scale runs (hours)")(
      "filter", po::value<std::string>(&filter)->value_name("REGEX"), "run the cases whose id or title matches")(
      "list", po::bool_switch(&list), "list the cases (id, class of reference, title) and exit")(
      "jobs", po::value<int>(&jobs)->value_name("N"), "cases run in parallel (default: cores)")(
      "no-plots", po::bool_switch(&no_plots), "skip gnuplot figures")("overwrite", po::bool_switch(&overwrite), kOverwriteHelp);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (f.quick && full) throw UsageError("--quick and --full exclude each other");
  if (jobs < 1 || jobs > 256) throw InvalidParameter("--jobs = " + std::to_string(jobs) + ": must be in [1, 256]");
  std::regex re;
  try {
    re = std::regex(filter.empty() ? ".*" : filter);
  } catch (const std::regex_error&) {
    throw InvalidParameter("--filter = '" + filter + "': must be a valid regular expression");
  }
  const verify::Depth depth = f.quick ? verify::Depth::Quick : full ? verify::Depth::Full : verify::Depth::Default;

  std::vector<verify::Case> cases;
  for (auto& c : verify::registered_cases())
    if (std::regex_search(c.id, re) || std::regex_search(c.title, re)) cases.push_back(c);
  if (list) {
    if (f.json) {
      Json arr = Json::array();
      for (const auto& c : cases) {
        const std::string cls = verify::case_class(c.id);
        arr.push_back({{"id", c.id}, {"title", c.title}, {"area", c.area}, {"class", cls.empty() ? "unclassified" : cls}});
      }
      print_json(Json{{"cases", arr}});
    } else {
      // id, class (where the reference comes from: analytic, manufactured, independent, peer,
      // self-consistency), title
      for (const auto& c : cases) {
        const std::string cls = verify::case_class(c.id);
        std::cout << std::left << std::setw(12) << c.id << std::setw(18) << (cls.empty() ? "unclassified" : cls) << c.title
                  << "\n";
      }
    }
    return kExitOk;
  }
  if (cases.empty()) throw InvalidParameter("--filter = '" + filter + "': matches no verification case (see --list)");

  const fs::path out = f.out.empty() ? fs::path("out/verify") : fs::path(f.out);
  claim_run_folder(out, RunKind::Verify, overwrite);
  fs::create_directories(out);
  std::vector<Outcome> outcomes(cases.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex print_mutex;
  TtyProgress prog(progress_wanted(f));
  const int n_workers = std::min<int>(jobs, static_cast<int>(cases.size()));
  const int threads_per_case = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / n_workers);
  const auto worker = [&] {
    for (std::size_t k = next++; k < cases.size(); k = next++) {
      Outcome& o = outcomes[k];
      o.c = cases[k];
      const fs::path case_out = out / o.c.id;
      fs::create_directories(case_out);
      verify::CaseContext ctx;
      ctx.depth = depth;
      ctx.out_dir = case_out;
      ctx.seed = f.seed;
      ctx.progress = nullptr;
      ctx.threads = threads_per_case;
      const auto t0 = std::chrono::steady_clock::now();
      try {
        o.result = o.c.run(ctx);
      } catch (const std::exception& e) {
        o.error = e.what();
      }
      o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      try {
        write_checks_csv(o, case_out);
      } catch (const std::exception& e) {
        o.error += std::string(o.error.empty() ? "" : "; ") + "writing checks.csv: " + e.what();
      }
      if (!no_plots && o.error.empty()) o.figure = run_plot(o, case_out, depth);
      const std::size_t d = ++done;
      std::lock_guard<std::mutex> lock(print_mutex);
      prog.update(static_cast<double>(d) / static_cast<double>(cases.size()), "verify: " + o.c.id);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < n_workers; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  prog.finish();

  // ---- the table ---------------------------------------------------------
  std::size_t n_pass = 0;
  for (const auto& o : outcomes) n_pass += o.passed() ? 1 : 0;
  std::ostringstream table;
  table << "| id | what is checked | measured | reference | error | tolerance / order | time [s] | result |\n"
           "|---|---|---|---|---|---|---|---|\n";
  for (const auto& o : outcomes) {
    const verify::Check* w = o.result.worst();
    table << "| " << o.c.id << " | " << o.c.title << " | ";
    if (!o.error.empty()) table << "exception | - | - | - | ";
    else if (w == nullptr) table << "no checks | - | - | - | ";
    else table << fmt(w->measured) << " | " << fmt(w->reference) << " | " << error_text(*w) << " | " << tol_text(*w) << " | ";
    table << fmt(o.seconds) << " | " << (o.passed() ? "PASS" : "FAIL") << " |\n";
  }

  std::ostringstream report;
  report << "# cohbench verification report\n\n"
         << "- depth: " << verify::depth_name(depth) << "\n- seed: " << f.seed << "\n- commit: " << build_commit()
         << "\n- date: " << utc_timestamp() << "\n- result: " << n_pass << " of " << outcomes.size()
         << " cases passed\n\nEach row shows the case's worst check (largest error/tolerance ratio).\n\n"
         << table.str() << "\n";
  for (const auto& o : outcomes) {
    report << "## " << o.c.id << " — " << o.c.title << "\n\n";
    report << "Source: `" << fs::relative(o.c.source_dir, COHBENCH_SOURCE_DIR).string()
           << "/` (statement, reference and tolerance reasons in its README.md). Result: "
           << (o.passed() ? "**PASS**" : "**FAIL**") << ", " << fmt(o.seconds) << " s.\n\n";
    if (!o.error.empty()) report << "Exception: `" << o.error << "`\n\n";
    if (!o.result.checks.empty()) {
      report << "| check | measured | reference | error | tolerance | reason | result |\n|---|---|---|---|---|---|---|\n";
      for (const auto& c : o.result.checks)
        report << "| " << c.what << " | " << fmt(c.measured) << " | " << fmt(c.reference) << " | " << error_text(c) << " | "
               << tol_text(c) << " | " << c.reason << " | " << (c.passed ? "PASS" : "FAIL") << " |\n";
      report << "\n";
    }
    for (const auto& n : o.result.notes) report << "- " << n << "\n";
    if (!o.result.notes.empty()) report << "\n";
    if (!o.figure.empty()) report << "![" << o.c.id << "](" << fs::relative(o.figure, out).string() << ")\n\n";
  }
  write_file_atomic(out / "report.md", report.str());

  if (f.json) {
    Json arr = Json::array();
    for (const auto& o : outcomes) {
      Json checks = Json::array();
      for (const auto& c : o.result.checks)
        checks.push_back({{"what", c.what}, {"kind", c.kind}, {"measured", c.measured}, {"reference", c.reference},
                          {"error", c.error}, {"tolerance", c.tolerance}, {"reason", c.reason}, {"passed", c.passed}});
      arr.push_back({{"id", o.c.id}, {"title", o.c.title}, {"passed", o.passed()}, {"seconds", o.seconds},
                     {"error", o.error}, {"checks", checks}, {"notes", o.result.notes}, {"figure", o.figure}});
    }
    print_json(Json{{"depth", verify::depth_name(depth)}, {"passed", n_pass == outcomes.size()},
                    {"cases_passed", n_pass}, {"cases", outcomes.size()}, {"results", arr},
                    {"report", (out / "report.md").string()}});
  } else {
    std::cout << std::left << std::setw(11) << "id" << std::setw(46) << "what is checked" << std::setw(11) << "measured"
              << std::setw(11) << "reference" << std::setw(14) << "error" << std::setw(18) << "tol/order" << std::setw(9)
              << "time[s]" << "result\n";
    for (const auto& o : outcomes) {
      const verify::Check* w = o.result.worst();
      std::cout << std::setw(11) << o.c.id << std::setw(46) << shorten(o.c.title, 45);
      if (!o.error.empty() || w == nullptr)
        std::cout << std::setw(11) << (o.error.empty() ? "no checks" : "exception") << std::setw(11) << "-" << std::setw(14)
                  << "-" << std::setw(18) << "-";
      else
        std::cout << std::setw(11) << fmt(w->measured) << std::setw(11) << fmt(w->reference) << std::setw(14)
                  << error_text(*w) << std::setw(18) << tol_text(*w);
      std::cout << std::setw(9) << fmt(o.seconds) << (o.passed() ? "PASS" : "FAIL") << "\n";
      if (!o.error.empty()) std::cout << "    exception: " << o.error << "\n";
      else if (!o.passed())
        for (const auto& c : o.result.checks)
          if (!c.passed)
            std::cout << "    failed: " << c.what << " (measured " << fmt(c.measured) << ", reference " << fmt(c.reference)
                      << ", " << tol_text(c) << ")\n";
    }
    std::cout << n_pass << " passed, " << (outcomes.size() - n_pass) << " failed\n"
              << "report: " << (out / "report.md").string() << "\n";
  }
  return n_pass == outcomes.size() ? kExitOk : kExitFailed;
}

}  // namespace cohbench::cli
