// cohbench figure4 — what figure4 writes: the tables, the --json document, the gnuplot script,
// and run()'s outputs. See figure4.h.
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include "core/atomic_file.h"
#include "core/gnuplot_style.h"
#include "core/validate.h"
#include "figure4/figure4.h"
#include "figure4/internal.h"

namespace cohbench::figure4 {

namespace {
using detail::kNaN;

Json opt_json(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }
Json num_json(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

Table dem_table(const Result& r) {
  Table t;
  const int S = r.sizes;
  t.add_column("eps_s", "-");
  for (int k = 1; k <= S; ++k)
    for (const char* s : {"", "_lo", "_hi"}) t.add_column("phi_" + std::to_string(k) + s, "-", 1e-6, 1e-10);
  for (int k = 1; k <= S; ++k)
    for (const char* s : {"", "_lo", "_hi"}) t.add_column("J_" + std::to_string(k) + s + "_kg_m2_s", "kg/(m^2 s)", 1e-6, 1e-10);
  for (const char* s : {"", "_lo", "_hi"}) t.add_column(std::string("J_total") + s + "_kg_m2_s", "kg/(m^2 s)", 1e-6, 1e-10);
  for (const char* s : {"", "_lo", "_hi"}) t.add_column(std::string("fraction_above_S") + s, "-", 1e-6, 1e-10);
  t.add_column("J_total_sizes_kg_m2_s", "kg/(m^2 s)", 1e-6, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("slip_" + std::to_string(k) + "_m_s", "m/s", 1e-6, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("theta_" + std::to_string(k) + "_m2_s2", "m^2/s^2", 1e-6, 1e-14);
  t.add_column("replicates", "-");
  t.add_column("particles", "-");
  t.add_column("steady", "-");
  t.add_column("simulated_time_s", "s");
  t.add_column("window_start_s", "s");
  t.add_column("wall_s", "s", 1e9, 1e9);  // cost, not a result
  t.add_column("dispersion_index", "-", 1e-6, 1e-10);
  t.add_column("axial_rms_over_poisson", "-", 1e-6, 1e-10);
  t.add_column("theta_global_m2_s2", "m^2/s^2", 1e-6, 1e-14);
  t.add_column("theta_local_m2_s2", "m^2/s^2", 1e-6, 1e-14);
  for (const auto& p : r.points) {
    const auto& d = p.dem;
    std::vector<double> row{d.eps_s};
    for (const auto& e : d.phi) row.insert(row.end(), {e.value, e.lo, e.hi});
    for (const auto& e : d.entrainment) row.insert(row.end(), {e.value, e.lo, e.hi});
    row.insert(row.end(), {d.total_entrainment.value, d.total_entrainment.lo, d.total_entrainment.hi});
    row.insert(row.end(), {d.fraction_above_S.value, d.fraction_above_S.lo, d.fraction_above_S.hi});
    row.push_back(d.total_entrainment_sizes.value);
    row.insert(row.end(), d.slip.begin(), d.slip.end());
    row.insert(row.end(), d.theta.begin(), d.theta.end());
    row.insert(row.end(), {static_cast<double>(d.replicates), static_cast<double>(d.particles), d.steady ? 1.0 : 0.0,
                           d.simulated_time_s, d.window_start_s, d.wall_s, d.dispersion_index, d.axial_rms_over_poisson,
                           d.theta_global, d.theta_local});
    t.add_row(row);
  }
  t.set_meta("figure4_depth", to_string(r.depth));
  t.set_meta("inputs", r.inputs);
  std::string commits;
  for (const auto& p : r.points)
    for (const auto& c : p.dem.run_commits)
      if (commits.find(c) == std::string::npos) commits += (commits.empty() ? "" : " ") + c;
  t.set_meta("run_commits", commits);
  t.set_meta("interval", "95 % Student-t: over the summary's block means (1 replicate) or over replicates");
  t.set_meta("J_total", "all particles (agglomerates above S included); J_total_sizes = sum over sizes 1..S");
  return t;
}

Table continuum_table(const Result& r) {
  Table t;
  const int S = r.sizes;
  t.add_column("eps_s", "-");
  for (int k = 1; k <= S; ++k) t.add_column("phi_" + std::to_string(k), "-", 1e-6, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("J_" + std::to_string(k) + "_kg_m2_s", "kg/(m^2 s)", 1e-6, 1e-10);
  t.add_column("J_total_kg_m2_s", "kg/(m^2 s)", 1e-6, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("u_" + std::to_string(k) + "_m_s", "m/s", 1e-6, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("theta_" + std::to_string(k) + "_m2_s2", "m^2/s^2", 1e-6, 1e-14);
  t.add_column("u_gas_m_s", "m/s", 1e-9, 1e-12);
  t.add_column("frame_shift_m_s", "m/s", 1e-6, 1e-10);
  t.add_column("mass_conservation_error", "-", 0, 1e-9);
  t.add_column("steady_residual", "1/s", 0, 1e-6);
  for (const auto& p : r.points) {
    const auto& c = p.continuum;
    std::vector<double> row{c.eps_s};
    row.insert(row.end(), c.phi.begin(), c.phi.end());
    row.insert(row.end(), c.entrainment.begin(), c.entrainment.end());
    row.push_back(c.total_entrainment);
    row.insert(row.end(), c.u.begin(), c.u.end());
    row.insert(row.end(), c.theta.begin(), c.theta.end());
    row.insert(row.end(), {c.u_gas, c.frame_shift, c.mass_conservation_error, c.steady_residual});
    t.add_row(row);
  }
  t.set_meta("inputs", r.inputs);
  std::string filled;
  for (const auto& f : r.filled_pairs) filled += (filled.empty() ? "" : " ") + f;
  if (!filled.empty()) t.set_meta("filled_pairs", filled);
  return t;
}

Table errors_table(const Result& r) {
  Table t;
  const int S = r.sizes;
  t.add_column("eps_s", "-");
  t.add_column("J_total_rel_error", "-", 1e-6, 1e-9);
  t.add_column("J_total_in_dem_ci", "-");
  for (int k = 1; k <= S; ++k) t.add_column("phi_ratio_" + std::to_string(k), "-", 1e-6, 1e-9);
  for (int k = 1; k <= S; ++k) t.add_column("phi_" + std::to_string(k) + "_in_dem_ci", "-");
  for (int k = 1; k <= S; ++k) t.add_column("J_ratio_" + std::to_string(k), "-", 1e-6, 1e-9);
  t.add_column("dem_fraction_above_S", "-", 1e-6, 1e-10);
  t.add_column("psi_a11_continuum_theta", "-", 1e-6, 1e-12);
  t.add_column("psi_a11_dem_theta_global", "-", 1e-6, 1e-12);
  t.add_column("psi_a11_dem_theta_local", "-", 1e-6, 1e-12);
  for (const auto& p : r.points) {
    std::vector<double> row{p.dem.eps_s, p.total_entrainment_rel_error, p.total_in_ci ? 1.0 : 0.0};
    for (const auto& x : p.phi_ratio) row.push_back(x ? *x : kNaN);
    for (bool b : p.phi_in_ci) row.push_back(b ? 1.0 : 0.0);
    for (const auto& x : p.entrainment_ratio) row.push_back(x ? *x : kNaN);
    row.push_back(p.dem.fraction_above_S.value);
    row.insert(row.end(), {p.psi_a11_continuum, p.psi_a11_dem_global, p.psi_a11_dem_local});
    t.add_row(row);
  }
  t.set_meta("max_total_rel_error", format_number(r.max_total_rel_error));
  t.set_meta("worst_phi_ratio", r.worst_phi_ratio ? format_number(*r.worst_phi_ratio) + " (eps_s " +
                                                        format_number(r.worst_phi_eps_s) + ", size " +
                                                        std::to_string(r.worst_phi_size) + ")"
                                                  : "none");
  return t;
}

Table choices_table(const Result& r) {
  Table t;
  const int S = r.sizes;
  t.add_column("choice", "");
  t.add_column("assignment", "");
  t.add_column("eps_s", "-");
  for (int k = 1; k <= S; ++k) t.add_column("phi_" + std::to_string(k), "-", 1e-6, 1e-10);
  t.add_column("J_total_kg_m2_s", "kg/(m^2 s)", 1e-6, 1e-10);
  t.add_column("J_total_rel_error", "-", 1e-6, 1e-9);
  for (int k = 1; k <= S; ++k) t.add_column("phi_ratio_" + std::to_string(k), "-", 1e-6, 1e-9);
  for (int k = 1; k <= S; ++k) t.add_column("phi_" + std::to_string(k) + "_in_dem_ci", "-");
  auto add = [&](const std::string& name, const std::string& asg, double eps, const std::vector<double>& phi, double jt,
                 double err, const std::vector<std::optional<double>>& ratio, const std::vector<bool>& in) {
    std::vector<std::string> row{name, asg, format_number(eps)};
    for (double v : phi) row.push_back(format_number(v));
    row.push_back(format_number(jt));
    row.push_back(format_number(err));
    for (const auto& x : ratio) row.push_back(x ? format_number(*x) : "nan");
    for (bool b : in) row.push_back(b ? "1" : "0");
    t.add_text_row(row);
  };
  for (const auto& p : r.points) add("default", "", p.dem.eps_s, p.continuum.phi, p.continuum.total_entrainment,
                                     p.total_entrainment_rel_error, p.phi_ratio, p.phi_in_ci);
  std::string failed;
  for (const auto& c : r.choices)
    for (std::size_t q = 0; q < c.eps_s.size(); ++q) {
      if (!c.failure[q].empty())
        failed += (failed.empty() ? "" : "; ") + c.choice.assignment + " at eps_s " + format_number(c.eps_s[q]) + ": " +
                  c.failure[q];
      add(c.choice.name, c.choice.assignment, c.eps_s[q], c.phi[q], c.total_entrainment[q], c.total_rel_error[q],
          c.phi_ratio[q], c.phi_in_ci[q]);
    }
  if (!failed.empty()) t.set_meta("no_steady_state", failed);
  t.set_meta("inputs", r.inputs);
  return t;
}

Table inputs_band_table(const Result& r) {
  Table t;
  const int S = r.sizes;
  t.add_column("eps_s", "-");
  for (int k = 1; k <= S; ++k)
    for (const char* s : {"_lo", "_hi"}) t.add_column("phi_" + std::to_string(k) + s, "-", 1e-3, 1e-10);
  t.add_column("J_total_lo_kg_m2_s", "kg/(m^2 s)", 1e-3, 1e-10);
  t.add_column("J_total_hi_kg_m2_s", "kg/(m^2 s)", 1e-3, 1e-10);
  for (int k = 1; k <= S; ++k) t.add_column("phi_" + std::to_string(k) + "_overlaps_dem_ci", "-");
  t.add_column("J_total_overlaps_dem_ci", "-");
  for (const auto& b : r.inputs_band) {
    std::vector<double> row{b.eps_s};
    for (int k = 0; k < S; ++k) row.insert(row.end(), {b.phi_lo[static_cast<std::size_t>(k)], b.phi_hi[static_cast<std::size_t>(k)]});
    row.insert(row.end(), {b.total_lo, b.total_hi});
    for (bool o : b.overlaps_dem) row.push_back(o ? 1.0 : 0.0);
    row.push_back(b.total_overlaps_dem ? 1.0 : 0.0);
    t.add_row(row);
  }
  t.set_meta("inputs", r.inputs);
  t.set_meta("method", "each finite 95 % interval of v_a_crit, v_b_crit, d_coll drawn as an independent split normal; " +
                           std::to_string(r.inputs_samples) + " samples (" + std::to_string(r.inputs_failures) +
                           " failed solves); 2.5 and 97.5 percentiles");
  return t;
}

Table collisions_table(const Result& r) {
  Table t;
  for (const char* c : {"eps_s", "i", "j", "collisions"}) t.add_column(c, "-");
  for (const char* c : {"psi_a", "psi_a_lo", "psi_a_hi", "psi_a_eq18_dem_theta", "psi_a_eq18_continuum_theta",
                        "psi_a_eq18_dem_theta_local", "psi_a_dem_impacts_below_v_a", "psi_b", "psi_b_lo", "psi_b_hi",
                        "psi_b_eq19_dem_theta", "psi_b_eq19_continuum_theta"})
    t.add_column(c, "-", 1e-6, 1e-12);
  for (const char* c : {"impact_mean_m_s", "impact_mean_eq26_dem_theta_m_s", "impact_mean_eq26_dem_theta_local_m_s"})
    t.add_column(c, "m/s", 1e-6, 1e-12);
  for (const char* c : {"rate_per_m3_s", "rate_eq17_dem_theta_per_m3_s", "rate_eq17_dem_theta_local_per_m3_s"})
    t.add_column(c, "1/(m^3 s)", 1e-6, 1e-12);
  t.add_column("dem_breakages_singlet_only_fraction", "-", 1e-6, 1e-12);
  for (const auto& p : r.points)
    for (const auto& c : p.collision_checks)
      t.add_row({p.dem.eps_s, static_cast<double>(c.i), static_cast<double>(c.j), c.collisions, c.psi_a, c.psi_a_lo,
                 c.psi_a_hi, c.psi_a_eq18_dem, c.psi_a_eq18_continuum, c.psi_a_eq18_dem_local, c.psi_a_dem_impacts, c.psi_b,
                 c.psi_b_lo, c.psi_b_hi, c.psi_b_eq19_dem, c.psi_b_eq19_continuum, c.impact_mean_m_s, c.impact_mean_eq26_dem,
                 c.impact_mean_eq26_dem_local, c.rate_per_m3_s, c.rate_eq17_dem, c.rate_eq17_dem_local,
                 p.singlet_only_breakage_fraction});
  t.set_meta("inputs", r.inputs);
  t.set_meta("definition",
             "the riser DEM's own collisions (riser.collision_tracking, src/coupling/riser_collisions.h; the shear DEM's "
             "definition) started in the averaging window; psi intervals Clopper-Pearson 95 %; Eqs. 17-19, 26 at "
             "sigma^2_ij = 3 theta_i/dof_i + 3 theta_j/dof_j of the DEM's per-size box theta, of the continuum's theta, "
             "or (1,1) at 2 theta_local (bins of 4^3 gas cells); rates per unit volume and time, Eq. 17 with the DEM's "
             "n_i, d_ij of the inputs table and the Lebowitz g0 at the DEM's eps_i");
  return t;
}

Json to_json(const Result& r) {
  Json results = Json::array();
  auto ci = [](const Estimate& e) { return Json::array({num_json(e.lo), num_json(e.hi)}); };
  for (const auto& p : r.points) {
    const auto& d = p.dem;
    const auto& c = p.continuum;
    Json phi = Json::array(), phi_ci = Json::array(), j = Json::array(), j_ci = Json::array(), slip = Json::array(),
         theta = Json::array();
    for (std::size_t i = 0; i < d.phi.size(); ++i) {
      phi.push_back(d.phi[i].value), phi_ci.push_back(ci(d.phi[i]));
      j.push_back(d.entrainment[i].value), j_ci.push_back(ci(d.entrainment[i]));
      slip.push_back(num_json(d.slip[i])), theta.push_back(num_json(d.theta[i]));
    }
    Json dem{{"phi", phi},
             {"phi_ci", phi_ci},
             {"entrainment_kg_m2_s", j},
             {"entrainment_ci_kg_m2_s", j_ci},
             {"total_entrainment_kg_m2_s", d.total_entrainment.value},
             {"total_ci", ci(d.total_entrainment)},
             {"total_entrainment_sizes_kg_m2_s", d.total_entrainment_sizes.value},
             {"fraction_above_S", d.fraction_above_S.value},
             {"fraction_above_S_ci", ci(d.fraction_above_S)},
             {"slip_velocity_m_s", slip},
             {"theta_m2_s2", theta},
             {"replicates", d.replicates},
             {"particles", d.particles},
             {"steady", d.steady},
             {"simulated_time_s", d.simulated_time_s},
             {"averaging_window_s", Json::array({d.window_start_s, d.simulated_time_s})},
             {"wall_s", d.wall_s},
             {"run_dirs", d.run_dirs},
             {"run_commits", d.run_commits},
             {"bookkeeping",
              {{"max_particle_count_error", d.max_particle_count_error},
               {"max_flux_count_error", d.max_flux_count_error},
               {"max_flux_definition_error", d.max_flux_definition_error},
               {"max_frame_error", d.max_frame_error},
               {"momentum_balance_error", d.momentum_balance_error},
               {"gas_mass_error", d.gas_mass_error}}},
             {"structure",
              {{"dispersion_index", num_json(d.dispersion_index)},
               {"axial_rms_over_poisson", num_json(d.axial_rms_over_poisson)},
               {"theta_global_m2_s2", num_json(d.theta_global)},
               {"theta_local_m2_s2", num_json(d.theta_local)}}}};
    Json cont{{"phi", c.phi},
              {"entrainment_kg_m2_s", c.entrainment},
              {"total_entrainment_kg_m2_s", c.total_entrainment},
              {"u_m_s", c.u},
              {"theta_m2_s2", c.theta},
              {"u_gas_m_s", c.u_gas},
              {"frame_shift_m_s", c.frame_shift},
              {"mass_conservation_error", c.mass_conservation_error},
              {"phi_sum_error", c.phi_sum_error},
              {"max_flux_definition_error", c.max_flux_definition_error},
              {"steady_residual", c.steady_residual},
              {"solver_used", c.solver_used}};
    Json ratio = Json::array(), jratio = Json::array(), inci = Json::array();
    for (std::size_t i = 0; i < p.phi_ratio.size(); ++i) {
      ratio.push_back(opt_json(p.phi_ratio[i]));
      jratio.push_back(opt_json(p.entrainment_ratio[i]));
      inci.push_back(static_cast<bool>(p.phi_in_ci[i]));
    }
    results.push_back(Json{{"eps_s", d.eps_s},
                           {"dem", dem},
                           {"continuum", cont},
                           {"total_entrainment_rel_error", num_json(p.total_entrainment_rel_error)},
                           {"phi_ratio", ratio},
                           {"entrainment_ratio", jratio},
                           {"phi_in_dem_ci", inci},
                           {"total_in_dem_ci", p.total_in_ci},
                           {"psi_a11", {{"continuum_theta", num_json(p.psi_a11_continuum)},
                                        {"dem_theta_global", num_json(p.psi_a11_dem_global)},
                                        {"dem_theta_local", num_json(p.psi_a11_dem_local)}}}});
    if (d.collisions.present) {
      Json checks = Json::array();
      for (const auto& c : p.collision_checks)
        checks.push_back({{"i", c.i},
                          {"j", c.j},
                          {"collisions", c.collisions},
                          {"psi_a", num_json(c.psi_a)},
                          {"psi_a_ci", {num_json(c.psi_a_lo), num_json(c.psi_a_hi)}},
                          {"psi_a_eq18_dem_theta", num_json(c.psi_a_eq18_dem)},
                          {"psi_a_eq18_continuum_theta", num_json(c.psi_a_eq18_continuum)},
                          {"psi_a_eq18_dem_theta_local", num_json(c.psi_a_eq18_dem_local)},
                          {"psi_a_dem_impacts_below_v_a", num_json(c.psi_a_dem_impacts)},
                          {"psi_b", num_json(c.psi_b)},
                          {"psi_b_ci", {num_json(c.psi_b_lo), num_json(c.psi_b_hi)}},
                          {"psi_b_eq19_dem_theta", num_json(c.psi_b_eq19_dem)},
                          {"psi_b_eq19_continuum_theta", num_json(c.psi_b_eq19_continuum)},
                          {"impact_mean_m_s", num_json(c.impact_mean_m_s)},
                          {"impact_mean_eq26_dem_theta_m_s", num_json(c.impact_mean_eq26_dem)},
                          {"impact_mean_eq26_dem_theta_local_m_s", num_json(c.impact_mean_eq26_dem_local)},
                          {"rate_per_m3_s", num_json(c.rate_per_m3_s)},
                          {"rate_eq17_dem_theta_per_m3_s", num_json(c.rate_eq17_dem)},
                          {"rate_eq17_dem_theta_local_per_m3_s", num_json(c.rate_eq17_dem_local)}});
      const auto& dc = d.collisions;
      results.back()["collisions"] = {{"pairs", checks},
                                      {"breakages", dc.breakages},
                                      {"singlet_only_breakage_fraction", num_json(p.singlet_only_breakage_fraction)},
                                      {"exchange_breakages", dc.exchange_breakages},
                                      {"fragment_size_counts", dc.fragment_counts},
                                      {"fragments_above_S", dc.fragments_above_S},
                                      {"collisions_above_S", dc.collisions_above_S},
                                      {"restructurings", dc.restructurings},
                                      {"observer_wall_s", dc.observer_wall_s}};
    }
  }
  Json j{{"results", results},
         {"max_total_rel_error", r.max_total_rel_error},
         {"worst_phi_ratio", opt_json(r.worst_phi_ratio)},
         {"depth", to_string(r.depth)},
         {"inputs", r.inputs},
         {"filled_pairs", r.filled_pairs},
         {"sizes", r.sizes},
         {"target_gas_velocity_m_s", r.target_gas_velocity_m_s},
         {"wall_s", r.wall_s},
         {"continuum_wall_s", r.continuum_wall_s}};
  Json choices = Json::array();
  for (const auto& c : r.choices) {
    Json per = Json::array();
    for (std::size_t q = 0; q < c.eps_s.size(); ++q) {
      Json ratio = Json::array();
      for (const auto& x : c.phi_ratio[q]) ratio.push_back(opt_json(x));
      Json phi = Json::array();
      for (double v : c.phi[q]) phi.push_back(num_json(v));
      per.push_back(Json{{"eps_s", c.eps_s[q]},
                         {"phi", phi},
                         {"failure", c.failure[q]},
                         {"total_entrainment_kg_m2_s", num_json(c.total_entrainment[q])},
                         {"total_entrainment_rel_error", num_json(c.total_rel_error[q])},
                         {"phi_ratio", ratio},
                         {"phi_in_dem_ci", c.phi_in_ci[q]}});
    }
    choices.push_back(Json{{"name", c.choice.name}, {"assignment", c.choice.assignment}, {"results", per}});
  }
  j["choices"] = choices;
  Json band = Json::array();
  for (const auto& b : r.inputs_band)
    band.push_back(Json{{"eps_s", b.eps_s},
                        {"phi_lo", b.phi_lo},
                        {"phi_hi", b.phi_hi},
                        {"total_lo_kg_m2_s", b.total_lo},
                        {"total_hi_kg_m2_s", b.total_hi},
                        {"phi_overlaps_dem_ci", b.overlaps_dem},
                        {"total_overlaps_dem_ci", b.total_overlaps_dem}});
  j["inputs_band"] = Json{{"samples", r.inputs_samples}, {"failures", r.inputs_failures}, {"note", r.inputs_band_note}, {"results", band}};
  if (r.worst_phi_ratio) j["worst_phi_ratio_at"] = Json{{"eps_s", r.worst_phi_eps_s}, {"size", r.worst_phi_size}};
  return j;
}

std::string gnuplot_script(int S) {
  // Columns of figure4_dem.csv (1-based): eps 1; phi_k 3k-1 (lo 3k, hi 3k+1); J_k 3S+3k-1;
  // J_total 6S+2 (lo +1, hi +2). figure4_continuum.csv: phi_k 1+k, J_k S+1+k, J_total 2S+2.
  // Both panels on log axes: phi_2 ... phi_S and J_2 ... J_S lie decades below size 1.
  std::ostringstream g;
  g << "# Figure 4 (Kellogg et al. 2023): DEM (points, 95 % intervals) and continuum (lines).\n"
       "# Written by cohbench figure4; run `gnuplot figure4.gp` in this folder.\n"
    << gnuplot_style()
    << "set terminal @cb_term size 900,640\n"
       "set key outside right\nset xlabel 'total solids fraction {/Symbol e}_s'\n"
       "S = "
    << S
    << "\n"
       "lo(x) = x > 0 ? x : 1e-30\n"
       "# a lower bound of 0 (no agglomerate of that size in some replicate) runs off the bottom\n"
       "set logscale y\nset format y cb_log\nset yrange [1e-8:*]\n"
       "set output 'figure4a.png'\n"
       "set title cb_title('Figure 4(a): fraction of particles in each size, DEM (points, 95 % CI) and continuum (lines)')\n"
       "set ylabel 'number fraction {/Symbol f}_i'\n"
       "plot for [k=1:S] 'figure4_dem.csv' using 1:(column(3*k-1)):(lo(column(3*k))):(column(3*k+1)) "
       "with yerrorbars lt k title sprintf('DEM, {/Symbol f}_%d', k), \\\n"
       "     for [k=1:S] 'figure4_continuum.csv' using 1:(column(1+k)) with lines lt k lw 2 "
       "title sprintf('continuum, {/Symbol f}_%d', k)\n"
       "set output 'figure4b.png'\n"
       "set title cb_title('Figure 4(b): entrainment flux, DEM (points, 95 % CI) and continuum (lines)')\n"
       "set ylabel 'entrainment flux J [kg m^{-2} s^{-1}]'\n"
       "plot for [k=1:S] 'figure4_dem.csv' using 1:(column(3*S+3*k-1)):(lo(column(3*S+3*k))):(column(3*S+3*k+1)) "
       "with yerrorbars lt k title sprintf('DEM, J_%d', k), \\\n"
       "     'figure4_dem.csv' using 1:(column(6*S+2)):(lo(column(6*S+3))):(column(6*S+4)) with yerrorbars lt 7 "
       "pt 4 ps 1.6 title 'DEM, J all sizes', \\\n"
       "     for [k=1:S] 'figure4_continuum.csv' using 1:(column(S+1+k)) with lines lt k lw 2 "
       "title sprintf('continuum, J_%d', k), \\\n"
       "     'figure4_continuum.csv' using 1:(column(2*S+2)) with lines lt 7 dt 2 lw 2 title 'continuum, J all sizes'\n";
  return g.str();
}

namespace detail {

void write_outputs(const Result& res, const Options& opt, const std::filesystem::path& inputs) {
  const std::string gen = std::string("cohbench figure4") +
                          (opt.depth == Depth::Default ? std::string() : std::string(" --") + to_string(opt.depth)) +
                          (opt.collisions ? " --collisions" : "") + " --out " + opt.out_dir.string() + " --inputs " +
                          inputs.string();
  for (auto [name, t] : {std::pair<const char*, Table>{"figure4_dem.csv", dem_table(res)},
                         std::pair<const char*, Table>{"figure4_continuum.csv", continuum_table(res)},
                         std::pair<const char*, Table>{"figure4_errors.csv", errors_table(res)}}) {
    t.stamp_provenance(gen);
    t.write(opt.out_dir / name);
  }
  if (opt.explain) {
    Table c = choices_table(res);
    c.stamp_provenance(gen);
    c.write(opt.out_dir / "figure4_choices.csv");
    if (!res.inputs_band.empty()) {
      Table b = inputs_band_table(res);
      b.stamp_provenance(gen);
      b.write(opt.out_dir / "figure4_inputs_band.csv");
    }
  }
  if (std::any_of(res.points.begin(), res.points.end(), [](const Point& p) { return p.dem.collisions.present; })) {
    Table c = collisions_table(res);
    c.stamp_provenance(gen);
    c.write(opt.out_dir / "figure4_collisions.csv");
  }
  write_file_atomic(opt.out_dir / "figure4.json", to_json(res).dump(2) + "\n");
  if (opt.plots) write_file_atomic(opt.out_dir / "figure4.gp", gnuplot_script(res.sizes));  // the CLI draws it
}

}  // namespace detail

}  // namespace cohbench::figure4
