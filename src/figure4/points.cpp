// cohbench figure4 — each eps_s's DEM point (statistics over the replicates' summaries, the
// bookkeeping over their checkpoints, the collision checks), its continuum point, and the two
// compared. See figure4.h.
#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>
#include <utility>

#include "continuum/inputs_table.h"
#include "continuum/riser_solver.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/json_read.h"
#include "dem/checkpoint.h"
#include "extraction/continuum_inputs.h"
#include "figure4/figure4.h"
#include "figure4/internal.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/radial_distribution.h"
#include "kinetic/success_factors.h"

namespace cohbench::figure4 {

namespace detail {
namespace {

Estimate point_estimate(const std::vector<double>& means, const std::vector<double>& stderrs, int blocks) {
  const std::size_t r = means.size();
  if (r == 0) return {kNaN, kNaN, kNaN};
  if (r == 1) {
    const double h = t95(blocks - 1) * stderrs[0];
    return {means[0], means[0] - h, means[0] + h};
  }
  double m = 0;
  for (double v : means) m += v;
  m /= static_cast<double>(r);
  double var = 0;
  for (double v : means) var += (v - m) * (v - m);
  var /= static_cast<double>(r - 1);
  const double h = t95(static_cast<int>(r) - 1) * std::sqrt(var / static_cast<double>(r));
  return {m, m - h, m + h};
}

double num_or_nan(const Json& j) { return j.is_number() ? j.get<double>() : kNaN; }

/// Adds one replicate's `collisions` summary (riser_collisions.h) to c. first: the first replicate
/// (present starts true there; a replicate without it makes the whole point absent).
void add_collisions(DemCollisions& c, const Json& s, bool first, int sizes) {
  if (first) {
    c = DemCollisions{};
    c.present = s.contains("collisions");
    c.fragment_counts.assign(static_cast<std::size_t>(sizes), 0.0);
  }
  if (!c.present) return;
  if (!s.contains("collisions")) {
    c = DemCollisions{};
    return;
  }
  const Json& j = s.at("collisions");
  for (const auto& p : j.at("pairs")) {
    const int i = p.at("i").get<int>(), k = p.at("j").get<int>();
    auto it = std::find_if(c.pairs.begin(), c.pairs.end(), [&](const DemPairCollisions& q) { return q.i == i && q.j == k; });
    if (it == c.pairs.end()) {
      c.pairs.push_back(DemPairCollisions{});
      it = c.pairs.end() - 1;
      it->i = i, it->j = k;
    }
    it->collisions += p.at("collisions").get<double>();
    it->agglomerations += p.at("agglomerations").get<double>();
    it->breakages += p.at("breakages").get<double>();
    it->rebounds += p.at("rebounds").get<double>();
    const double n = p.at("impacts").get<double>();
    it->impacts += n;
    if (n > 0) it->impact_mean_m_s += n * p.at("impact_speed_mean_m_s").get<double>();  // a sum until dem_point ends
    it->rate_per_m3_s += p.at("rate_per_m3_s").get<double>();
  }
  std::sort(c.pairs.begin(), c.pairs.end(), [](const auto& a, const auto& b) { return std::pair(a.i, a.j) < std::pair(b.i, b.j); });
  const Json& h = j.at("impact_speed_11");
  c.impact_bin_m_s = h.at("bin_m_s").get<double>();
  const auto counts = h.at("counts").get<std::vector<double>>();
  if (c.impact_11_counts.empty()) c.impact_11_counts.assign(counts.size(), 0.0);
  for (std::size_t b = 0; b < counts.size() && b < c.impact_11_counts.size(); ++b) c.impact_11_counts[b] += counts[b];
  c.impact_11_above += h.at("above_range").get<double>();
  const Json& dg = j.at("daughters");
  c.breakages += dg.at("breakages").get<double>();
  c.singlet_only_breakages += dg.at("singlet_only").get<double>();
  c.exchange_breakages += dg.value("exchanges", 0.0);
  const auto fr = dg.at("fragment_size_counts").get<std::vector<double>>();
  for (std::size_t k = 0; k < fr.size() && k < c.fragment_counts.size(); ++k) c.fragment_counts[k] += fr[k];
  c.fragments_above_S += dg.at("fragments_above_S").get<double>();
  c.collisions_above_S += j.at("collisions_above_S").get<double>();
  c.restructurings += j.at("restructurings").get<double>();
  c.observer_wall_s += j.at("observer_wall_s").get<double>();
}

}  // namespace

/// Eqs. (17)-(19), (26) at the DEM's own state against its own collisions (CollisionCheck).
std::vector<CollisionCheck> collision_checks(const DemPoint& d, const ContinuumPoint& cont,
                                             const continuum::ContinuumInputs& in, double d1_m, double eps_s) {
  std::vector<CollisionCheck> out;
  if (!d.collisions.present) return out;
  const int S = static_cast<int>(d.phi.size());
  std::vector<double> dk, eps_k;
  for (int k = 0; k < S; ++k) {
    dk.push_back(d1_m * std::cbrt(k + 1.0));  // d_i = d_1 i^(1/3), as the continuum
    eps_k.push_back(std::max(0.0, d.phi[static_cast<std::size_t>(k)].value) * eps_s);
  }
  const auto g0 = kinetic::lebowitz_g0_matrix(dk, eps_k);  // App. B
  const double vp1 = constants::kPi / 6.0 * d1_m * d1_m * d1_m;
  auto n_of = [&](int k) { return eps_k[static_cast<std::size_t>(k - 1)] / (k * vp1); };  // [1/m^3]
  auto dof = [](int k) { return static_cast<double>(kinetic::dof_for_size(k)); };
  auto sigma2 = [&](double ti, int i, double tj, int j) {
    return ti > 0 && tj > 0 && std::isfinite(ti) && std::isfinite(tj) ? kinetic::relative_velocity_variance(ti, dof(i), tj, dof(j))
                                                                        : kNaN;
  };
  for (const auto& p : d.collisions.pairs) {
    if (p.j > S || p.collisions <= 0) continue;
    CollisionCheck c;
    c.i = p.i, c.j = p.j;
    c.collisions = p.collisions;
    c.psi_a = p.agglomerations / p.collisions;
    c.psi_b = p.breakages / p.collisions;
    std::tie(c.psi_a_lo, c.psi_a_hi) = extraction::clopper_pearson(p.agglomerations, p.collisions, 0.95);
    std::tie(c.psi_b_lo, c.psi_b_hi) = extraction::clopper_pearson(p.breakages, p.collisions, 0.95);
    const std::size_t a = static_cast<std::size_t>(p.i - 1), b = static_cast<std::size_t>(p.j - 1);
    const double va = in.v_a_crit(p.i - 1, p.j - 1), vb = in.v_b_crit(p.i - 1, p.j - 1), dij = in.d_coll(p.i - 1, p.j - 1);
    const double s_dem = sigma2(d.theta[a], p.i, d.theta[b], p.j);
    const double s_cont = sigma2(cont.theta[a], p.i, cont.theta[b], p.j);
    const bool one_one = p.i == 1 && p.j == 1;
    const double s_loc = one_one && d.theta_local > 0 && std::isfinite(d.theta_local) ? 2.0 * d.theta_local : kNaN;
    auto psa = [va](double s2) { return std::isfinite(s2) && std::isfinite(va) ? kinetic::psi_agglomeration(va, s2) : kNaN; };
    auto psb = [vb](double s2) {
      return std::isfinite(s2) && !std::isnan(vb) ? (std::isinf(vb) ? 0.0 : kinetic::psi_breakage(vb, s2)) : kNaN;
    };
    c.psi_a_eq18_dem = psa(s_dem), c.psi_a_eq18_continuum = psa(s_cont), c.psi_a_eq18_dem_local = psa(s_loc);
    c.psi_b_eq19_dem = psb(s_dem), c.psi_b_eq19_continuum = psb(s_cont);
    c.psi_a_dem_impacts = kNaN;
    if (one_one && std::isfinite(va)) {
      const auto& h = d.collisions.impact_11_counts;
      const double w = d.collisions.impact_bin_m_s;
      double below = 0, total = d.collisions.impact_11_above;
      for (std::size_t q = 0; q < h.size(); ++q) {
        total += h[q];
        const double lo = q * w, hi = (q + 1) * w;
        below += h[q] * std::clamp((va - lo) / (hi - lo), 0.0, 1.0);  // linear within a bin
      }
      c.psi_a_dem_impacts = total > 0 ? below / total : kNaN;
    }
    c.impact_mean_m_s = p.impact_mean_m_s;
    auto mean26 = [](double s2) { return std::isfinite(s2) ? std::sqrt(s2 * constants::kPi / 2.0) : kNaN; };  // Eq. (26)
    c.impact_mean_eq26_dem = mean26(s_dem), c.impact_mean_eq26_dem_local = mean26(s_loc);
    c.rate_per_m3_s = p.rate_per_m3_s;
    auto rate17 = [&](double s2) {  // Eq. (17), distinct events (docs/conventions.md)
      return std::isfinite(s2) && std::isfinite(dij)
                 ? kinetic::collision_frequency(n_of(p.i), n_of(p.j), dij, g0[a][b], s2, p.i == p.j)
                 : kNaN;
    };
    c.rate_eq17_dem = rate17(s_dem), c.rate_eq17_dem_local = rate17(s_loc);
    out.push_back(c);
  }
  return out;
}

/// The DEM point of one eps_s from its finished runs.
/// rho_eps: rho_s eps_s of the runs (the spec's eps_s after rounding N, as their J uses) [kg/m^3].
DemPoint dem_point(double eps, const std::vector<std::filesystem::path>& dirs, int sizes, int blocks, double target,
                   double rho_eps) {
  DemPoint d;
  d.eps_s = eps;
  d.replicates = static_cast<int>(dirs.size());
  const std::size_t S = static_cast<std::size_t>(sizes);
  std::vector<std::vector<double>> phi(S), phi_se(S), j(S), j_se(S), slip(S), theta(S);
  std::vector<double> jt, jt_se, js, js_se, above, above_se;
  double disp = 0, axial = 0, thg = 0, thl = 0;
  for (const auto& dir : dirs) {
    const Json s = parse_json_file(dir / "summary.json");
    d.particles = s.at("particles").get<int>();
    // the summary's block means: min(blocks, samples) of them (coupling/riser_run.cpp block_mean)
    blocks = std::min(blocks, s.at("averaging_samples").get<int>());
    d.simulated_time_s = s.at("simulated_time_s").get<double>();
    d.window_start_s = s.at("averaging_window_s").at(0).get<double>();
    d.wall_s += s.at("wall_s").get<double>();
    d.steady = d.steady && s.at("steady").get<bool>();
    d.momentum_balance_error = std::max(d.momentum_balance_error, s.at("momentum_balance_error").get<double>());
    d.gas_mass_error = std::max(d.gas_mass_error, s.at("gas_mass_error").get<double>());
    for (std::size_t i = 0; i < S; ++i) {
      phi[i].push_back(s.at("phi").at(i).get<double>());
      phi_se[i].push_back(s.at("phi_stderr").at(i).get<double>());
      j[i].push_back(s.at("entrainment_kg_m2_s").at(i).get<double>());
      j_se[i].push_back(s.at("entrainment_stderr_kg_m2_s").at(i).get<double>());
      slip[i].push_back(num_or_nan(s.at("slip_velocity_m_s").at(i)));
      theta[i].push_back(num_or_nan(s.at("theta_m2_s2").at(i)));
    }
    if (!s.contains("total_entrainment_all_kg_m2_s"))
      throw InvalidParameter("figure4: " + (dir / "summary.json").string() +
                             " has no total_entrainment_all_kg_m2_s (a run made before figure4 existed); rerun it");
    jt.push_back(s.at("total_entrainment_all_kg_m2_s").get<double>());
    jt_se.push_back(s.at("total_entrainment_all_stderr_kg_m2_s").get<double>());
    js.push_back(s.at("total_entrainment_kg_m2_s").get<double>());
    js_se.push_back(s.at("total_entrainment_stderr_kg_m2_s").get<double>());
    above.push_back(s.at("fraction_above_S").get<double>());
    above_se.push_back(s.at("fraction_above_S_stderr").get<double>());
    auto opt = [&](const char* key) { return s.contains(key) ? num_or_nan(s.at(key)) : kNaN; };
    disp += opt("dispersion_index"), axial += opt("axial_rms_over_poisson");
    thg += opt("theta_global_m2_s2"), thl += opt("theta_local_m2_s2");
    d.run_dirs.push_back(dir.string());
    add_collisions(d.collisions, s, dir == dirs.front(), sizes);
    // bookkeeping over the window's samples (the checkpoint holds every sample)
    const Json cp = parse_json_file(dir / dem::kCheckpointFile);
    for (const auto& c : cp.at("run_commits"))
      if (std::find(d.run_commits.begin(), d.run_commits.end(), c.get<std::string>()) == d.run_commits.end())
        d.run_commits.push_back(c.get<std::string>());
    for (const auto& row : cp.at("rows")) {
      if (row.at("t").get<double>() < d.window_start_s) continue;
      double sum_phi = row.at("phi_above").get<double>(), sum_j = num_or_nan(row.at("flux_above"));
      const double j_all = num_or_nan(row.at("flux_all"));
      for (std::size_t i = 0; i < S; ++i) {
        const double p = row.at("phi").at(i).get<double>(), f = row.at("flux").at(i).get<double>();
        const double u = row.at("u").at(i).get<double>(), sl = row.at("slip").at(i).get<double>();
        sum_phi += p;
        sum_j += f;
        d.max_flux_definition_error = std::max(d.max_flux_definition_error, std::abs(f - rho_eps * p * u) / (rho_eps * target));
        if (p > 0) d.max_frame_error = std::max(d.max_frame_error, std::abs((target - u) - sl) / target);
      }
      d.max_particle_count_error = std::max(d.max_particle_count_error, std::abs(sum_phi - 1.0));
      const double scale = std::max(std::abs(j_all), 1e-300);
      d.max_flux_count_error = std::max(d.max_flux_count_error, std::abs(sum_j - j_all) / scale);
    }
  }
  for (std::size_t i = 0; i < S; ++i) {
    d.phi.push_back(point_estimate(phi[i], phi_se[i], blocks));
    d.entrainment.push_back(point_estimate(j[i], j_se[i], blocks));
    double sm = 0, tm = 0;
    int ns = 0, nt = 0;
    for (double v : slip[i])
      if (std::isfinite(v)) sm += v, ++ns;
    for (double v : theta[i])
      if (std::isfinite(v)) tm += v, ++nt;
    d.slip.push_back(ns > 0 ? sm / ns : kNaN);
    d.theta.push_back(nt > 0 ? tm / nt : kNaN);
  }
  d.total_entrainment = point_estimate(jt, jt_se, blocks);
  d.total_entrainment_sizes = point_estimate(js, js_se, blocks);
  d.fraction_above_S = point_estimate(above, above_se, blocks);
  const double R = static_cast<double>(dirs.size());
  d.dispersion_index = disp / R, d.axial_rms_over_poisson = axial / R, d.theta_global = thg / R, d.theta_local = thl / R;
  for (auto& p : d.collisions.pairs) {
    p.impact_mean_m_s = p.impacts > 0 ? p.impact_mean_m_s / p.impacts : kNaN;  // summed v_n -> mean
    p.rate_per_m3_s /= R;
  }
  return d;
}

ContinuumPoint continuum_point(const continuum::RiserResult& r, double rho_s, double target) {
  ContinuumPoint c;
  c.eps_s = r.eps_s;
  const int S = static_cast<int>(r.phi.size());
  double sum = 0;
  for (int i = 0; i < S; ++i) {
    c.phi.push_back(r.phi(i));
    c.entrainment.push_back(r.entrainment(i));
    c.theta.push_back(r.theta(i));
    c.u.push_back(r.u(i));
    sum += r.phi(i);
    const double rho_eps = rho_s * r.eps_s;
    c.max_flux_definition_error =
        std::max(c.max_flux_definition_error, std::abs(r.entrainment(i) - rho_eps * r.phi(i) * r.u(i)) / (rho_eps * target));
  }
  c.phi_sum_error = std::abs(sum - 1.0);
  c.total_entrainment = r.total_entrainment;
  c.u_gas = r.u_gas;
  c.frame_shift = r.frame_shift;
  c.mass_conservation_error = r.mass_conservation_error;
  c.steady_residual = r.steady_residual;
  c.solver_used = r.solver_used;
  return c;
}

Point compare(DemPoint d, ContinuumPoint c) {
  Point p;
  const std::size_t S = d.phi.size();
  p.total_entrainment_rel_error =
      d.total_entrainment.value != 0 ? c.total_entrainment / d.total_entrainment.value - 1.0 : kNaN;
  p.total_in_ci = c.total_entrainment >= d.total_entrainment.lo && c.total_entrainment <= d.total_entrainment.hi;
  for (std::size_t i = 0; i < S; ++i) {
    p.phi_ratio.push_back(d.phi[i].value > 0 ? std::optional<double>(c.phi[i] / d.phi[i].value) : std::nullopt);
    p.entrainment_ratio.push_back(d.entrainment[i].value != 0 ? std::optional<double>(c.entrainment[i] / d.entrainment[i].value)
                                                              : std::nullopt);
    p.phi_in_ci.push_back(c.phi[i] >= d.phi[i].lo && c.phi[i] <= d.phi[i].hi);
  }
  p.dem = std::move(d);
  p.continuum = std::move(c);
  return p;
}

}  // namespace detail

double t95(int dof) {
  if (dof < 1) return detail::kNaN;
  return gsl_cdf_tdist_Pinv(0.975, static_cast<double>(dof));
}

}  // namespace cohbench::figure4
