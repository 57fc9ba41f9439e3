// cohbench dem — per-replicate shear statistics. Definitions: statistics.h, docs/shear-statistics.md.
#include "dem/statistics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::dem {

ShearStatistics::ShearStatistics(int max_size, std::size_t particles, double box_volume_m3, double sample_interval_s,
                                 std::vector<IntervalSpec> intervals, double window_start_s, double window_end_s,
                                 int blocks)
    : S_(max_size), particles_(particles), volume_(box_volume_m3), sample_dt_(sample_interval_s),
      w0_(window_start_s), w1_(window_end_s), blocks_(blocks) {
  require_in_range("ShearStatistics.max_size", max_size, Range::at_least(1));
  require_in_range("ShearStatistics.box_volume_m3", box_volume_m3, Range::positive(), "m^3");
  require_in_range("ShearStatistics.sample_interval_s", sample_interval_s, Range::positive(), "s");
  require_in_range("ShearStatistics.blocks", blocks, Range::at_least(2));
  require(window_end_s > window_start_s, "ShearStatistics.window", format_number(window_start_s) + ".." +
          format_number(window_end_s), "window end must exceed its start");
  require(!intervals.empty(), "ShearStatistics.intervals", "[]", "at least one interval");
  for (auto& s : intervals) {
    Interval iv;
    iv.spec = s;
    iv.sum_theta_size.assign(S_, 0.0);
    iv.sum_T_size.assign(S_, 0.0);
    iv.sum_theta_imposed_size.assign(S_, 0.0);
    iv.agg_samples_size.assign(S_, 0);
    iv.daughters.fragment_counts.assign(S_, 0);
    iv.impact_11.assign(kImpactBins, 0);
    iv_.push_back(std::move(iv));
  }
  block_sum_theta_.assign(blocks_, 0.0);
  block_sum_T_.assign(blocks_, 0.0);
  block_sum_theta_imposed_.assign(blocks_, 0.0);
  block_n_.assign(blocks_, 0);
  daughters_.fragment_counts.assign(S_, 0);
}

void Daughters::add(const EpisodeRecord& e, int max_size) {
  ++breakages;
  const auto& fragments = e.fragments;  // descending
  if (fragments.size() == 2 && fragments[0] == e.size_j && fragments[1] == e.size_i) ++exchanges;
  bool singlets = true;
  for (int f : fragments) {
    singlets = singlets && f == 1;
    if (f <= max_size)
      ++fragment_counts[static_cast<std::size_t>(f - 1)];
    else
      ++fragments_above_S;
  }
  if (singlets) ++singlet_only;
}

Json Daughters::json() const {
  Json j{{"breakages", breakages}, {"singlet_only", singlet_only}, {"fragment_size_counts", fragment_counts},
         {"fragments_above_S", fragments_above_S}};
  if (has_exchanges) j["exchanges"] = exchanges;
  return j;
}

Json Daughters::state() const {
  Json j{{"breakages", breakages}, {"singlet_only", singlet_only}, {"fragments_above_S", fragments_above_S},
         {"fragment_counts", fragment_counts}};
  if (has_exchanges) j["exchanges"] = exchanges;
  return j;
}

void Daughters::restore(const JsonIn& j) {
  breakages = j.at("breakages").get<std::uint64_t>();
  singlet_only = j.at("singlet_only").get<std::uint64_t>();
  fragments_above_S = j.at("fragments_above_S").get<std::uint64_t>();
  fragment_counts = j.at("fragment_counts").get<std::vector<std::uint64_t>>();
  has_exchanges = j.contains("exchanges");  // (checkpoints from before the count: unknown)
  exchanges = has_exchanges ? j.at("exchanges").get<std::uint64_t>() : 0;
}

int ShearStatistics::interval_of(double t) const {
  // Intervals are contiguous and increasing: the last one starting at or before t.
  int k = 0;
  for (int i = 0; i < static_cast<int>(iv_.size()); ++i)
    if (iv_[i].spec.t_start_s <= t) k = i;
  return k;
}

