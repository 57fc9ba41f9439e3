// cohbench extraction — continuum inputs from the DEM ensemble. See the model card in the header.
#include "extraction/continuum_inputs.h"

#include "core/gnuplot_style.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <map>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/radial_distribution.h"
#include "kinetic/success_factors.h"
#include "scene/scene.h"

namespace cohbench::extraction {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Largest bootstrap size accepted (memory: resamples x pairs x 3 doubles).
constexpr double kMaxResamples = 1e6;
}  // namespace

const char* to_string(TemperatureSource t) {
  switch (t) {
    case TemperatureSource::PerSize: return "per-size";
    case TemperatureSource::Particle: return "particle";
    case TemperatureSource::Equipartition: return "equipartition";
  }
  throw InvalidParameter("TemperatureSource: unknown value");
}
const char* to_string(Averaging a) {
  switch (a) {
    case Averaging::Pooled: return "pooled";
    case Averaging::PerInterval: return "per-interval";
  }
  throw InvalidParameter("Averaging: unknown value");
}
const char* to_string(IntervalMethod m) {
  switch (m) {
    case IntervalMethod::Percentile: return "percentile";
    case IntervalMethod::Bca: return "bca";
  }
  throw InvalidParameter("IntervalMethod: unknown value");
}
const char* to_string(G0Model g) {
  switch (g) {
    case G0Model::Lebowitz: return "lebowitz";
    case G0Model::Ideal: return "ideal";
  }
  throw InvalidParameter("G0Model: unknown value");
}
const char* to_string(Censor c) {
  switch (c) {
    case Censor::None: return "none";
    case Censor::UpperBound: return "upper_bound";
    case Censor::LowerBound: return "lower_bound";
    case Censor::Undetermined: return "undetermined";
  }
  throw InvalidParameter("Censor: unknown value");
}

void validate(const ExtractionParams& p) {
  require_in_range("ExtractionParams.bootstrap_resamples", p.bootstrap_resamples, Range::closed(0, kMaxResamples));
  require_in_range("ExtractionParams.confidence_level", p.confidence_level, Range::open(0.0, 1.0));
  require_in_range("ExtractionParams.censor_confidence", p.censor_confidence, Range::open(0.0, 1.0));
  require_in_range("ExtractionParams.discard_intervals", p.discard_intervals, Range::closed(0, 1e6));
}

ExtractionParams extraction_params(const scene::Scene& sc) {
  ExtractionParams p;
  p.bootstrap_resamples = static_cast<int>(sc.integer("extraction.bootstrap_resamples"));
  p.confidence_level = sc.real("extraction.confidence_level");
  p.censor_confidence = sc.real("extraction.censor_confidence");
  const std::string& t = sc.choice("extraction.temperature");
  p.temperature = t == "particle" ? TemperatureSource::Particle
                  : t == "equipartition" ? TemperatureSource::Equipartition
                                         : TemperatureSource::PerSize;
  p.averaging = sc.choice("extraction.averaging") == "per-interval" ? Averaging::PerInterval : Averaging::Pooled;
  p.interval = sc.choice("extraction.interval") == "bca" ? IntervalMethod::Bca : IntervalMethod::Percentile;
  p.g0 = sc.choice("extraction.g0") == "ideal" ? G0Model::Ideal : G0Model::Lebowitz;
  p.discard_intervals = static_cast<int>(sc.integer("extraction.discard_intervals"));
  validate(p);
  return p;
}

// ---- small statistics -------------------------------------------------------------------------

double zero_count_binomial_upper(double trials, double level) {
  require_in_range("trials", trials, Range::positive());
  require_in_range("level", level, Range::open(0.0, 1.0));
  return -std::expm1(std::log1p(-level) / trials);  // 1 - (1-level)^(1/n), exact for k = 0
}

double zero_count_poisson_upper(double level) {
  require_in_range("level", level, Range::open(0.0, 1.0));
  return -std::log1p(-level);  // P(0 | mu) = exp(-mu) = 1 - level
}

