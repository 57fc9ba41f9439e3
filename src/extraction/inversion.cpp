// cohbench extraction — the inversion: the (replicate, interval) cells are merged, ψ_a, ψ_b and ω
// formed from the counts, Eqs. (17)-(19) inverted for d_ij, v_a,crit and v_b,crit, and the
// bootstrap (and jackknife) over replicates gives their intervals. See the model card in
// continuum_inputs.h.
#include "extraction/continuum_inputs.h"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "core/constants.h"
#include "core/error.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/radial_distribution.h"
#include "kinetic/success_factors.h"

namespace cohbench::extraction {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

namespace {

/// Additive sums of one or more (replicate, interval) cells.
struct Aggregate {
  double E = 0, Etp = 0;           // Σ exposure, Σ exposure θ_particle
  std::vector<double> En, Ent, Enf;  // Σ E n_i, Σ E n_i θ_i (finite θ), Σ E n_i (finite θ)
  std::vector<double> C, A, B;       // per pair
  void init(int S) {
    En.assign(S, 0.0); Ent.assign(S, 0.0); Enf.assign(S, 0.0);
    C.assign(pair_count(S), 0.0); A.assign(pair_count(S), 0.0); B.assign(pair_count(S), 0.0);
  }
  void add(const Aggregate& o, double w = 1.0) {
    E += w * o.E; Etp += w * o.Etp;
    for (std::size_t i = 0; i < En.size(); ++i) { En[i] += w * o.En[i]; Ent[i] += w * o.Ent[i]; Enf[i] += w * o.Enf[i]; }
    for (std::size_t q = 0; q < C.size(); ++q) { C[q] += w * o.C[q]; A[q] += w * o.A[q]; B[q] += w * o.B[q]; }
  }
};

Aggregate cell_aggregate(const IntervalStats& iv, int S) {
  Aggregate a;
  a.init(S);
  a.E = iv.exposure_m3_s;
  a.Etp = iv.exposure_m3_s * iv.theta_particle_m2_s2;
  for (int i = 0; i < S; ++i) {
    const double en = iv.exposure_m3_s * iv.number_density_m3[i];
    a.En[i] = en;
    if (std::isfinite(iv.theta_by_size_m2_s2[i])) {
      a.Ent[i] = en * iv.theta_by_size_m2_s2[i];
      a.Enf[i] = en;
    }
  }
  for (int q = 0; q < pair_count(S); ++q) {
    a.C[q] = iv.pairs[q].collisions;
    a.A[q] = iv.pairs[q].agglomerations;
    a.B[q] = iv.pairs[q].breakages;
  }
  return a;
}

struct Setup {
  int S = 0;
  double d1 = 0;
  const ExtractionParams* p = nullptr;
};

/// State (θ_i, n_i, g0_ij) of an aggregate.  θ choice per TemperatureSource.
struct State {
  double theta_p = 0;
  std::vector<double> theta, n;
  std::vector<double> g0;  // per pair
  bool theta_fallback = false;
};

State state_of(const Aggregate& a, const Setup& s) {
  State st;
  st.theta_p = a.E > 0 ? a.Etp / a.E : 0.0;
  st.theta.assign(s.S, st.theta_p);
  st.n.assign(s.S, 0.0);
  for (int i = 0; i < s.S; ++i) {
    st.n[i] = a.E > 0 ? a.En[i] / a.E : 0.0;
    switch (s.p->temperature) {
      case TemperatureSource::PerSize:
        if (a.Enf[i] > 0) st.theta[i] = a.Ent[i] / a.Enf[i];
        else st.theta_fallback = st.theta_fallback || a.En[i] > 0;
        break;
      case TemperatureSource::Particle: break;
      case TemperatureSource::Equipartition: st.theta[i] = st.theta_p / (i + 1); break;  // T_i = m_1 θ_p
      default: throw InvalidParameter("TemperatureSource: unknown value");
    }
  }
  st.g0.assign(pair_count(s.S), 1.0);
  if (s.p->g0 == G0Model::Lebowitz) {
    std::vector<double> d(s.S), eps(s.S);
    double eps_tot = 0;
    for (int k = 0; k < s.S; ++k) {
      d[k] = s.d1 * std::cbrt(k + 1.0);  // equivalent-volume diameter d_k = d_1 k^{1/3}
      eps[k] = st.n[k] * constants::kPi * d[k] * d[k] * d[k] / 6.0;
      eps_tot += eps[k];
    }
    if (eps_tot > 0 && eps_tot < 1) {
      const auto g = kinetic::lebowitz_g0_matrix(d, eps);
      for (int i = 1; i <= s.S; ++i)
        for (int j = i; j <= s.S; ++j) st.g0[pair_index(i, j, s.S)] = g[i - 1][j - 1];
    }
  }
  return st;
}

double sigma2_of(const State& st, int i, int j) {
  if (!(st.theta[i - 1] + st.theta[j - 1] > 0)) return kNaN;
  return kinetic::relative_velocity_variance(st.theta[i - 1], kinetic::dof_for_size(i), st.theta[j - 1],
                                             kinetic::dof_for_size(j));  // [Kellogg2023, Eqs. (17)-(19)]
}

/// v_a from ψ_a (extended: ψ_a = 1 -> inf).  [Kellogg2023, Eq. (18)] inverted
double v_a_of(double psi_a, double s2) {
  if (!std::isfinite(s2)) return kNaN;
  return psi_a >= 1.0 ? kInf : kinetic::v_crit_from_psi_agglomeration(psi_a, s2);
}
/// v_b from ψ_b (extended: ψ_b = 0 -> inf).  [Kellogg2023, Eq. (19)] inverted
double v_b_of(double psi_b, double s2) {
  if (!std::isfinite(s2)) return kNaN;
  return psi_b <= 0.0 ? kInf : kinetic::v_crit_from_psi_breakage(psi_b, s2);
}
/// d from ω at fixed g0 (ω = 0 -> 0; an absent size -> NaN).  [Kellogg2023, Eq. (17)] inverted
double d_of(double omega, double ni, double nj, double g0, double s2, bool like) {
  if (!(ni > 0 && nj > 0) || !std::isfinite(s2)) return kNaN;
  if (omega <= 0) return 0.0;
  return kinetic::collision_diameter_from_omega(omega, ni, nj, g0, s2, like);
}

struct PairPoint {
  double v_a = kNaN, v_b = kNaN, d = kNaN;
};

/// Pooled (paper) estimate of every pair from one aggregate.
std::vector<PairPoint> pooled_estimates(const Aggregate& a, const Setup& s) {
  const State st = state_of(a, s);
  std::vector<PairPoint> out(pair_count(s.S));
  for (int i = 1; i <= s.S; ++i)
    for (int j = i; j <= s.S; ++j) {
      const int q = pair_index(i, j, s.S);
      const double s2 = sigma2_of(st, i, j);
      PairPoint& pp = out[q];
      if (a.C[q] > 0) {
        pp.v_a = v_a_of(a.A[q] / a.C[q], s2);
        pp.v_b = v_b_of(a.B[q] / a.C[q], s2);
      }
      pp.d = d_of(a.E > 0 ? a.C[q] / a.E : 0.0, st.n[i - 1], st.n[j - 1], st.g0[q], s2, i == j);
    }
  return out;
}

/// Per-interval (cell-level σ²) maximum-likelihood estimate of every pair from a list of cells.
std::vector<PairPoint> per_interval_estimates(const std::vector<const Aggregate*>& cells, const Setup& s) {
  std::vector<State> states;
  states.reserve(cells.size());
  for (const Aggregate* c : cells) states.push_back(state_of(*c, s));
  std::vector<PairPoint> out(pair_count(s.S));
  std::vector<double> s2v, sa, fa, sb, fb;
  for (int i = 1; i <= s.S; ++i)
    for (int j = i; j <= s.S; ++j) {
      const int q = pair_index(i, j, s.S);
      s2v.clear(); sa.clear(); fa.clear(); sb.clear(); fb.clear();
      double c_tot = 0, expected_per_d2 = 0;
      for (std::size_t k = 0; k < cells.size(); ++k) {
        const Aggregate& c = *cells[k];
        const double s2 = sigma2_of(states[k], i, j);
        const double ni = states[k].n[i - 1], nj = states[k].n[j - 1];
        if (!std::isfinite(s2)) continue;
        c_tot += c.C[q];
        // Poisson mean of the cell's count: E_k n_i n_j d^2 g0 sqrt(8 pi sigma2)/(1+delta).  [Eq. (17)]
        expected_per_d2 += c.E * ni * nj * kinetic::collision_kernel(1.0, states[k].g0[q], s2, i == j);
        if (c.C[q] > 0) {
          s2v.push_back(s2);
          sa.push_back(c.A[q]); fa.push_back(c.C[q] - c.A[q]);
          sb.push_back(c.C[q] - c.B[q]); fb.push_back(c.B[q]);
        }
      }
      PairPoint& pp = out[q];
      if (c_tot > 0) {
        pp.v_a = threshold_mle(s2v, sa, fa);
        pp.v_b = threshold_mle(s2v, sb, fb);
      }
      if (expected_per_d2 > 0) pp.d = std::sqrt(c_tot / expected_per_d2);
    }
  return out;
}

/// Bootstrap / jackknife interval of one quantity; `boot` is consumed (sorted).
std::pair<double, double> interval_of(std::vector<double> boot, double point, const std::vector<double>& jack,
                                      const ExtractionParams& p) {
  boot.erase(std::remove_if(boot.begin(), boot.end(), [](double v) { return std::isnan(v); }), boot.end());
  if (boot.empty() || !std::isfinite(point)) return {kNaN, kNaN};
  std::sort(boot.begin(), boot.end());
  const double alpha = 1.0 - p.confidence_level;
  double q_lo = 0.5 * alpha, q_hi = 1.0 - 0.5 * alpha;
  if (p.interval == IntervalMethod::Bca) {
    // BCa [Efron1993, Ch. 14]: bias correction z0 from the bootstrap distribution, acceleration a
    // from the jackknife; falls back to the percentile interval where either is not finite.
    const double below = static_cast<double>(std::lower_bound(boot.begin(), boot.end(), point) - boot.begin());
    const double ties = static_cast<double>(std::upper_bound(boot.begin(), boot.end(), point) - boot.begin()) - below;
    const double frac = (below + 0.5 * ties) / static_cast<double>(boot.size());
    bool ok = frac > 0 && frac < 1 && jack.size() >= 2;
    double num = 0, den = 0;
    if (ok) {
      double mean = 0;
      for (double v : jack) { ok = ok && std::isfinite(v); mean += v; }
      mean /= static_cast<double>(jack.size());
      for (double v : jack) { const double d = mean - v; num += d * d * d; den += d * d; }
    }
    if (ok) {
      const double z0 = gsl_cdf_ugaussian_Pinv(frac);
      const double acc = den > 0 ? num / (6.0 * std::pow(den, 1.5)) : 0.0;
      auto adj = [&](double q) {
        const double z = gsl_cdf_ugaussian_Pinv(q);
        return gsl_cdf_ugaussian_P(z0 + (z0 + z) / (1.0 - acc * (z0 + z)));
      };
      q_lo = adj(q_lo);
      q_hi = adj(q_hi);
    }
  }
  return {quantile_sorted(boot, q_lo), quantile_sorted(boot, q_hi)};
}

/// k successes of n trials as an Estimate: k/n with the exact Clopper–Pearson interval at `level`;
/// k = n a lower bound, k = 0 an upper bound; n <= 0 or k NaN (not counted) undetermined.
Estimate binomial_estimate(double k, double n, double level) {
  if (!(n > 0) || std::isnan(k)) return {kNaN, kNaN, kNaN, Censor::Undetermined};
  const auto [lo, hi] = clopper_pearson(k, n, level);
  return {k / n, lo, hi, k == n ? Censor::LowerBound : (k == 0 ? Censor::UpperBound : Censor::None)};
}

// ---- the stages of extract_continuum_inputs ----------------------------------------------------

/// The merged data: one aggregate per kept (replicate, interval) cell, the cells of each
/// resampling unit, and each unit's aggregate.
struct Cells {
  bool by_replicate = false;  ///< units are replicates (else intervals of the one replicate)
  std::vector<Aggregate> cells;
  std::vector<std::vector<int>> unit_cells;
  std::vector<Aggregate> units;
};

/// Stage 1: cells and resampling units (replicates; intervals when only one replicate is given).
/// Sets x.resampling_unit, x.sources and x.cells; throws InvalidParameter when discard_intervals
/// leaves a replicate no interval.
Cells merge_cells(const std::vector<ReplicateStats>& reps, const ExtractionParams& p, int S, ContinuumInputs& x) {
  Cells m;
  m.by_replicate = reps.size() >= 2;
  x.resampling_unit = m.by_replicate ? "replicate" : "interval";
  for (const auto& r : reps) {
    const auto skip = static_cast<std::size_t>(p.discard_intervals);
    if (skip >= r.intervals.size())
      throw InvalidParameter("extraction.discard_intervals = " + std::to_string(p.discard_intervals) + ": must be below the " +
                             std::to_string(r.intervals.size()) + " shear intervals of " + r.source +
                             " (allowed range [0, " + std::to_string(r.intervals.size() - 1) + "])");
  }
  for (const auto& r : reps) {
    x.sources.push_back(r.source);
    if (m.by_replicate) m.unit_cells.emplace_back();
    for (std::size_t k = static_cast<std::size_t>(p.discard_intervals); k < r.intervals.size(); ++k) {
      const auto& iv = r.intervals[k];
      m.cells.push_back(cell_aggregate(iv, S));
      if (m.by_replicate) m.unit_cells.back().push_back(static_cast<int>(m.cells.size()) - 1);
      else m.unit_cells.push_back({static_cast<int>(m.cells.size()) - 1});
    }
  }
  x.cells = static_cast<int>(m.cells.size());
  return m;
}

/// Stage 1b: the aggregate of every resampling unit.
void aggregate_units(Cells& m, int S) {
  m.units.resize(m.unit_cells.size());
  for (std::size_t u = 0; u < m.unit_cells.size(); ++u) {
    m.units[u].init(S);
    for (int c : m.unit_cells[u]) m.units[u].add(m.cells[c]);
  }
}

/// The daughter distribution and the fraction of particles above S of each replicate.
struct ReplicateDaughters {
  bool per_interval = true;  ///< from the kept intervals (else the whole-run figures)
  std::vector<DaughterCounts> daughters;
  std::vector<double> fraction;
};

/// Stage 1c: daughter distribution and fraction of particles above S of each replicate: over the
/// kept intervals when every run records them per interval (a breakage belongs to the interval in
/// which its episode started; the fraction is weighted by sampled time), else the whole-run
/// figures of stats.json, which discard_intervals cannot touch (a note says so).
ReplicateDaughters replicate_daughters(const std::vector<ReplicateStats>& reps, const ExtractionParams& p) {
  ReplicateDaughters rd;
  for (const auto& r : reps)
    for (const auto& iv : r.intervals) rd.per_interval = rd.per_interval && iv.has_daughters;
  for (const auto& r : reps) {
    if (!rd.per_interval) {
      rd.daughters.push_back(r.daughters);
      rd.fraction.push_back(r.fraction_particles_above_S);
      continue;
    }
    DaughterCounts d;
    d.has_exchanges = true;  // unless an interval lacks the count
    double ft = 0, t = 0;
    for (std::size_t k = static_cast<std::size_t>(p.discard_intervals); k < r.intervals.size(); ++k) {
      const auto& iv = r.intervals[k];
      d.breakages += iv.daughters.breakages;
      d.singlet_only += iv.daughters.singlet_only;
      d.exchanges += iv.daughters.exchanges;
      d.has_exchanges = d.has_exchanges && iv.daughters.has_exchanges;
      ft += iv.fraction_particles_above_S * iv.sampled_time_s;
      t += iv.sampled_time_s;
    }
    rd.daughters.push_back(d);
    rd.fraction.push_back(t > 0 ? ft / t : 0.0);
  }
  return rd;
}

/// Stage 1d: what the daughter figures cover, and the notes on their scope and on resampling
/// over intervals.
void note_scope(const ReplicateDaughters& rd, bool by_replicate, const ExtractionParams& p, ContinuumInputs& x) {
  x.fraction_above_S_by_replicate = rd.fraction;
  x.daughters_scope = rd.per_interval ? (p.discard_intervals > 0 ? "kept intervals" : "all intervals") : "whole run";
  if (!rd.per_interval && p.discard_intervals > 0)
    x.notes.push_back("daughter distribution and fraction above S are whole-run figures: the stats.json files carry "
                      "no per-interval ones (runs made before they were recorded), so discard_intervals does not "
                      "apply to them");
  if (!by_replicate)
    x.notes.push_back("one replicate: bootstrap over shear intervals, which are serially correlated (CIs optimistic)");
}

/// The estimator over a multiset of units (multiplicity per unit): the pooled inversion of the
/// summed units, or the per-interval maximum likelihood over their cells.
struct Estimator {
  const Cells& m;
  const Setup& s;
  std::vector<PairPoint> operator()(const std::vector<int>& mult) const {
    if (s.p->averaging == Averaging::Pooled) {
      Aggregate a;
      a.init(s.S);
      for (std::size_t u = 0; u < m.units.size(); ++u)
        if (mult[u] > 0) a.add(m.units[u], mult[u]);
      return pooled_estimates(a, s);
    }
    std::vector<const Aggregate*> list;
    for (std::size_t u = 0; u < m.units.size(); ++u)
      for (int k = 0; k < mult[u]; ++k)
        for (int c : m.unit_cells[u]) list.push_back(&m.cells[c]);
    return per_interval_estimates(list, s);
  }
};

/// Stage 2: the pooled diagnostics of the full data (θ, n, θ_i) into x.
void pooled_diagnostics(const Aggregate& all, const State& st, int S, ContinuumInputs& x) {
  if (st.theta_fallback)
    x.notes.push_back("a size was present without a per-size temperature: the particle-level theta was used for it");
  x.granular_temperature_m2_s2 = st.theta_p;
  x.number_density_m3 = st.n;
  x.theta_by_size_m2_s2.assign(S, kNaN);
  for (int i = 0; i < S; ++i)
    if (all.Enf[i] > 0) x.theta_by_size_m2_s2[i] = all.Ent[i] / all.Enf[i];
}

/// Bootstrap replicates (b*) and jackknife values (j*) of every pair's v_a, v_b, d, and the
/// bootstrap replicates of the mean fraction above S.
struct Resamples {
  int B = 0;  ///< bootstrap resamples drawn
  std::vector<std::vector<double>> bva, bvb, bd, jva, jvb, jd;
  std::vector<double> bfrac;
};

/// Stage 3: bootstrap over units and jackknife (leave one unit out, for BCa).
Resamples resample(const Estimator& estimate, std::size_t U, int P, bool by_replicate,
                   const std::vector<double>& rep_fraction, const ExtractionParams& p, ProgressSink* progress) {
  Resamples rs;
  rs.B = U >= 2 ? p.bootstrap_resamples : 0;
  const int B = rs.B;
  rs.bva.resize(P); rs.bvb.resize(P); rs.bd.resize(P); rs.jva.resize(P); rs.jvb.resize(P); rs.jd.resize(P);
  Rng rng = make_rng(p.seed, 0xE7AC7ULL);
  std::uniform_int_distribution<std::size_t> pick(0, U > 0 ? U - 1 : 0);
  for (int b = 0; b < B; ++b) {
    std::vector<int> mult(U, 0);
    for (std::size_t k = 0; k < U; ++k) ++mult[pick(rng)];
    const auto e = estimate(mult);
    for (int q = 0; q < P; ++q) { rs.bva[q].push_back(e[q].v_a); rs.bvb[q].push_back(e[q].v_b); rs.bd[q].push_back(e[q].d); }
    if (by_replicate) {
      double f = 0;
      for (std::size_t u = 0; u < U; ++u) f += mult[u] * rep_fraction[u];
      rs.bfrac.push_back(f / static_cast<double>(U));
    }
    if ((b & 63) == 0) report_progress(progress, static_cast<double>(b) / B, "bootstrap");
  }
  if (B > 0 && p.interval == IntervalMethod::Bca) {
    for (std::size_t u = 0; u < U; ++u) {
      std::vector<int> mult(U, 1);
      mult[u] = 0;
      const auto e = estimate(mult);
      for (int q = 0; q < P; ++q) { rs.jva[q].push_back(e[q].v_a); rs.jvb[q].push_back(e[q].v_b); rs.jd[q].push_back(e[q].d); }
    }
  }
  report_progress(progress, 1.0, "bootstrap");
  return rs;
}

/// Stage 3b: notes on replicates made under different conventions (docs/conventions.md,
/// docs/theory-events.md).
void note_conventions(const std::vector<ReplicateStats>& reps, ContinuumInputs& x) {
  bool frames = true, defs = true;
  for (const auto& r : reps) {
    frames = frames && r.temperature_frame == reps.front().temperature_frame;
    defs = defs && r.collision_definition == reps.front().collision_definition;
  }
  if (!frames) x.notes.push_back("replicates take theta in different frames (temperature_frame differs): mixed conventions");
  if (!defs) x.notes.push_back("replicates count collisions by different definitions (collision_definition differs)");
  if (reps.front().collision_definition == "episodes+quarantine")
    x.notes.push_back("stats.json from the earlier counting rule: collisions touched by a third body were discarded "
                      "(docs/theory-events.md); d_ij is biased low");
}

/// Stage 4a: the measured counts and pooled state of pair (i, j), ψ = events / collisions.
PairInputs pair_measurements(int i, int j, int q, const Aggregate& all, const State& st) {
  PairInputs r;
  r.i = i; r.j = j;
  r.collisions = all.C[q]; r.agglomerations = all.A[q]; r.breakages = all.B[q];
  r.rebounds = all.C[q] - all.A[q] - all.B[q];
  r.exposure_m3_s = all.E;
  r.omega_m3_s = all.E > 0 ? all.C[q] / all.E : kNaN;
  r.n_i_m3 = st.n[i - 1]; r.n_j_m3 = st.n[j - 1];
  r.theta_i_m2_s2 = st.theta[i - 1]; r.theta_j_m2_s2 = st.theta[j - 1];
  r.sigma2_m2_s2 = sigma2_of(st, i, j);
  r.g0 = st.g0[q];
  r.psi_a = r.collisions > 0 ? r.agglomerations / r.collisions : kNaN;
  r.psi_b = r.collisions > 0 ? r.breakages / r.collisions : kNaN;
  return r;
}

/// Stage 4b: the estimates of pair r (index q) with their bootstrap intervals, or, for a cell at
/// the edge of the parameter space, the one-sided zero-count bound and its censoring flag.
void pair_estimates(PairInputs& r, int q, double exposure_m3_s, const PairPoint& point, Resamples& rs,
                    const ExtractionParams& p) {
  const double cl = p.censor_confidence;
  const int i = r.i, j = r.j;
  auto boot_est = [&](double value, std::vector<double>& boot, const std::vector<double>& jack) {
    Estimate e;
    e.value = value;
    std::tie(e.lo, e.hi) = interval_of(std::move(boot), value, jack, p);
    return e;
  };
  const double s2 = r.sigma2_m2_s2;
  if (r.collisions == 0) {
    r.censored.push_back("no_collisions");
    r.v_a_crit_m_s = {kNaN, kNaN, kNaN, Censor::Undetermined};
    r.v_b_crit_m_s = {kNaN, kNaN, kNaN, Censor::Undetermined};
    if (r.n_i_m3 > 0 && r.n_j_m3 > 0 && exposure_m3_s > 0 && std::isfinite(s2)) {
      // Zero-count Poisson bound on ω, then Eq. (17) inverted.
      const double d_up = d_of(zero_count_poisson_upper(cl) / exposure_m3_s, r.n_i_m3, r.n_j_m3, r.g0, s2, i == j);
      r.d_coll_m = {d_up, 0.0, d_up, Censor::UpperBound};
      r.censored.push_back("d_upper_bound");
    } else {
      r.d_coll_m = {kNaN, kNaN, kNaN, Censor::Undetermined};
      r.censored.push_back("size_absent");
    }
    return;
  }
  const double pz = zero_count_binomial_upper(r.collisions, cl);  // bound on a proportion seen 0 times
  if (r.agglomerations == 0) {
    const double up = v_a_of(pz, s2);
    r.v_a_crit_m_s = {up, 0.0, up, Censor::UpperBound};
    r.censored.push_back("no_agglomeration");
  } else if (r.agglomerations == r.collisions) {
    const double lo = v_a_of(1.0 - pz, s2);
    r.v_a_crit_m_s = {lo, lo, kInf, Censor::LowerBound};
    r.censored.push_back("all_agglomerated");
  } else {
    r.v_a_crit_m_s = boot_est(point.v_a, rs.bva[q], rs.jva[q]);
  }
  if (r.breakages == 0) {
    const double lo = v_b_of(pz, s2);
    r.v_b_crit_m_s = {lo, lo, kInf, Censor::LowerBound};
    r.censored.push_back("no_breakage");
  } else if (r.breakages == r.collisions) {
    const double up = v_b_of(1.0 - pz, s2);
    r.v_b_crit_m_s = {up, 0.0, up, Censor::UpperBound};
    r.censored.push_back("all_broke");
  } else {
    r.v_b_crit_m_s = boot_est(point.v_b, rs.bvb[q], rs.jvb[q]);
  }
  r.d_coll_m = boot_est(point.d, rs.bd[q], rs.jd[q]);
}

/// Stage 5: daughter distribution (exact binomial intervals) and the mean fraction of particles
/// above S (percentile bootstrap interval over replicates).
void summarise_daughters(const ReplicateDaughters& rd, bool by_replicate, const Resamples& rs,
                         const ExtractionParams& p, ContinuumInputs& x) {
  double db = 0, ds = 0, dx = 0, fsum = 0;
  bool exchanges = true;
  for (std::size_t u = 0; u < rd.daughters.size(); ++u) {
    db += rd.daughters[u].breakages;
    ds += rd.daughters[u].singlet_only;
    dx += rd.daughters[u].exchanges;
    exchanges = exchanges && rd.daughters[u].has_exchanges;
    fsum += rd.fraction[u];
  }
  // Exchanges (fragments = the two incoming sizes) and the singlet-only fraction of the other
  // breakages: only when every run counted them (else NaN, undetermined).
  x.exchange_breakages = exchanges ? dx : kNaN;
  x.exchange_breakage_fraction = binomial_estimate(exchanges ? dx : kNaN, db, p.confidence_level);
  x.singlet_only_fraction_without_exchanges = binomial_estimate(exchanges ? ds : kNaN, db - dx, p.confidence_level);
  x.daughter_breakages = db;
  x.singlet_only_breakage_fraction = binomial_estimate(ds, db, p.confidence_level);
  if (!(db > 0)) x.notes.push_back("no breakage observed: daughter distribution undetermined");
  const double fmean = fsum / static_cast<double>(rd.daughters.size());
  x.fraction_particles_above_S.value = fmean;
  ExtractionParams percentile = p;  // no jackknife for this one: percentile interval
  percentile.interval = IntervalMethod::Percentile;
  std::tie(x.fraction_particles_above_S.lo, x.fraction_particles_above_S.hi) =
      by_replicate && rs.B > 0 ? interval_of(rs.bfrac, fmean, {}, percentile) : std::pair<double, double>{kNaN, kNaN};
}
}  // namespace

ContinuumInputs extract_continuum_inputs(const std::vector<ReplicateStats>& reps, const ExtractionParams& p,
                                         ProgressSink* progress) {
  validate(p);
  check_mergeable(reps);
  ContinuumInputs x;
  x.params = p;
  x.sizes = reps.front().sizes;
  x.replicates = static_cast<int>(reps.size());
  const Setup s{x.sizes, reps.front().particle_diameter_m, &p};
  const int S = x.sizes, P = pair_count(S);

  // 1. Cells, resampling units and the daughter figures of each replicate.
  Cells m = merge_cells(reps, p, S, x);
  const ReplicateDaughters rd = replicate_daughters(reps, p);
  note_scope(rd, m.by_replicate, p, x);
  aggregate_units(m, S);
  const Estimator estimate{m, s};
  const std::size_t U = m.units.size();

  // 2. Point estimates and pooled diagnostics on the full data.
  Aggregate all;
  all.init(S);
  for (const auto& u : m.units) all.add(u);
  const State st = state_of(all, s);
  pooled_diagnostics(all, st, S, x);
  const std::vector<PairPoint> point = estimate(std::vector<int>(U, 1));

  // 3. Bootstrap over units and jackknife; notes on the resampling and the conventions.
  Resamples rs = resample(estimate, U, P, m.by_replicate, rd.fraction, p, progress);
  if (U < 2) x.notes.push_back("fewer than two resampling units: no confidence intervals");
  note_conventions(reps, x);

  // 4. Pairs: estimates, intervals, censoring.
  for (int i = 1; i <= S; ++i)
    for (int j = i; j <= S; ++j) {
      const int q = pair_index(i, j, S);
      PairInputs r = pair_measurements(i, j, q, all, st);
      pair_estimates(r, q, all.E, point[q], rs, p);
      x.pairs.push_back(std::move(r));
    }

  // 5. Daughter distribution and the fraction of particles above S.
  summarise_daughters(rd, m.by_replicate, rs, p, x);
  return x;
}

}  // namespace cohbench::extraction
