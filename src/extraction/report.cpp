// cohbench extraction — the outputs of the extraction: the continuum inputs table (CSV), the
// `extract --json` object and the two gnuplot scripts of Figure 3. See continuum_inputs.h.
#include "extraction/continuum_inputs.h"

#include <cmath>
#include <string>
#include <vector>

#include "core/gnuplot_style.h"
#include "core/validate.h"

namespace cohbench::extraction {

namespace {
std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? sep : "") + v[k];
  return s;
}
Json num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json ci(const Estimate& e) { return Json::array({num(e.lo), num(e.hi)}); }
}  // namespace

Table to_table(const ContinuumInputs& x, const std::string& generator) {
  Table t;
  t.stamp_provenance(generator);
  t.set_meta("format", "cohbench-continuum-inputs/1");
  t.set_meta("method", "Kellogg2023 Sec. 2.1.3: psi = events/collisions, Eqs. 18-19 inverted for v_crit, Eq. 17 for d_ij");
  t.set_meta("sizes", std::to_string(x.sizes));
  t.set_meta("replicates", std::to_string(x.replicates));
  t.set_meta("cells", std::to_string(x.cells));
  t.set_meta("sources", join(x.sources, " "));
  t.set_meta("averaging", to_string(x.params.averaging));
  t.set_meta("temperature", to_string(x.params.temperature));
  t.set_meta("g0", to_string(x.params.g0));
  t.set_meta("discard_intervals", std::to_string(x.params.discard_intervals));
  t.set_meta("ci", std::string(to_string(x.params.interval)) + " bootstrap over " + x.resampling_unit + "s, " +
                       std::to_string(x.params.bootstrap_resamples) + " resamples, level " +
                       format_number(x.params.confidence_level) + ", seed " + std::to_string(x.params.seed));
  t.set_meta("censoring", "one-sided exact binomial/Poisson zero-count bound at level " +
                              format_number(x.params.censor_confidence) +
                              "; value = the bound; *_censor says upper_bound/lower_bound/undetermined");
  t.set_meta("granular_temperature_m2_s2", format_number(x.granular_temperature_m2_s2));
  std::vector<std::string> th, nn;
  for (double v : x.theta_by_size_m2_s2) th.push_back(format_number(v));
  for (double v : x.number_density_m3) nn.push_back(format_number(v));
  t.set_meta("theta_by_size_m2_s2", join(th, " "));
  t.set_meta("number_density_m3", join(nn, " "));
  // "value [lo, hi]" of an estimate
  auto est = [](const Estimate& e) {
    return format_number(e.value) + " [" + format_number(e.lo) + ", " + format_number(e.hi) + "]";
  };
  const std::string of_breakages = " of " + format_number(x.daughter_breakages) + " breakages";
  t.set_meta("singlet_only_breakage_fraction", est(x.singlet_only_breakage_fraction) + of_breakages);
  t.set_meta("fraction_particles_above_S", est(x.fraction_particles_above_S));
  t.set_meta("daughters_scope", x.daughters_scope);
  std::vector<std::string> fr;
  for (double v : x.fraction_above_S_by_replicate) fr.push_back(format_number(v));
  t.set_meta("fraction_particles_above_S_by_replicate", join(fr, " "));
  t.set_meta("exchange_breakage_fraction", est(x.exchange_breakage_fraction) + of_breakages +
                                               " (fragments = the two incoming sizes; nan: not counted by these runs)");
  t.set_meta("singlet_only_fraction_without_exchanges", est(x.singlet_only_fraction_without_exchanges));
  for (const auto& n : x.notes) t.meta.emplace_back("note", n);
  constexpr double kRel = 1e-9;  // regenerated from the same stats.json and seed: deterministic
  t.add_column("i", "-");
  t.add_column("j", "-");
  for (const char* base : {"v_a_crit", "v_b_crit"}) {
    t.add_column(std::string(base) + "_m_s", "m/s", kRel, 0);
    t.add_column(std::string(base) + "_lo_m_s", "m/s", kRel, 0);
    t.add_column(std::string(base) + "_hi_m_s", "m/s", kRel, 0);
  }
  t.add_column("d_coll_m", "m", kRel, 0);
  t.add_column("d_coll_lo_m", "m", kRel, 0);
  t.add_column("d_coll_hi_m", "m", kRel, 0);
  t.add_column("collisions", "-");
  t.add_column("agglomerations", "-");
  t.add_column("breakages", "-");
  t.add_column("rebounds", "-");
  t.add_column("omega_m3_s", "1/(m^3 s)", kRel, 0);
  t.add_column("n_i_m3", "1/m^3", kRel, 0);
  t.add_column("n_j_m3", "1/m^3", kRel, 0);
  t.add_column("theta_i_m2_s2", "m^2/s^2", kRel, 0);
  t.add_column("theta_j_m2_s2", "m^2/s^2", kRel, 0);
  t.add_column("sigma2_m2_s2", "m^2/s^2", kRel, 0);
  t.add_column("g0", "-", kRel, 0);
  t.add_column("psi_a", "-", kRel, 0);
  t.add_column("psi_b", "-", kRel, 0);
  t.add_column("v_a_censor", "-");
  t.add_column("v_b_censor", "-");
  t.add_column("d_censor", "-");
  t.add_column("censored", "-");
  for (const auto& r : x.pairs) {
    std::vector<std::string> c;
    auto f = [&](double v) { c.push_back(format_number(v)); };
    f(r.i); f(r.j);
    for (const Estimate* e : {&r.v_a_crit_m_s, &r.v_b_crit_m_s, &r.d_coll_m}) { f(e->value); f(e->lo); f(e->hi); }
    f(r.collisions); f(r.agglomerations); f(r.breakages); f(r.rebounds);
    f(r.omega_m3_s); f(r.n_i_m3); f(r.n_j_m3); f(r.theta_i_m2_s2); f(r.theta_j_m2_s2); f(r.sigma2_m2_s2); f(r.g0);
    f(r.psi_a); f(r.psi_b);
    c.push_back(to_string(r.v_a_crit_m_s.censor));
    c.push_back(to_string(r.v_b_crit_m_s.censor));
    c.push_back(to_string(r.d_coll_m.censor));
    c.push_back(r.censored.empty() ? "none" : join(r.censored, ";"));
    t.add_text_row(std::move(c));
  }
  return t;
}

