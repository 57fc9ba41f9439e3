// cohbench figure4 — DEM riser vs continuum riser (Kellogg et al. 2023, Fig. 4). See figure4.h.
#include "figure4/figure4.h"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <utility>
#include <exception>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>
#include <tuple>

#include "continuum/inputs_table.h"
#include "continuum/riser_solver.h"
#include "dem/placement.h"
#include "core/atomic_file.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/gnuplot_style.h"
#include "core/json_read.h"
#include "core/validate.h"
#include "coupling/riser_dem.h"
#include "dem/checkpoint.h"
#include "extraction/continuum_inputs.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/radial_distribution.h"
#include "kinetic/success_factors.h"

namespace cohbench::figure4 {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Clock = std::chrono::steady_clock;

bool user_set(const std::vector<std::string>& user, const std::string& key) {
  return std::find(user.begin(), user.end(), key) != user.end();
}

std::string eps_label(double eps) {
  std::ostringstream o;
  o << "eps_" << eps;  // shortest form of the sweep values: eps_0.0075
  return o.str();
}

std::filesystem::path run_dir(const Options& opt, double eps, int k) {
  return opt.out_dir / "dem" / eps_label(eps) / ("r" + std::to_string(k));
}

/// The run's scene: the depth scene at this eps_s.
scene::Scene run_scene(const scene::Scene& depth, double eps) {
  scene::Scene s = depth;
  s.set("riser.solids_fraction", eps, "figure4");
  s.validate();
  return s;
}

/// A run folder must be empty or hold a run of this scene, seed and replicate (checked for every
/// run before any work starts).
void check_existing(const scene::Scene& sc, const Options& opt, int k, const std::filesystem::path& dir) {
  const auto path = dir / dem::kCheckpointFile;
  if (!std::filesystem::exists(path)) return;
  const Json doc = parse_json_file(path);
  const JsonIn cp(doc, path.string());
  if (!cp.is_object() || cp.value("format", std::string()) != coupling::kRiserCheckpointFormat)
    throw InvalidParameter("figure4: " + path.string() + " is not a riser-dem checkpoint; move it away or use another --out");
  scene::Scene saved = scene::Scene::embedded(cp.at("scene_name").get<std::string>());
  saved.apply_toml(cp.at("scene_toml").get<std::string>(), path.string());
  const bool same = saved.to_toml() == sc.to_toml() && cp.at("seed").get<std::uint64_t>() == opt.seed &&
                    cp.at("replicate").get<int>() == k && cp.at("particles_override").get<int>() == 0;
  if (!same)
    throw InvalidParameter("figure4: " + dir.string() + " holds a riser-dem run of another scene, seed or replicate (this depth, " +
                           "seed " + std::to_string(opt.seed) + ", replicate " + std::to_string(k) +
                           " expected); move it away or use another --out");
}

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

/// The inputs with every finite interval drawn once (see InputsBand); rows without intervals
/// (censored, filled, or v_b = inf) are kept.
Table perturbed_inputs(const Table& t, Rng& rng) {
  Table out = t;
  std::normal_distribution<double> z(0.0, 1.0);
  for (const char* q : {"v_a_crit", "v_b_crit", "d_coll"}) {
    const std::string unit = std::string(q) == "d_coll" ? "_m" : "_m_s";
    const int c = t.column_index(std::string(q) + unit), lo = t.column_index(std::string(q) + "_lo" + unit),
              hi = t.column_index(std::string(q) + "_hi" + unit);
    if (c < 0 || lo < 0 || hi < 0) continue;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const double v = std::strtod(t.rows[r][static_cast<std::size_t>(c)].c_str(), nullptr);
      const double a = std::strtod(t.rows[r][static_cast<std::size_t>(lo)].c_str(), nullptr);
      const double b = std::strtod(t.rows[r][static_cast<std::size_t>(hi)].c_str(), nullptr);
      const double x = z(rng);  // drawn for every row so that the stream does not depend on the values
      if (!std::isfinite(v) || !std::isfinite(a) || !std::isfinite(b) || !(v > 0) || a > v || b < v) continue;
      double w = x < 0 ? v + x * (v - a) / 1.959963984540054 : v + x * (b - v) / 1.959963984540054;
      w = std::max(w, 1e-3 * v);  // a speed or diameter stays positive
      out.rows[r][static_cast<std::size_t>(c)] = format_number(w);
    }
  }
  return out;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t k = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(k);
  return k + 1 < v.size() ? v[k] * (1 - f) + v[k + 1] * f : v[k];
}

