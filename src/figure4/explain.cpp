// cohbench figure4 — the explanation study: the continuum under each of its open choices, and
// with the inputs drawn from their 95 % intervals, against the DEM. See figure4.h (InputsBand).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <random>

#include "continuum/inputs_table.h"
#include "continuum/riser_solver.h"
#include "core/error.h"
#include "core/validate.h"
#include "figure4/figure4.h"
#include "figure4/internal.h"

namespace cohbench::figure4 {

namespace detail {
namespace {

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

}  // namespace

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

}  // namespace detail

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

}  // namespace cohbench::figure4