Json to_json(const ContinuumInputs& x) {
  Json pairs = Json::array();
  for (const auto& r : x.pairs) {
    pairs.push_back(Json{{"i", r.i}, {"j", r.j},
                         {"v_a_crit_m_s", num(r.v_a_crit_m_s.value)}, {"v_a_ci", ci(r.v_a_crit_m_s)},
                         {"v_b_crit_m_s", num(r.v_b_crit_m_s.value)}, {"v_b_ci", ci(r.v_b_crit_m_s)},
                         {"d_coll_m", num(r.d_coll_m.value)}, {"d_ci", ci(r.d_coll_m)},
                         {"collisions", r.collisions}, {"agglomerations", r.agglomerations},
                         {"breakages", r.breakages}, {"censored", r.censored},
                         {"rebounds", r.rebounds},
                         {"v_a_censor", to_string(r.v_a_crit_m_s.censor)},
                         {"v_b_censor", to_string(r.v_b_crit_m_s.censor)},
                         {"d_censor", to_string(r.d_coll_m.censor)},
                         {"omega_m3_s", num(r.omega_m3_s)}, {"sigma2_m2_s2", num(r.sigma2_m2_s2)},
                         {"g0", num(r.g0)}, {"psi_a", num(r.psi_a)}, {"psi_b", num(r.psi_b)}});
  }
  Json th = Json::array(), nn = Json::array();
  for (double v : x.theta_by_size_m2_s2) th.push_back(num(v));
  for (double v : x.number_density_m3) nn.push_back(num(v));
  const auto& sf = x.singlet_only_breakage_fraction;
  const auto& fa = x.fraction_particles_above_S;
  return Json{{"pairs", pairs},
              {"granular_temperature_m2_s2", num(x.granular_temperature_m2_s2)},
              {"singlet_only_breakage_fraction", num(sf.value)},
              {"singlet_only_breakage_fraction_ci", ci(sf)},
              {"daughter_breakages", x.daughter_breakages},
              {"fraction_particles_above_S", num(fa.value)},
              {"fraction_particles_above_S_ci", ci(fa)},
              {"daughters_scope", x.daughters_scope},
              {"fraction_particles_above_S_by_replicate", x.fraction_above_S_by_replicate},
              {"exchange_breakages", num(x.exchange_breakages)},
              {"exchange_breakage_fraction", num(x.exchange_breakage_fraction.value)},
              {"exchange_breakage_fraction_ci", ci(x.exchange_breakage_fraction)},
              {"singlet_only_fraction_without_exchanges", num(x.singlet_only_fraction_without_exchanges.value)},
              {"singlet_only_fraction_without_exchanges_ci", ci(x.singlet_only_fraction_without_exchanges)},
              {"theta_by_size_m2_s2", th},
              {"number_density_m3", nn},
              {"sizes", x.sizes},
              {"replicates", x.replicates},
              {"cells", x.cells},
              {"resampling_unit", x.resampling_unit},
              {"averaging", to_string(x.params.averaging)},
              {"temperature", to_string(x.params.temperature)},
              {"ci_method", to_string(x.params.interval)},
              {"confidence_level", x.params.confidence_level},
              {"bootstrap_resamples", x.params.bootstrap_resamples},
              {"notes", x.notes}};
}

