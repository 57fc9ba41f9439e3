// `cohbench extract RUN_DIR... --out DIR` — continuum inputs (v_a,crit, v_b,crit, d_ij per pair, with
// bootstrap confidence intervals and censoring bounds) from the per-replicate statistics of
// `cohbench shear` (Sec. 2.1.3 of Kellogg et al. 2023), the inputs CSV and Figure 3.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "cli/process.h"
#include "cli/run_folder.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/gnuplot_style.h"
#include "core/validate.h"
#include "extraction/continuum_inputs.h"

namespace cohbench::cli {
namespace {

namespace fs = std::filesystem;

/// RUN_DIR/stats.json, a stats.json file, or a folder whose sub-folders hold stats.json files.
std::vector<fs::path> stats_files(const std::vector<std::string>& args) {
  std::vector<fs::path> out;
  for (const auto& a : args) {
    const fs::path p(a);
    if (fs::is_regular_file(p)) {
      out.push_back(p);
    } else if (fs::is_directory(p) && fs::exists(p / "stats.json")) {
      out.push_back(p / "stats.json");
    } else if (fs::is_directory(p)) {
      std::vector<fs::path> sub;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_directory() && fs::exists(e.path() / "stats.json")) sub.push_back(e.path() / "stats.json");
      if (sub.empty())
        throw InvalidParameter("RUN_DIR '" + a + "': no stats.json in it or in its sub-folders (run `cohbench shear --out DIR` first)");
      std::sort(sub.begin(), sub.end());
      out.insert(out.end(), sub.begin(), sub.end());
    } else {
      throw InvalidParameter("RUN_DIR '" + a + "': no such file or folder");
    }
  }
  return out;
}

std::string cell(double v) {
  if (std::isnan(v)) return "-";
  std::ostringstream os;
  os << std::setprecision(3) << v;
  return os.str();
}

std::string est_text(const extraction::Estimate& e, double scale) {
  switch (e.censor) {
    case extraction::Censor::UpperBound: return "<= " + cell(e.value * scale);
    case extraction::Censor::LowerBound: return ">= " + cell(e.value * scale);
    case extraction::Censor::Undetermined: return "undetermined";
    case extraction::Censor::None: break;
  }
  return cell(e.value * scale) + " [" + cell(e.lo * scale) + ", " + cell(e.hi * scale) + "]";
}

}  // namespace