void ShearStatistics::add_sample(double t, const Temperatures& temps, const Agglomerates& /*agg*/) {
  const auto S = static_cast<std::size_t>(S_);
  if (temps.count_by_size.size() != S || temps.theta_by_size_m2_s2.size() != S || temps.T_by_size_J.size() != S ||
      temps.theta_imposed_by_size_m2_s2.size() != S)
    throw InvalidParameter("ShearStatistics::add_sample: per-size temperatures must have S = " + std::to_string(S_) +
                           " entries");
  Interval& iv = iv_[interval_of(t)];
  ++iv.samples;
  ++iv.temp_samples;
  iv.sum_theta += temps.theta_particle_m2_s2;
  iv.sum_T += temps.T_particle_J;
  iv.sum_theta_imposed += temps.theta_imposed_m2_s2;
  iv.sum_T_imposed += temps.T_imposed_J;
  for (int i = 0; i < S_; ++i) {
    const auto c = temps.count_by_size[i];
    if (c == 0) continue;
    iv.agg_samples_size[i] += c;
    iv.sum_theta_size[i] += temps.theta_by_size_m2_s2[i] * static_cast<double>(c);
    iv.sum_T_size[i] += temps.T_by_size_J[i] * static_cast<double>(c);
    iv.sum_theta_imposed_size[i] += temps.theta_imposed_by_size_m2_s2[i] * static_cast<double>(c);
  }
  ++samples_total_;
  const double above = static_cast<double>(temps.particles_above_S) / static_cast<double>(particles_);
  sum_fraction_above_ += above;
  iv.sum_fraction_above += above;
  if (t >= w0_ && t < w1_) {
    const int b = std::min(blocks_ - 1, static_cast<int>(std::floor((t - w0_) / (w1_ - w0_) * blocks_)));
    block_sum_theta_[b] += temps.theta_particle_m2_s2;
    block_sum_T_[b] += temps.T_particle_J;
    block_sum_theta_imposed_[b] += temps.theta_imposed_m2_s2;
    ++block_n_[b];
  }
}

void ShearStatistics::add_exposure(double t) { ++iv_[interval_of(t)].samples; }

void ShearStatistics::add_impact_speed_11(double t, double vn) {
  Interval& iv = iv_[interval_of(t)];
  if (!(vn >= 0)) {
    ++iv.impact_receding;  // (already parting at its first sample: a grazing touch)
    return;
  }
  const auto b = static_cast<std::size_t>(vn / kImpactBinWidth_m_s);
  if (b >= iv.impact_11.size())
    ++iv.impact_above;
  else
    ++iv.impact_11[b];
}

void ShearStatistics::add_episode(const EpisodeRecord& e) {
  Interval& iv = iv_[interval_of(e.t_start_s)];
  if (e.size_j > S_) {
    ++iv.episodes_above_S;
  } else {
    PairCounts& pc = iv.pairs[{e.size_i, e.size_j}];
    switch (e.outcome) {
      case Outcome::Agglomeration: ++pc.agglomerations; break;
      case Outcome::Breakage: ++pc.breakages; break;
      case Outcome::Rebound: ++pc.rebounds; break;
    }
    if (e.decided_by == DecidedBy::NextCollision) ++pc.decided_next_collision;
    if (e.multibody) ++pc.multibody;
  }
  if (e.outcome == Outcome::Breakage) {  // daughter distribution of collision breakages (all sizes)
    daughters_.add(e, S_);
    iv.daughters.add(e, S_);
  }
}

void ShearStatistics::add_restructuring(const RestructuringRecord& r) {
  ++restructurings_;
  ++iv_[interval_of(r.t_s)].restructurings;
}

namespace {
Json nan_to_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }
}  // namespace