/// The continuum side at eps: the Result's header and one point per eps (DEM parts empty), with
/// the solver's results (their states start the explanation study's solves).
std::pair<Result, std::vector<continuum::RiserResult>> continuum_run(const continuum::RiserParams& params,
                                                                     const continuum::ContinuumInputs& in,
                                                                     const std::filesystem::path& inputs,
                                                                     const std::vector<double>& eps) {
  const auto tc = Clock::now();
  auto cont = continuum::solve_sweep(params, in, eps, continuum::SteadyOptions{}, nullptr);
  Result res;
  res.continuum_wall_s = std::chrono::duration<double>(Clock::now() - tc).count();
  res.inputs = inputs.string();
  for (const auto& [a, b] : in.filled) res.filled_pairs.push_back(std::to_string(a) + "," + std::to_string(b));
  res.sizes = params.sizes;
  res.target_gas_velocity_m_s = params.target_gas_velocity;
  for (const auto& c : cont) {
    Point p;
    p.dem.eps_s = c.eps_s;
    p.continuum = continuum_point(c, params.rho_s, params.target_gas_velocity);
    res.points.push_back(std::move(p));
  }
  return {std::move(res), std::move(cont)};
}

Json opt_json(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }
Json num_json(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// The explanation study: the continuum's open choices and the inputs' intervals against the DEM.
void explain(Result& res, const scene::Scene& riser_scene, const continuum::ContinuumInputs& in,
             const std::filesystem::path& inputs, const std::vector<double>& eps, const Options& opt, int S,
             const std::vector<continuum::RiserResult>& base) {
  const std::size_t n = eps.size();
  // One eps_s: the direct solve from the default root, then from the paper's initial state, then
  // the auto path (transient warm start) with the simulated time capped at 20 s (see InputsBand).
  auto solve = [&](const continuum::RiserParams& params, const continuum::ContinuumInputs& inp, std::size_t q) {
    continuum::RiserParams p = params;
    p.eps_s = eps[q];
    p.max_time = std::min(p.max_time, 20.0);
    const continuum::RiserRhs rhs(p, inp);
    continuum::SteadyOptions so;
    so.solver = continuum::SteadySolver::Steady;
    so.initial_guess = base[q].state;
    try {
      return continuum::solve_steady(rhs, so, nullptr);
    } catch (const NumericalFailure&) {
    }
    so.initial_guess.clear();
    try {
      return continuum::solve_steady(rhs, so, nullptr);
    } catch (const NumericalFailure&) {
    }
    so.solver = continuum::SteadySolver::Auto;
    return continuum::solve_steady(rhs, so, nullptr);
  };
  for (const auto& ch : open_choices()) {
    ChoiceResult cr;
    cr.choice = ch;
    scene::Scene sc = riser_scene;
    sc.set_from_assignment(ch.assignment);
    sc.validate();
    const continuum::RiserParams params = continuum::riser_params(sc);
    for (std::size_t q = 0; q < n; ++q) {
      const auto& d = res.points[q].dem;
      std::vector<double> phi(static_cast<std::size_t>(S), kNaN);
      std::vector<std::optional<double>> ratio(static_cast<std::size_t>(S));
      std::vector<bool> in_ci(static_cast<std::size_t>(S), false);
      double jt = kNaN;
      std::string why;
      try {
        const auto r = solve(params, in, q);
        jt = r.total_entrainment;
        for (int i = 0; i < S; ++i) {
          const std::size_t k = static_cast<std::size_t>(i);
          phi[k] = r.phi(i);
          ratio[k] = d.phi[k].value > 0 ? std::optional<double>(phi[k] / d.phi[k].value) : std::nullopt;
          in_ci[k] = phi[k] >= d.phi[k].lo && phi[k] <= d.phi[k].hi;
        }
      } catch (const std::exception& e) {
        why = e.what();
      }
      cr.eps_s.push_back(eps[q]);
      cr.total_entrainment.push_back(jt);
      cr.total_rel_error.push_back(jt / d.total_entrainment.value - 1.0);
      cr.phi.push_back(phi);
      cr.phi_ratio.push_back(ratio);
      cr.phi_in_ci.push_back(in_ci);
      cr.failure.push_back(why);
    }
    res.choices.push_back(std::move(cr));
  }
  if (opt.input_samples <= 0) return;
  const Table t = Table::read(inputs);
  if (t.column_index("v_a_crit_lo_m_s") < 0) {
    res.inputs_band_note = inputs.string() + " has no interval columns (v_a_crit_lo_m_s, ...): no band";
    return;
  }
  const continuum::RiserParams params = continuum::riser_params(riser_scene);
  Rng rng = make_rng(opt.seed, 0xf19u);
  std::vector<std::vector<std::vector<double>>> phi(n, std::vector<std::vector<double>>(static_cast<std::size_t>(S)));
  std::vector<std::vector<double>> total(n);
  for (int b = 0; b < opt.input_samples; ++b) {
    const Table tb = perturbed_inputs(t, rng);
    const auto inb = continuum::parse_continuum_inputs(tb, S, inputs.string() + " (interval sample)");
    bool ok = true;
    for (std::size_t q = 0; q < n; ++q) {
      try {
        const auto r = solve(params, inb, q);
        total[q].push_back(r.total_entrainment);
        for (int i = 0; i < S; ++i) phi[q][static_cast<std::size_t>(i)].push_back(r.phi(i));
      } catch (const std::exception& e) {
        ok = false;  // counted; a point whose steady state is not found is not used
        if (res.inputs_band_note.empty())
          res.inputs_band_note = "first failed solve (sample " + std::to_string(b) + ", eps_s " + format_number(eps[q]) + "): " + e.what();
      }
    }
    ++res.inputs_samples;
    if (!ok) ++res.inputs_failures;
  }
  for (std::size_t q = 0; q < n; ++q) {
    InputsBand band;
    band.eps_s = eps[q];
    const auto& d = res.points[q].dem;
    for (int i = 0; i < S; ++i) {
      const auto& v = phi[q][static_cast<std::size_t>(i)];
      band.phi_lo.push_back(percentile(v, 0.025));
      band.phi_hi.push_back(percentile(v, 0.975));
      const auto& e = d.phi[static_cast<std::size_t>(i)];
      band.overlaps_dem.push_back(band.phi_hi.back() >= e.lo && band.phi_lo.back() <= e.hi);
    }
    band.total_lo = percentile(total[q], 0.025);
    band.total_hi = percentile(total[q], 0.975);
    band.total_overlaps_dem = band.total_hi >= d.total_entrainment.lo && band.total_lo <= d.total_entrainment.hi;
    res.inputs_band.push_back(std::move(band));
  }
}

}  // namespace