std::pair<double, double> clopper_pearson(double k, double n, double level) {
  require_in_range("n", n, Range::positive());
  require_in_range("k", k, Range::closed(0.0, n));
  require_in_range("level", level, Range::open(0.0, 1.0));
  const double a = 0.5 * (1.0 - level);
  // Beta quantiles by GSL Brent on the (robust) Beta CDF: gsl_cdf_beta_Pinv's own Newton
  // iteration fails to converge for large, lopsided counts (e.g. 9900 of 10000).
  auto beta_quantile = [](double prob, double pa, double pb) {
    struct Ctx {
      double prob, pa, pb;
    } ctx{prob, pa, pb};
    auto f = [](double x, void* v) -> double {
      const auto* c = static_cast<const Ctx*>(v);
      return gsl_cdf_beta_P(x, c->pa, c->pb) - c->prob;
    };
    gsl_function F{+f, &ctx};
    gsl_error_handler_t* old = gsl_set_error_handler_off();
    std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
        gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
    gsl_root_fsolver_set(solver.get(), &F, 0.0, 1.0);
    int status = GSL_CONTINUE;
    double root = 0.5;
    for (int it = 0; it < 300 && status == GSL_CONTINUE; ++it) {
      gsl_root_fsolver_iterate(solver.get());
      root = gsl_root_fsolver_root(solver.get());
      status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver.get()), gsl_root_fsolver_x_upper(solver.get()),
                                      1e-15, 1e-12);
    }
    gsl_set_error_handler(old);
    if (status != GSL_SUCCESS) throw NumericalFailure("clopper_pearson: Beta quantile did not converge");
    return root;
  };
  const double lo = k == 0 ? 0.0 : beta_quantile(a, k, n - k + 1);
  const double hi = k == n ? 1.0 : beta_quantile(1.0 - a, k + 1, n - k);
  return {lo, hi};
}

double quantile_sorted(const std::vector<double>& s, double q) {
  if (s.empty()) return kNaN;
  const double h = (static_cast<double>(s.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, s.size() - 1);
  const double w = h - static_cast<double>(lo);
  if (w == 0.0 || s[lo] == s[hi]) return s[lo];
  if (std::isinf(s[hi])) return s[hi];
  return s[lo] + w * (s[hi] - s[lo]);
}

double threshold_mle(const std::vector<double>& sigma2, const std::vector<double>& succ,
                     const std::vector<double>& fail) {
  // Log-likelihood in x = v^2 with a_k = 1/(2 sigma2_k):
  //   L(x) = sum succ_k ln(1 - e^{-a_k x}) - fail_k a_k x,
  //   L'(x) = sum succ_k a_k / expm1(a_k x) - sum fail_k a_k   (strictly decreasing: L concave).
  // [Kellogg2023, Eqs. (18)-(19)] success probability 1 - exp(-v^2/(2 sigma2)).
  double s_tot = 0, f_tot = 0, fa = 0;
  for (std::size_t k = 0; k < sigma2.size(); ++k) {
    s_tot += succ[k];
    f_tot += fail[k];
    fa += fail[k] / (2.0 * sigma2[k]);
  }
  if (s_tot == 0) return 0.0;
  if (f_tot == 0) return kInf;
  struct Ctx {
    const std::vector<double>* s2;
    const std::vector<double>* succ;
    double fa;
  } ctx{&sigma2, &succ, fa};
  // Solve in u = ln x for scale-free bracketing.
  auto dl = [](double u, void* p) -> double {
    const auto* c = static_cast<const Ctx*>(p);
    const double x = std::exp(u);
    double g = 0;
    for (std::size_t k = 0; k < c->s2->size(); ++k) {
      const double a = 1.0 / (2.0 * (*c->s2)[k]);
      if ((*c->succ)[k] > 0) g += (*c->succ)[k] * a / std::expm1(a * x);
    }
    return g / c->fa - 1.0;  // normalised: the root of L'(x) = 0
  };
  // Start from the pooled estimate with the mean sigma2.
  double s2m = 0;
  for (double s : sigma2) s2m += s;
  s2m /= static_cast<double>(sigma2.size());
  const double x0 = -2.0 * s2m * std::log1p(-s_tot / (s_tot + f_tot));
  double lo = std::log(std::max(x0, 1e-300)) - 1.0, hi = lo + 2.0;
  int guard = 0;
  while (dl(lo, &ctx) < 0 && guard++ < 400) lo -= 2.0;
  guard = 0;
  while (dl(hi, &ctx) > 0 && guard++ < 400) hi += 2.0;
  if (!(dl(lo, &ctx) >= 0 && dl(hi, &ctx) <= 0))
    throw NumericalFailure("threshold_mle: could not bracket the likelihood maximum (successes " + format_number(s_tot) +
                           ", failures " + format_number(f_tot) + ")");
  gsl_function F{+dl, &ctx};
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  gsl_root_fsolver_set(solver.get(), &F, lo, hi);
  int status = GSL_CONTINUE;
  double root = 0.5 * (lo + hi);
  for (int it = 0; it < 200 && status == GSL_CONTINUE; ++it) {
    gsl_root_fsolver_iterate(solver.get());
    root = gsl_root_fsolver_root(solver.get());
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver.get()), gsl_root_fsolver_x_upper(solver.get()),
                                    1e-14, 1e-13);
  }
  gsl_set_error_handler(old);
  if (status != GSL_SUCCESS) throw NumericalFailure("threshold_mle: Brent iteration did not converge");
  return std::sqrt(std::exp(root));
}