Json ShearStatistics::intervals_json() const {
  Json arr = Json::array();
  for (const auto& iv : iv_) {
    const double sampled = static_cast<double>(iv.samples) * sample_dt_;
    const double n = static_cast<double>(iv.temp_samples);
    Json j;
    j["index"] = iv.spec.index;
    j["shear_rate_s"] = iv.spec.shear_rate_s;
    j["t_start_s"] = iv.spec.t_start_s;
    j["t_end_s"] = iv.spec.t_end_s;
    j["samples"] = iv.samples;
    j["temperature_samples"] = iv.temp_samples;
    j["sampled_time_s"] = sampled;
    j["exposure_m3_s"] = sampled * volume_;
    j["theta_particle_m2_s2"] = nan_to_null(iv.temp_samples ? iv.sum_theta / n : NAN);
    j["T_particle_J"] = nan_to_null(iv.temp_samples ? iv.sum_T / n : NAN);
    j["theta_imposed_particle_m2_s2"] = nan_to_null(iv.temp_samples ? iv.sum_theta_imposed / n : NAN);
    j["T_imposed_particle_J"] = nan_to_null(iv.temp_samples ? iv.sum_T_imposed / n : NAN);
    Json th = Json::array(), tt = Json::array(), nd = Json::array(), thi = Json::array();
    for (int i = 0; i < S_; ++i) {
      const double c = static_cast<double>(iv.agg_samples_size[i]);
      th.push_back(nan_to_null(c > 0 ? iv.sum_theta_size[i] / c : NAN));
      thi.push_back(nan_to_null(c > 0 ? iv.sum_theta_imposed_size[i] / c : NAN));
      tt.push_back(nan_to_null(c > 0 ? iv.sum_T_size[i] / c : NAN));
      nd.push_back(iv.temp_samples ? c / n / volume_ : 0.0);  // time-averaged count per volume
    }
    j["theta_by_size_m2_s2"] = th;
    j["T_by_size_J"] = tt;
    j["theta_imposed_by_size_m2_s2"] = thi;
    j["mean_number_density_m3"] = nd;
    Json pairs = Json::array();
    for (const auto& [ij, pc] : iv.pairs)
      pairs.push_back(Json{{"i", ij.first}, {"j", ij.second}, {"collisions", pc.collisions()},
                           {"agglomerations", pc.agglomerations}, {"breakages", pc.breakages},
                           {"rebounds", pc.rebounds}, {"decided_next_collision", pc.decided_next_collision},
                           {"multibody", pc.multibody}});
    j["pairs"] = pairs;
    j["episodes_above_S"] = iv.episodes_above_S;
    j["restructuring_breakages"] = iv.restructurings;
    j["impact_speed_11"] = Json{{"bin_width_m_s", kImpactBinWidth_m_s}, {"counts", iv.impact_11},
                                {"above_range", iv.impact_above}, {"receding", iv.impact_receding}};
    if (per_interval_daughters_) {
      j["fraction_particles_above_S"] = iv.temp_samples ? iv.sum_fraction_above / n : 0.0;
      j["daughters"] = iv.daughters.json();
    }
    arr.push_back(std::move(j));
  }
  return arr;
}

Json ShearStatistics::daughters_json() const { return daughters_.json(); }

double ShearStatistics::fraction_particles_above_S() const {
  return samples_total_ ? sum_fraction_above_ / static_cast<double>(samples_total_) : 0.0;
}

std::uint64_t ShearStatistics::collisions_above_S_total() const {
  std::uint64_t k = 0;
  for (const auto& iv : iv_) k += iv.episodes_above_S;
  return k;
}

std::uint64_t ShearStatistics::collisions_total() const {
  std::uint64_t k = 0;
  for (const auto& iv : iv_)
    for (const auto& [ij, pc] : iv.pairs) k += pc.collisions();
  return k;
}

WindowMean ShearStatistics::window(int which) const {
  const auto& sums = which == 0 ? block_sum_theta_ : which == 1 ? block_sum_T_ : block_sum_theta_imposed_;
  WindowMean w;
  double total = 0;
  std::vector<double> means;
  for (int b = 0; b < blocks_; ++b) {
    if (block_n_[b] == 0) continue;
    total += sums[b];
    w.samples += block_n_[b];
    means.push_back(sums[b] / static_cast<double>(block_n_[b]));
  }
  w.blocks = static_cast<int>(means.size());
  if (w.samples == 0) {
    w.mean = w.stderr_ = NAN;
    return w;
  }
  w.mean = total / static_cast<double>(w.samples);
  if (means.size() < 2) {
    w.stderr_ = NAN;
    return w;
  }
  double bm = 0;
  for (double m : means) bm += m;
  bm /= static_cast<double>(means.size());
  double var = 0;
  for (double m : means) var += (m - bm) * (m - bm);
  var /= static_cast<double>(means.size() - 1);                        // sample variance of block means
  w.stderr_ = std::sqrt(var / static_cast<double>(means.size()));     // standard error of the mean
  return w;
}