std::vector<Choice> open_choices() {
  return {{"generation split 1/2", "continuum.generation_split=equal"},
          {"gas damping on", "continuum.gas_damping=true"},
          {"no birth/death energy", "continuum.birth_death_energy=none"},
          {"Eq. 22 from v_a_crit_11", "closures.eeff_lower_limit=singlet"},
          {"dense drag branch at 0.01", "continuum.drag_branch_at_switch=dense"},
          {"like pairs as printed", "continuum.like_pair_counting=printed"},
          {"no gas weight", "continuum.gas_gravity=none"},
          {"exact r-series", "closures.r_series=exact"}};
}

const char* to_string(Depth d) {
  switch (d) {
    case Depth::Quick: return "quick";
    case Depth::Default: return "default";
    case Depth::Full: return "full";
  }
  return "?";
}

double t95(int dof) {
  if (dof < 1) return kNaN;
  return gsl_cdf_tdist_Pinv(0.975, static_cast<double>(dof));
}

std::filesystem::path default_inputs() {
  return std::filesystem::path(COHBENCH_SOURCE_DIR) / "reference-data" / "full-ensemble-continuum-inputs.csv";
}

scene::Scene depth_scene(scene::Scene s, Depth d, const std::vector<std::string>& user_keys) {
  const std::string origin = std::string("figure4 --") + to_string(d);
  auto set = [&](const std::string& key, double v) {
    if (!user_set(user_keys, key)) s.set(key, v, origin);
  };
  const double cell = s.real("riser.grid_ratio") * s.real("particle.diameter");
  if (d != Depth::Full) {  // the `riser-dem --quick` box: 12 x 56 x 12 cells of 2 d_1
    set("riser.width", 12 * cell);
    set("riser.height", 56 * cell);
  }
  if (d == Depth::Quick) {
    set("riser.duration", 0.05);
    set("riser.averaging_start", 0.03);
    set("riser.output_interval", 5e-4);
    set("riser.checkpoint_interval", 0.01);
  } else if (d == Depth::Default) {
    set("riser.duration", 1.0);
    set("riser.averaging_start", 0.5);
    set("riser.checkpoint_interval", 0.05);
  }
  s.validate();
  return s;
}