// ---- the extraction ----------------------------------------------------------------------------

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

  // 1. Cells and resampling units (replicates; intervals when only one replicate is given).
  std::vector<Aggregate> cells;
  std::vector<std::vector<int>> unit_cells;
  const bool by_replicate = reps.size() >= 2;
  x.resampling_unit = by_replicate ? "replicate" : "interval";
  for (const auto& r : reps) {
    const auto skip = static_cast<std::size_t>(p.discard_intervals);
    if (skip >= r.intervals.size())
      throw InvalidParameter("extraction.discard_intervals = " + std::to_string(p.discard_intervals) + ": must be below the " +
                             std::to_string(r.intervals.size()) + " shear intervals of " + r.source +
                             " (allowed range [0, " + std::to_string(r.intervals.size() - 1) + "])");
  }
  for (const auto& r : reps) {
    x.sources.push_back(r.source);
    if (by_replicate) unit_cells.emplace_back();
    for (std::size_t k = static_cast<std::size_t>(p.discard_intervals); k < r.intervals.size(); ++k) {
      const auto& iv = r.intervals[k];
      cells.push_back(cell_aggregate(iv, S));
      if (by_replicate) unit_cells.back().push_back(static_cast<int>(cells.size()) - 1);
      else unit_cells.push_back({static_cast<int>(cells.size()) - 1});
    }
  }
  x.cells = static_cast<int>(cells.size());
  // Daughter distribution and fraction of particles above S of each replicate: over the kept
  // intervals when every run records them per interval (a breakage belongs to the interval in
  // which its episode started; the fraction is weighted by sampled time), else the whole-run
  // figures of stats.json, which discard_intervals cannot touch (a note says so).
  bool per_interval = true;
  for (const auto& r : reps)
    for (const auto& iv : r.intervals) per_interval = per_interval && iv.has_daughters;
  std::vector<DaughterCounts> rep_daughters;
  std::vector<double> rep_fraction;
  for (const auto& r : reps) {
    if (!per_interval) {
      rep_daughters.push_back(r.daughters);
      rep_fraction.push_back(r.fraction_particles_above_S);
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
    rep_daughters.push_back(d);
    rep_fraction.push_back(t > 0 ? ft / t : 0.0);
  }
  x.fraction_above_S_by_replicate = rep_fraction;
  x.daughters_scope = per_interval ? (p.discard_intervals > 0 ? "kept intervals" : "all intervals") : "whole run";
  if (!per_interval && p.discard_intervals > 0)
    x.notes.push_back("daughter distribution and fraction above S are whole-run figures: the stats.json files carry "
                      "no per-interval ones (runs made before they were recorded), so discard_intervals does not "
                      "apply to them");
  if (!by_replicate)
    x.notes.push_back("one replicate: bootstrap over shear intervals, which are serially correlated (CIs optimistic)");
  std::vector<Aggregate> units(unit_cells.size());
  for (std::size_t u = 0; u < unit_cells.size(); ++u) {
    units[u].init(S);
    for (int c : unit_cells[u]) units[u].add(cells[c]);
  }

  // Estimator over a multiset of units (multiplicity per unit).
  auto estimate = [&](const std::vector<int>& mult) {
    if (p.averaging == Averaging::Pooled) {
      Aggregate a;
      a.init(S);
      for (std::size_t u = 0; u < units.size(); ++u)
        if (mult[u] > 0) a.add(units[u], mult[u]);
      return pooled_estimates(a, s);
    }
    std::vector<const Aggregate*> list;
    for (std::size_t u = 0; u < units.size(); ++u)
      for (int m = 0; m < mult[u]; ++m)
        for (int c : unit_cells[u]) list.push_back(&cells[c]);
    return per_interval_estimates(list, s);
  };
  const std::size_t U = units.size();

  // 2. Point estimates and pooled diagnostics on the full data.
  Aggregate all;
  all.init(S);
  for (const auto& u : units) all.add(u);
  const State st = state_of(all, s);
  if (st.theta_fallback)
    x.notes.push_back("a size was present without a per-size temperature: the particle-level theta was used for it");
  x.granular_temperature_m2_s2 = st.theta_p;
  x.number_density_m3 = st.n;
  x.theta_by_size_m2_s2.assign(S, kNaN);
  for (int i = 0; i < S; ++i)
    if (all.Enf[i] > 0) x.theta_by_size_m2_s2[i] = all.Ent[i] / all.Enf[i];
  const std::vector<PairPoint> point = estimate(std::vector<int>(U, 1));

  // 3. Bootstrap over units and jackknife (leave one unit out, for BCa).
  const int B = U >= 2 ? p.bootstrap_resamples : 0;
  std::vector<std::vector<double>> bva(P), bvb(P), bd(P), jva(P), jvb(P), jd(P);
  std::vector<double> bfrac;
  Rng rng = make_rng(p.seed, 0xE7AC7ULL);
  std::uniform_int_distribution<std::size_t> pick(0, U > 0 ? U - 1 : 0);
  for (int b = 0; b < B; ++b) {
    std::vector<int> mult(U, 0);
    for (std::size_t k = 0; k < U; ++k) ++mult[pick(rng)];
    const auto e = estimate(mult);
    for (int q = 0; q < P; ++q) { bva[q].push_back(e[q].v_a); bvb[q].push_back(e[q].v_b); bd[q].push_back(e[q].d); }
    if (by_replicate) {
      double f = 0;
      for (std::size_t u = 0; u < U; ++u) f += mult[u] * rep_fraction[u];
      bfrac.push_back(f / static_cast<double>(U));
    }
    if ((b & 63) == 0) report_progress(progress, static_cast<double>(b) / B, "bootstrap");
  }
  if (B > 0 && p.interval == IntervalMethod::Bca) {
    for (std::size_t u = 0; u < U; ++u) {
      std::vector<int> mult(U, 1);
      mult[u] = 0;
      const auto e = estimate(mult);
      for (int q = 0; q < P; ++q) { jva[q].push_back(e[q].v_a); jvb[q].push_back(e[q].v_b); jd[q].push_back(e[q].d); }
    }
  }
  report_progress(progress, 1.0, "bootstrap");
  if (U < 2) x.notes.push_back("fewer than two resampling units: no confidence intervals");
  {  // replicates made under different conventions (docs/conventions.md, docs/theory-events.md)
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

  // 4. Pairs: estimates, intervals, censoring.
  const double cl = p.censor_confidence;
  for (int i = 1; i <= S; ++i)
    for (int j = i; j <= S; ++j) {
      const int q = pair_index(i, j, S);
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
        if (r.n_i_m3 > 0 && r.n_j_m3 > 0 && all.E > 0 && std::isfinite(s2)) {
          // Zero-count Poisson bound on ω, then Eq. (17) inverted.
          const double d_up = d_of(zero_count_poisson_upper(cl) / all.E, r.n_i_m3, r.n_j_m3, r.g0, s2, i == j);
          r.d_coll_m = {d_up, 0.0, d_up, Censor::UpperBound};
          r.censored.push_back("d_upper_bound");
        } else {
          r.d_coll_m = {kNaN, kNaN, kNaN, Censor::Undetermined};
          r.censored.push_back("size_absent");
        }
      } else {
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
          r.v_a_crit_m_s = boot_est(point[q].v_a, bva[q], jva[q]);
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
          r.v_b_crit_m_s = boot_est(point[q].v_b, bvb[q], jvb[q]);
        }
        r.d_coll_m = boot_est(point[q].d, bd[q], jd[q]);
      }
      x.pairs.push_back(std::move(r));
    }

  // 5. Daughter distribution and the fraction of particles above S.
  double db = 0, ds = 0, dx = 0, fsum = 0;
  bool exchanges = true;
  for (std::size_t u = 0; u < reps.size(); ++u) {
    db += rep_daughters[u].breakages;
    ds += rep_daughters[u].singlet_only;
    dx += rep_daughters[u].exchanges;
    exchanges = exchanges && rep_daughters[u].has_exchanges;
    fsum += rep_fraction[u];
  }
  // Exchanges (fragments = the two incoming sizes) and the singlet-only fraction of the other
  // breakages: only when every run counted them (else NaN, undetermined).
  x.exchange_breakages = exchanges ? dx : kNaN;
  x.exchange_breakage_fraction = binomial_estimate(exchanges ? dx : kNaN, db, p.confidence_level);
  x.singlet_only_fraction_without_exchanges = binomial_estimate(exchanges ? ds : kNaN, db - dx, p.confidence_level);
  x.daughter_breakages = db;
  x.singlet_only_breakage_fraction = binomial_estimate(ds, db, p.confidence_level);
  if (!(db > 0)) x.notes.push_back("no breakage observed: daughter distribution undetermined");
  const double fmean = fsum / static_cast<double>(reps.size());
  x.fraction_particles_above_S.value = fmean;
  ExtractionParams percentile = p;  // no jackknife for this one: percentile interval
  percentile.interval = IntervalMethod::Percentile;
  std::tie(x.fraction_particles_above_S.lo, x.fraction_particles_above_S.hi) =
      by_replicate && B > 0 ? interval_of(bfrac, fmean, {}, percentile) : std::pair<double, double>{kNaN, kNaN};
  return x;
}