namespace {
// gnuplot expressions of one estimate's value, lower and upper bound (columns c, c+1, c+2 of
// to_table, times scale; an open-ended upper bound 'inf' is drawn up to the value).
struct Figure3Columns {
  std::string v, l, h;
};
Figure3Columns figure3_columns(int c, double scale) {
  const std::string k = format_number(scale);
  Figure3Columns f;
  f.v = "($" + std::to_string(c) + "*" + k + ")";
  f.l = "($" + std::to_string(c + 1) + "*" + k + ")";
  f.h = "(strcol(" + std::to_string(c + 2) + ") eq 'inf' ? " + f.v + " : $" + std::to_string(c + 2) + "*" + k + ")";
  return f;
}
}  // namespace

std::string figure3_gnuplot(const std::string& csv, const std::string& png) {
  // Columns of to_table: 1 i, 2 j, 3-5 v_a (value lo hi), 6-8 v_b, 9-11 d, 25 v_a_censor,
  // 26 v_b_censor, 27 d_censor.  Censored values are drawn as triangles (down: upper bound, up:
  // lower bound) without error bars; an open-ended bootstrap interval (hi = inf) is drawn up to the
  // point only.
  std::string s;
  s += "# Figure 3 of Kellogg et al. 2023: continuum inputs per pair with bootstrap CIs (cohbench extract)\n";
  s += gnuplot_style();
  s += "set terminal @cb_term size 1500,480\n";
  s += "set output '" + png + "'\n";
  // one legend for the three panels, beneath them
  s += "set key at screen 0.5, screen 0.02 center bottom horizontal maxrows 1\nset bmargin 8\n";
  s += "lab(i,j) = sprintf('%d-%d', i, j)\n";
  s += "ok(c) = strcol(c) eq 'none'\nup(c) = strcol(c) eq 'upper_bound'\nlo(c) = strcol(c) eq 'lower_bound'\n";
  s += "set multiplot layout 1,3 title cb_title('Figure 3: continuum inputs per size pair i-j, 95 % bootstrap intervals')\n";
  s += "set xtics rotate by 90\nset xlabel 'size pair i-j'\nset offsets 0.5, 0.5, graph 0.05, graph 0.05\n";
  auto panel = [&](const std::string& title, const std::string& ylabel, int c, int cflag, double scale, bool log) {
    const auto [v, l, h] = figure3_columns(c, scale);
    const std::string fl = std::to_string(cflag);
    s += "set title '" + title + "'\nset ylabel '" + ylabel + "'\n";
    s += log ? "set logscale y\nset format y cb_log\n" : "unset logscale y\nset format y '%g'\n";
    s += "plot '" + csv + "' skip 1 using 0:(ok(" + fl + ") ? " + v + " : NaN):(" + l + "):(" + h +
         "):xtic(lab($1,$2)) with yerrorbars lt 1 title 'estimate, 95 % CI', \\\n";
    s += "     '' skip 1 using 0:(up(" + fl + ") ? " + v + " : NaN) with points lt 2 pt 11 ps 1.5 title 'censored: upper bound', \\\n";
    s += "     '' skip 1 using 0:(lo(" + fl + ") ? " + v + " : NaN) with points lt 3 pt 9 ps 1.5 title 'censored: lower bound'\n";
    s += "unset key\n";
  };
  panel("(a) critical agglomeration speed v_{a,crit,ij}", "v_{a,crit} [m/s]", 3, 25, 1.0, false);
  panel("(b) critical breakage speed v_{b,crit,ij}", "v_{b,crit} [m/s]", 6, 26, 1.0, false);
  panel("(c) collision diameter d_{ij}", "d_{ij} [{/Symbol m}m]", 9, 27, 1e6, true);  // (log: zero-count bounds are large)
  s += "unset multiplot\n";
  return s;
}