Result run(const scene::Scene& riser_scene, const Options& opt, const std::vector<std::string>& user_keys,
           ProgressSink* progress) {
  const auto t0 = Clock::now();
  require(!opt.out_dir.empty(), "--out", "(empty)", "must name the output folder");
  require_in_range("--replicates", opt.replicates, Range::closed(1, 1000));
  require_in_range("--jobs", opt.jobs, Range::closed(0, 4096));
  scene::Scene depth = depth_scene(riser_scene, opt.depth, user_keys);
  if (opt.collisions) {
    depth.set("riser.collision_tracking", true, "figure4 --collisions");
    depth.validate();
  }
  const std::vector<double> eps = opt.eps_values.empty() ? depth.reals("riser.solids_fraction_sweep") : opt.eps_values;
  for (std::size_t q = 0; q < eps.size(); ++q) {
    require_in_range("--eps-s", eps[q], Range::open(0.0, 0.64));
    continuum::require_continuum_solids_fraction("--eps-s", eps[q]);  // the continuum side runs at every eps_s
    if (!(eps[q] < dem::kMaxPlacementSolidsFraction))  // and the DEM side, placed at random
      throw InvalidParameter("--eps-s = " + format_number(eps[q]) + ": must be in (0, " +
                             format_number(dem::kMaxPlacementSolidsFraction) +
                             ") for the DEM riser (random sequential addition of the particles jams near 0.38)");
    // one run folder per eps_s: a repeated value would have two workers write the same run
    if (std::find(eps.begin(), eps.begin() + static_cast<std::ptrdiff_t>(q), eps[q]) != eps.begin() + static_cast<std::ptrdiff_t>(q))
      throw InvalidParameter("--eps-s = " + format_number(eps[q]) + ": given twice; each eps_s must appear once");
  }
  // Everything that can be refused is checked before the first run: the inputs table, the
  // continuum parameters and every existing run folder.
  const continuum::RiserParams params = continuum::riser_params(riser_scene);
  const std::filesystem::path inputs = opt.inputs.empty() ? default_inputs() : opt.inputs;
  const continuum::ContinuumInputs in = continuum::read_continuum_inputs(inputs, params.sizes);
  struct Job {
    double eps;
    int k;
    std::filesystem::path dir;
    scene::Scene sc;
  };
  std::vector<Job> jobs;
  for (double e : eps) {
    const scene::Scene sc = run_scene(depth, e);
    for (int k = 0; k < opt.replicates; ++k) {
      Job j{e, k, run_dir(opt, e, k), sc};
      check_existing(j.sc, opt, k, j.dir);
      jobs.push_back(std::move(j));
    }
  }
  std::filesystem::create_directories(opt.out_dir);

  // The DEM runs, one per worker, each single-threaded.
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = std::max(1, std::min<int>(static_cast<int>(jobs.size()), opt.jobs > 0 ? opt.jobs : hw));
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex mu;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t q = next++; q < jobs.size(); q = next++) {
      {
        std::lock_guard<std::mutex> lock(mu);
        if (failure || stop_requested(opt.stop)) return;
      }
      try {
        const Job& j = jobs[q];
        coupling::RiserDemOptions o;
        o.stop = opt.stop;
        o.seed = opt.seed;
        o.replicate = j.k;
        o.threads = 1;
        o.out_dir = j.dir;
        if (std::filesystem::exists(j.dir / dem::kCheckpointFile))
          coupling::resume_riser_dem(j.dir, o);  // a finished run returns at once
        else
          coupling::run_riser_dem(j.sc, o);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure) failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mu);  // the sink is not thread-safe
      report_progress(progress, 0.95 * static_cast<double>(++done) / static_cast<double>(jobs.size()), "figure4: DEM runs");
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < workers; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (stop_requested(opt.stop)) {  // the runs in progress wrote their checkpoints; nothing else is written
    Result stopped;
    stopped.interrupted = true;
    stopped.depth = opt.depth;
    stopped.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return stopped;
  }

  // The continuum at the same eps_s, then the DEM points beside it.
  auto [res, cont] = continuum_run(params, in, inputs, eps);
  res.depth = opt.depth;
  const int blocks = static_cast<int>(depth.integer("riser.summary_blocks"));
  for (std::size_t q = 0; q < eps.size(); ++q) {
    std::vector<std::filesystem::path> dirs;
    for (int k = 0; k < opt.replicates; ++k) dirs.push_back(run_dir(opt, eps[q], k));
    const auto spec = coupling::riser_dem_spec(run_scene(depth, eps[q]));
    DemPoint d = dem_point(eps[q], dirs, params.sizes, blocks, params.target_gas_velocity,
                           spec.density_kg_m3 * spec.solids_fraction);
    Point pt = compare(std::move(d), std::move(res.points[q].continuum));
    const double va = in.v_a_crit(0, 0);  // Eq. (18) with sigma^2 = 2 theta (like singlets, 3 dof)
    auto psi = [va](double th) { return th > 0 && std::isfinite(th) ? kinetic::psi_agglomeration(va, 2.0 * th) : kNaN; };
    pt.psi_a11_continuum = psi(pt.continuum.theta[0]);
    pt.psi_a11_dem_global = psi(pt.dem.theta_global);
    pt.psi_a11_dem_local = psi(pt.dem.theta_local);
    pt.dem.box_volume_m3 = spec.box_m[0] * spec.box_m[1] * spec.box_m[2];
    pt.collision_checks = collision_checks(pt.dem, pt.continuum, in, spec.diameter_m, spec.solids_fraction);
    const auto& dc = pt.dem.collisions;
    pt.singlet_only_breakage_fraction = dc.present && dc.breakages > 0 ? dc.singlet_only_breakages / dc.breakages : kNaN;
    res.points[q] = std::move(pt);
  }
  if (opt.explain) explain(res, riser_scene, in, inputs, eps, opt, params.sizes, cont);
  double worst = 0;
  for (const auto& p : res.points) {
    if (std::isfinite(p.total_entrainment_rel_error))
      res.max_total_rel_error = std::max(res.max_total_rel_error, std::abs(p.total_entrainment_rel_error));
    for (std::size_t i = 0; i < p.phi_ratio.size(); ++i) {
      const auto& r = p.phi_ratio[i];
      if (!r || !(*r > 0) || !std::isfinite(*r)) continue;
      if (std::abs(std::log(*r)) > worst || !res.worst_phi_ratio) {
        worst = std::abs(std::log(*r));
        res.worst_phi_ratio = *r;
        res.worst_phi_eps_s = p.dem.eps_s;
        res.worst_phi_size = static_cast<int>(i) + 1;
      }
    }
  }
  res.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();

  // Outputs (atomic writes).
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
  report_progress(progress, 1.0, "figure4");
  return res;
}

Result continuum_side(const scene::Scene& riser_scene, const std::filesystem::path& inputs_in, const std::vector<double>& eps_in) {
  const continuum::RiserParams params = continuum::riser_params(riser_scene);
  const std::filesystem::path inputs = inputs_in.empty() ? default_inputs() : inputs_in;
  const continuum::ContinuumInputs in = continuum::read_continuum_inputs(inputs, params.sizes);
  const std::vector<double> eps = eps_in.empty() ? riser_scene.reals("riser.solids_fraction_sweep") : eps_in;
  return continuum_run(params, in, inputs, eps).first;
}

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

}  // namespace cohbench::figure4