// ---- output ------------------------------------------------------------------------------------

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

double ImpactSpeedComparison::dem_fraction_below(double v) const {
  double total = 0, below = 0;
  for (std::size_t k = 0; k < dem_pdf_s_m.size(); ++k) {
    const double mass = dem_pdf_s_m[k] * bin_m_s;
    total += mass;
    const double lo = static_cast<double>(k) * bin_m_s;
    if (v >= lo + bin_m_s)
      below += mass;
    else if (v > lo)
      below += mass * (v - lo) / bin_m_s;
  }
  return total > 0 ? below / total : NAN;
}

double ImpactSpeedComparison::eq26_fraction_below(double v) const {
  return -std::expm1(-v * v / (2.0 * sigma_m_s * sigma_m_s));  // [Kellogg2023, Eqs. (18), (26)]
}

std::vector<ImpactSpeedComparison> impact_speed_comparison(const std::vector<ReplicateStats>& reps,
                                                           int discard_intervals) {
  std::map<double, std::vector<const IntervalStats*>> by_rate;
  for (const auto& r : reps)
    for (std::size_t k = 0; k < r.intervals.size(); ++k) {
      const auto& iv = r.intervals[k];
      if (static_cast<int>(k) < discard_intervals || iv.impact_11_counts.empty()) continue;
      by_rate[iv.shear_rate_s].push_back(&iv);
    }
  std::vector<ImpactSpeedComparison> out;
  for (const auto& [rate, ivs] : by_rate) {
    ImpactSpeedComparison c;
    c.shear_rate_1_s = rate;
    c.bin_m_s = ivs.front()->impact_bin_m_s;
    std::size_t bins = 0;
    for (const auto* iv : ivs) {
      if (iv->impact_bin_m_s != c.bin_m_s)
        throw InvalidParameter("impact_speed_11.bin_width_m_s differs between replicates (" +
                               format_number(iv->impact_bin_m_s) + " vs " + format_number(c.bin_m_s) + " m/s)");
      bins = std::max(bins, iv->impact_11_counts.size());
    }
    std::vector<double> counts(bins, 0.0);
    double sEn = 0, sEnt = 0;
    for (const auto* iv : ivs) {
      for (std::size_t k = 0; k < iv->impact_11_counts.size(); ++k) counts[k] += iv->impact_11_counts[k];
      const double n1 = iv->number_density_m3.empty() ? 0.0 : iv->number_density_m3[0];
      const double th = iv->theta_by_size_m2_s2.empty() ? NAN : iv->theta_by_size_m2_s2[0];
      if (n1 > 0 && std::isfinite(th)) {
        sEn += iv->exposure_m3_s * n1;
        sEnt += iv->exposure_m3_s * n1 * th;
      }
    }
    for (double x : counts) c.collisions += x;
    if (!(c.collisions > 0) || !(sEn > 0)) continue;
    c.theta_1_m2_s2 = sEnt / sEn;
    c.sigma_m_s = std::sqrt(2.0 * c.theta_1_m2_s2);  // σ² = θ_1 + θ_1 (dof 3, Eq. 26)
    c.eq26_mean_m_s = c.sigma_m_s * std::sqrt(0.5 * M_PI);
    double m = 0;
    for (std::size_t k = 0; k < bins; ++k) {
      const double lo = static_cast<double>(k) * c.bin_m_s, hi = lo + c.bin_m_s;
      m += counts[k] * (lo + 0.5 * c.bin_m_s);
      c.dem_pdf_s_m.push_back(counts[k] / (c.collisions * c.bin_m_s));
      // bin average of f: (F(hi) - F(lo)) / bin, F = 1 - exp(-v^2 / 2 sigma^2)
      c.eq26_pdf_s_m.push_back((c.eq26_fraction_below(hi) - c.eq26_fraction_below(lo)) / c.bin_m_s);
    }
    c.dem_mean_m_s = m / c.collisions;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace cohbench::extraction