COHBENCH_COMMAND(extract, "extract", "continuum inputs (v_crit, d_ij with CIs) from `shear` replicates; Figure 3") {
  CommonFlags f;
  OptionParser p("cohbench extract RUN_DIR... --out DIR [--json] [--quick] [--seed N] [--set extraction.KEY=V]",
                 "Merges the per-replicate statistics (RUN_DIR/stats.json, format cohbench-shear-stats/1, written by\n"
                 "`cohbench shear --out RUN_DIR`; a folder of such RUN_DIRs is also accepted), time-averages them as\n"
                 "Sec. 2.1.3 of the paper does, inverts Eqs. 18-19 for v_a,crit and v_b,crit and Eq. 17 for d_ij for\n"
                 "every pair i <= j <= S, with bootstrap confidence intervals over replicates. Censored cells (no\n"
                 "collision, no agglomeration, all stuck, no breakage, all broke) report a one-sided bound and a flag.\n"
                 "Writes DIR/continuum_inputs.csv (the table the continuum riser reads), DIR/extract.json and\n"
                 "DIR/figure3.gp (+ figure3.png when gnuplot is installed), and figure3_paper.gp/.png in the paper's\n"
                 "layout (x = larger size, marker = partner size). Settings: scene keys extraction.*\n"
                 "(`cohbench scene show` lists them). --quick uses 200 bootstrap resamples. See\n"
                 "docs/theory-extraction.md.",
                 f, kOptAll);
  std::vector<std::string> runs;
  bool no_plot = false, overwrite = false;
  p.options().add_options()("runs", po::value<std::vector<std::string>>(&runs), "RUN_DIR...")(
      "no-plot", po::bool_switch(&no_plot), "do not run gnuplot")("overwrite", po::bool_switch(&overwrite), kOverwriteHelp);
  p.positional("runs", -1);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (runs.empty()) throw UsageError("extract needs at least one RUN_DIR (a folder with stats.json)");
  if (f.out.empty()) throw UsageError("extract needs --out DIR");
  claim_run_folder(f.out, RunKind::Extract, overwrite);  // never into a shear run (docs/conventions.md)

  const scene::Scene sc = load_scene(f, scene::kShearScene);
  extraction::ExtractionParams params = extraction::extraction_params(sc);
  params.seed = f.seed;
  constexpr int kQuickResamples = 200;  // CI-depth bootstrap: percentile error ~ 1/sqrt(B) of a tail
  if (f.quick) {
    bool explicit_b = false;
    for (const auto& s : f.sets) explicit_b = explicit_b || s.rfind("extraction.bootstrap_resamples=", 0) == 0;
    if (!explicit_b) params.bootstrap_resamples = std::min(params.bootstrap_resamples, kQuickResamples);
  }

  std::vector<extraction::ReplicateStats> reps;
  for (const auto& file : stats_files(runs)) reps.push_back(extraction::read_replicate_stats(file));
  TtyProgress progress(progress_wanted(f));
  const extraction::ContinuumInputs x = extraction::extract_continuum_inputs(reps, params, &progress);
  progress.finish();

  std::string generator = "cohbench extract";
  for (const auto& a : args) generator += " " + a;
  const fs::path out(f.out);
  extraction::to_table(x, generator).write(out / "continuum_inputs.csv");
  Json j = extraction::to_json(x);
  write_file_atomic(out / "extract.json", j.dump(2) + "\n");
  write_file_atomic(out / "figure3.gp", extraction::figure3_gnuplot("continuum_inputs.csv", "figure3.png"));
  write_file_atomic(out / "figure3_paper.gp",
                    extraction::figure3_paper_gnuplot("continuum_inputs.csv", "figure3_paper.png", x.sizes));
  bool plotted = false, plotted_paper = false;
  if (!no_plot) {
    plotted = run_gnuplot(out, "figure3.gp");
    plotted_paper = run_gnuplot(out, "figure3_paper.gp");
  }
  j["files"] = Json::array({(out / "continuum_inputs.csv").string(), (out / "extract.json").string(),
                            (out / "figure3.gp").string(), (out / "figure3_paper.gp").string()});
  if (plotted) j["files"].push_back((out / "figure3.png").string());
  if (plotted_paper) j["files"].push_back((out / "figure3_paper.png").string());
  // Singlet-singlet impact speeds against Eq. (26), when the runs recorded them.
  const auto impacts = extraction::impact_speed_comparison(reps, params.discard_intervals);
  if (!impacts.empty()) {
    Table t;
    t.stamp_provenance(generator);
    t.add_column("shear_rate_1_s", "1/s");
    t.add_column("v_n_m_s", "m/s");
    t.add_column("dem_pdf_s_m", "s/m");
    t.add_column("eq26_pdf_s_m", "s/m");
    Json arr = Json::array();
    std::string gp = gnuplot_style() + "set terminal @cb_term size 900,500\nset output 'impact_speeds.png'\n"
                     "set xlabel 'normal impact speed v_n [m/s]'\nset ylabel 'probability density f(v_n) [s/m]'\n"
                     "set title 'singlet-singlet impact speeds: DEM (points) vs Eq. 26 at the measured {/Symbol q}_1 (lines)'\n"
                     "plot ";
    int k = 0;
    for (const auto& c : impacts) {
      for (std::size_t b = 0; b < c.dem_pdf_s_m.size(); ++b)
        t.add_row({c.shear_rate_1_s, (static_cast<double>(b) + 0.5) * c.bin_m_s, c.dem_pdf_s_m[b], c.eq26_pdf_s_m[b]});
      arr.push_back(Json{{"shear_rate_1_s", c.shear_rate_1_s}, {"collisions", c.collisions},
                         {"theta_1_m2_s2", c.theta_1_m2_s2}, {"sigma_m_s", c.sigma_m_s},
                         {"dem_mean_m_s", c.dem_mean_m_s}, {"eq26_mean_m_s", c.eq26_mean_m_s},
                         {"mean_ratio", c.dem_mean_m_s / c.eq26_mean_m_s}});
      const std::string sel = "($1 == " + format_number(c.shear_rate_1_s) + " ? ";
      if (k++ > 0) gp += ", \\\n     ";
      gp += "'impact_speeds.csv' skip 1 using 2:" + sel + "$3 : NaN) with points lt " + std::to_string(k) +
            " ps 0.6 title 'DEM, " + format_number(c.shear_rate_1_s) + " s^{-1}', '' skip 1 using 2:" + sel +
            "$4 : NaN) with lines lt " + std::to_string(k) + " lw 2 title 'Eq. 26, " +
            format_number(c.shear_rate_1_s) + " s^{-1}'";
    }
    gp += "\n";
    t.write(out / "impact_speeds.csv");
    write_file_atomic(out / "impact_speeds.gp", gp);
    j["impact_speed_11"] = arr;
    j["files"].push_back((out / "impact_speeds.csv").string());
    if (!no_plot && run_gnuplot(out, "impact_speeds.gp")) j["files"].push_back((out / "impact_speeds.png").string());
  }

  if (f.json) {
    print_json(j);
    return kExitOk;
  }
  std::cout << "merged " << x.replicates << " replicate(s), " << x.cells << " shear intervals, S = " << x.sizes
            << "; theta (particle) = " << cell(x.granular_temperature_m2_s2) << " m^2/s^2\n";
  std::cout << "CIs: " << extraction::to_string(params.interval) << " bootstrap over " << x.resampling_unit << "s, "
            << params.bootstrap_resamples << " resamples, level " << params.confidence_level << "; averaging "
            << extraction::to_string(params.averaging) << ", temperature " << extraction::to_string(params.temperature)
            << "\n";
  std::cout << std::left << std::setw(6) << "pair" << std::setw(10) << "coll" << std::setw(9) << "agg" << std::setw(9)
            << "break" << std::setw(28) << "v_a,crit [m/s]" << std::setw(28) << "v_b,crit [m/s]" << "d_ij [um]\n";
  for (const auto& r : x.pairs)
    std::cout << std::setw(6) << (std::to_string(r.i) + "-" + std::to_string(r.j)) << std::setw(10) << cell(r.collisions)
              << std::setw(9) << cell(r.agglomerations) << std::setw(9) << cell(r.breakages) << std::setw(28)
              << est_text(r.v_a_crit_m_s, 1.0) << std::setw(28) << est_text(r.v_b_crit_m_s, 1.0)
              << est_text(r.d_coll_m, 1e6) << "\n";
  const auto& sf = x.singlet_only_breakage_fraction;
  std::cout << "breakages ending in singlets only: " << cell(sf.value) << " [" << cell(sf.lo) << ", " << cell(sf.hi)
            << "] of " << cell(x.daughter_breakages) << "; particles in agglomerates > S: "
            << cell(x.fraction_particles_above_S.value) << " (" << x.daughters_scope << ")\n";
  if (std::isfinite(x.exchange_breakages)) {
    const auto& xf = x.exchange_breakage_fraction;
    const auto& sx = x.singlet_only_fraction_without_exchanges;
    std::cout << "exchanges (fragments = the two incoming sizes): " << cell(xf.value) << " [" << cell(xf.lo) << ", "
              << cell(xf.hi) << "]; singlets only among the other breakages: " << cell(sx.value) << " [" << cell(sx.lo)
              << ", " << cell(sx.hi) << "]\n";
  }
  for (const auto& n : x.notes) std::cout << "note: " << n << "\n";
  for (const auto& file : j["files"]) std::cout << "wrote " << file.get<std::string>() << "\n";
  return kExitOk;
}

}  // namespace cohbench::cli