std::string figure3_paper_gnuplot(const std::string& csv, const std::string& png, int sizes) {
  // The paper's layout of Figure 3: x = the larger agglomerate size j (i <= j), one marker and
  // colour per partner size i, so the trends Sec. 3.1 discusses (v_a,crit of singlet-agglomerate
  // pairs rising with j, of agglomerate pairs falling) read off directly. Columns as above.
  std::string s;
  s += "# Figure 3 of Kellogg et al. 2023 in the paper's layout (cohbench extract): x = larger size j,\n";
  s += "# marker = partner size i; censored cells as open triangles (down: upper bound, up: lower bound)\n";
  s += gnuplot_style();
  s += "set terminal @cb_term size 1500,480\n";
  s += "set output '" + png + "'\n";
  // one legend for the three panels, beneath them
  s += "set key at screen 0.5, screen 0.02 center bottom horizontal\nset bmargin 7\n";
  s += "ok(c) = strcol(c) eq 'none'\nbound(c) = strcol(c) eq 'upper_bound' || strcol(c) eq 'lower_bound'\n";
  s += "set multiplot layout 1,3 title cb_title('Figure 3 (paper layout): continuum inputs against the larger size j, 95 % bootstrap intervals; open markers: censored bounds')\n";
  s += "set xrange [0.5:" + std::to_string(sizes) + ".5]\nset xtics 1\n";
  s += "set xlabel 'larger agglomerate size j'\n";
  const int points[] = {7, 5, 9, 13, 11, 15, 4, 6};
  auto panel = [&](const std::string& title, const std::string& ylabel, int c, int cflag, double scale, bool log) {
    const auto [v, l, h] = figure3_columns(c, scale);
    const std::string fl = std::to_string(cflag);
    s += "set title '" + title + "'\nset ylabel '" + ylabel + "'\n";
    // speeds span about one decade: 1-2-5 ticks; d_ij spans several (zero-count bounds): 10^n
    if (!log) s += "unset logscale y\nset format y '%g'\nset ytics autofreq\n";
    else if (scale == 1.0) s += "set logscale y\nset format y '%g'\nset ytics (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1)\n";
    else s += "set logscale y\nset format y cb_log\nset ytics autofreq\n";
    s += "plot ";
    for (int i = 1; i <= sizes; ++i) {
      const std::string x = "($2 + " + format_number(0.08 * (i - 0.5 * (sizes + 1))) + ")";
      const std::string sel = "$1 == " + std::to_string(i) + " && ";
      const std::string col = std::to_string((i - 1) % 8 + 1);  // line type of the style
      if (i > 1) s += ", \\\n     ";
      s += "'" + csv + "' skip 1 using " + x + ":(" + sel + "ok(" + fl + ") ? " + v + " : NaN):(" + l + "):(" + h +
           ") with yerrorbars lt " + col + " pt " + std::to_string(points[(i - 1) % 8]) + " title 'partner size " +
           std::to_string(i) + "', \\\n     '' skip 1 using " + x + ":(" + sel + "bound(" + fl + ") ? " + v +
           " : NaN) with points lt " + col + " pt " + std::to_string(points[(i - 1) % 8] - 1) + " ps 1.3 notitle";
    }
    s += "\nunset key\n";
  };
  panel("(a) critical agglomeration speed v_{a,crit,ij}", "v_{a,crit} [m/s]", 3, 25, 1.0, true);
  panel("(b) critical breakage speed v_{b,crit,ij}", "v_{b,crit} [m/s]", 6, 26, 1.0, false);
  panel("(c) collision diameter d_{ij}", "d_{ij} [{/Symbol m}m]", 9, 27, 1e6, true);  // (log: zero-count bounds are large)
  s += "unset multiplot\n";
  return s;
}

}  // namespace cohbench::extraction