Json ShearStatistics::state() const {
  Json j;
  Json ivs = Json::array();
  for (const auto& iv : iv_) {
    Json pairs = Json::array();
    for (const auto& [ij, pc] : iv.pairs)
      pairs.push_back({ij.first, ij.second, pc.agglomerations, pc.breakages, pc.rebounds, pc.decided_next_collision,
                       pc.multibody});
    ivs.push_back(Json{{"samples", iv.samples}, {"temp_samples", iv.temp_samples}, {"sum_theta", iv.sum_theta},
                       {"sum_T", iv.sum_T},
                       {"sum_theta_imposed", iv.sum_theta_imposed}, {"sum_T_imposed", iv.sum_T_imposed},
                       {"sum_theta_imposed_size", iv.sum_theta_imposed_size},
                       {"sum_theta_size", iv.sum_theta_size}, {"sum_T_size", iv.sum_T_size},
                       {"agg_samples_size", iv.agg_samples_size}, {"pairs", pairs},
                       {"episodes_above_S", iv.episodes_above_S}, {"restructurings", iv.restructurings},
                       {"sum_fraction_above", iv.sum_fraction_above}, {"daughters", iv.daughters.state()},
                       {"impact_11", iv.impact_11}, {"impact_above", iv.impact_above},
                       {"impact_receding", iv.impact_receding}});
  }
  j["per_interval_daughters"] = per_interval_daughters_;
  j["intervals"] = ivs;
  j["block_sum_theta"] = block_sum_theta_;
  j["block_sum_T"] = block_sum_T_;
  j["block_sum_theta_imposed"] = block_sum_theta_imposed_;
  j["block_n"] = block_n_;
  j["restructurings"] = restructurings_;
  j["breakages"] = daughters_.breakages;  // (flat keys: the checkpoint layout before Daughters)
  j["singlet_only"] = daughters_.singlet_only;
  j["fragments_above_S"] = daughters_.fragments_above_S;
  j["fragment_counts"] = daughters_.fragment_counts;
  if (daughters_.has_exchanges) j["exchanges"] = daughters_.exchanges;
  j["sum_fraction_above"] = sum_fraction_above_;
  j["samples_total"] = samples_total_;
  return j;
}

void ShearStatistics::restore(const JsonIn& j) {
  const auto& ivs = j.at("intervals");
  if (ivs.size() != iv_.size())
    throw InvalidParameter("checkpoint statistics: " + std::to_string(ivs.size()) + " intervals, run has " +
                           std::to_string(iv_.size()));
  for (std::size_t k = 0; k < iv_.size(); ++k) {
    const auto& s = ivs[k];
    Interval& iv = iv_[k];
    iv.samples = s.at("samples").get<std::uint64_t>();
    iv.temp_samples = s.at("temp_samples").get<std::uint64_t>();
    iv.sum_theta = s.at("sum_theta").get<double>();
    iv.sum_T = s.at("sum_T").get<double>();
    iv.sum_theta_imposed = s.at("sum_theta_imposed").get<double>();
    iv.sum_T_imposed = s.at("sum_T_imposed").get<double>();
    iv.sum_theta_imposed_size = s.at("sum_theta_imposed_size").get<std::vector<double>>();
    iv.sum_theta_size = s.at("sum_theta_size").get<std::vector<double>>();
    iv.sum_T_size = s.at("sum_T_size").get<std::vector<double>>();
    iv.agg_samples_size = s.at("agg_samples_size").get<std::vector<std::uint64_t>>();
    iv.pairs.clear();
    for (const auto& p : s.at("pairs")) {
      if (p.size() != 7) throw InvalidParameter("checkpoint statistics: pair counts from an older format");
      PairCounts pc{p[2].get<std::uint64_t>(), p[3].get<std::uint64_t>(), p[4].get<std::uint64_t>(),
                    p[5].get<std::uint64_t>(), p[6].get<std::uint64_t>()};
      iv.pairs[{p[0].get<int>(), p[1].get<int>()}] = pc;
    }
    iv.episodes_above_S = s.at("episodes_above_S").get<std::uint64_t>();
    iv.impact_11 = s.at("impact_11").get<std::vector<std::uint64_t>>();
    iv.impact_above = s.at("impact_above").get<std::uint64_t>();
    iv.impact_receding = s.at("impact_receding").get<std::uint64_t>();
    iv.restructurings = s.at("restructurings").get<std::uint64_t>();
    // Checkpoints written before the per-interval daughters existed carry none: the run's
    // per-interval figures would then miss its first part, so they are not written at all.
    if (s.contains("daughters")) {
      iv.sum_fraction_above = s.at("sum_fraction_above").get<double>();
      iv.daughters.restore(s.at("daughters"));
    } else {
      per_interval_daughters_ = false;
    }
  }
  if (j.contains("per_interval_daughters") && !j.at("per_interval_daughters").get<bool>()) per_interval_daughters_ = false;
  block_sum_theta_ = j.at("block_sum_theta").get<std::vector<double>>();
  block_sum_T_ = j.at("block_sum_T").get<std::vector<double>>();
  block_sum_theta_imposed_ = j.at("block_sum_theta_imposed").get<std::vector<double>>();
  block_n_ = j.at("block_n").get<std::vector<std::uint64_t>>();
  restructurings_ = j.at("restructurings").get<std::uint64_t>();
  daughters_.restore(j);
  sum_fraction_above_ = j.at("sum_fraction_above").get<double>();
  samples_total_ = j.at("samples_total").get<std::uint64_t>();
}

}  // namespace cohbench::dem
