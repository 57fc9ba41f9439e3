// cohbench coupling — the riser's collision observer (riser_collisions.h).
#include "coupling/riser_collisions.h"

#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::coupling {

namespace {
using Clock = std::chrono::steady_clock;
constexpr double kBin = dem::ShearStatistics::kImpactBinWidth_m_s;
constexpr int kBins = dem::ShearStatistics::kImpactBins;
}  // namespace

RiserCollisions::RiserCollisions(RiserCollisionSpec spec, std::size_t particles)
    : spec_(spec), tracker_(spec.events), uf_(particles) {
  require_in_range("riser collisions: sample steps", static_cast<double>(spec_.sample_steps), Range::at_least(1.0));
  require_in_range("riser collisions: sizes", spec_.sizes, Range::at_least(1.0));
  require_in_range("riser collisions: box volume", spec_.box_volume_m3, Range::positive(), "m^3");
  daughters_.fragment_counts.assign(static_cast<std::size_t>(spec_.sizes), 0);
  hist_11_.assign(kBins, 0);
}

void RiserCollisions::add_impact(const dem::DemSystem& sys, const dem::OnsetBond& o, double t) {
  if (t < spec_.window_start_s) return;
  if (o.size_j > spec_.sizes) return;  // bodies above S: counted with their outcomes only
  const int p = static_cast<int>(o.p), q = static_cast<int>(o.q);
  const auto d = sys.displacement(p, q);  // r_p - r_q, minimum image
  const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double rv[3] = {sys.vx()[o.p] - sys.vx()[o.q], sys.vy()[o.p] - sys.vy()[o.q], sys.vz()[o.p] - sys.vz()[o.q]};
  const double vn = -(rv[0] * d[0] + rv[1] * d[1] + rv[2] * d[2]) / r;
  auto& ps = pairs_[{o.size_i, o.size_j}];
  if (!(vn > 0.0)) {
    ++ps.receding;
    return;
  }
  ++ps.impacts;
  ps.sum_vn += vn;
  ps.sum_vn2 += vn * vn;
  if (o.size_i == 1 && o.size_j == 1) {
    const auto b = static_cast<std::int64_t>(std::floor(vn / kBin));
    if (b < kBins)
      ++hist_11_[static_cast<std::size_t>(b)];
    else
      ++hist_11_above_;
  }
}

void RiserCollisions::observe(const dem::DemSystem& sys) {
  const auto t0 = Clock::now();
  const double t = sys.time();
  std::swap(bonds_, prev_bonds_);
  bonds_.clear();
  for (const auto& [i, j] : sys.bonded_pairs()) bonds_.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
  if (!agg_valid_ || bonds_ != prev_bonds_) dem::find_agglomerates(static_cast<std::size_t>(sys.size()), bonds_, agg_, uf_);
  agg_valid_ = true;
  tracker_.observe(t, agg_, bonds_);
  if (samples_ == 0) {
    t_first_ = t;
    onsets_at_start_ = sys.contact_onsets();
  } else {
    for (const auto& o : tracker_.last_onsets()) add_impact(sys, o, t);
  }
  for (const auto& e : tracker_.take_closed()) {
    if (e.t_start_s < spec_.window_start_s) continue;
    if (e.size_j > spec_.sizes) {
      ++above_S_;
      continue;
    }
    auto& c = pairs_[{e.size_i, e.size_j}].outcomes;
    switch (e.outcome) {
      case dem::Outcome::Agglomeration: ++c.agglomerations; break;
      case dem::Outcome::Breakage:
        ++c.breakages;
        daughters_.add(e, spec_.sizes);
        break;
      case dem::Outcome::Rebound: ++c.rebounds; break;
    }
    if (e.decided_by == dem::DecidedBy::NextCollision) ++c.decided_next_collision;
    if (e.multibody) ++c.multibody;
  }
  for (const auto& r : tracker_.take_restructurings())
    if (r.t_s >= spec_.window_start_s) ++restructurings_;
  t_last_ = t;
  onsets_now_ = sys.contact_onsets();
  ++samples_;
  seconds_ += std::chrono::duration<double>(Clock::now() - t0).count();
}

Json RiserCollisions::summary() const {
  const double w0 = std::max(spec_.window_start_s, t_first_);
  const double exposure = spec_.box_volume_m3 * std::max(0.0, t_last_ - w0);  // [m^3 s]
  Json pairs = Json::array();
  for (const auto& [ij, s] : pairs_) {
    const double n = static_cast<double>(s.outcomes.collisions());
    Json p;
    p["i"] = ij.first;
    p["j"] = ij.second;
    p["collisions"] = s.outcomes.collisions();
    p["agglomerations"] = s.outcomes.agglomerations;
    p["breakages"] = s.outcomes.breakages;
    p["rebounds"] = s.outcomes.rebounds;
    p["decided_by_next_collision"] = s.outcomes.decided_next_collision;
    p["multibody"] = s.outcomes.multibody;
    if (n > 0) {
      p["psi_a"] = static_cast<double>(s.outcomes.agglomerations) / n;
      p["psi_b"] = static_cast<double>(s.outcomes.breakages) / n;
    } else {
      p["psi_a"] = nullptr;
      p["psi_b"] = nullptr;
    }
    p["rate_per_m3_s"] = exposure > 0 ? n / exposure : 0.0;
    p["impacts"] = s.impacts;
    p["receding_first_bonds"] = s.receding;
    if (s.impacts > 0) {
      const double k = static_cast<double>(s.impacts);
      p["impact_speed_mean_m_s"] = s.sum_vn / k;
      p["impact_speed_rms_m_s"] = std::sqrt(s.sum_vn2 / k);
    } else {
      p["impact_speed_mean_m_s"] = nullptr;
      p["impact_speed_rms_m_s"] = nullptr;
    }
    pairs.push_back(p);
  }
  const auto& c = tracker_.counts();
  Json j;
  j["definition"] = "every-onset (docs/theory-events.md): the shear DEM's tracker on the riser's bonds";
  j["sample_interval_s"] = spec_.sample_interval_s;
  j["sample_steps"] = spec_.sample_steps;
  j["contact_time_s"] = spec_.contact_time_s;
  j["settle_time_s"] = spec_.events.settle_time_s;
  j["decide_time_s"] = spec_.events.decide_time_s;
  j["max_duration_s"] = spec_.events.max_duration_s;
  j["window_s"] = {w0, t_last_};
  j["exposure_m3_s"] = exposure;
  j["pairs"] = pairs;
  j["collisions_above_S"] = above_S_;
  j["daughters"] = daughters_.json();
  j["restructurings"] = restructurings_;
  j["impact_speed_11"] = {{"bin_m_s", kBin}, {"counts", hist_11_}, {"above_range", hist_11_above_}};
  j["pending_at_end"] = tracker_.open_episodes();
  // whole run (from the first sample), for the accounting checks
  j["run"] = {{"samples", samples_},
              {"collisions_started", c.collisions_started},
              {"collisions_decided", c.collisions_decided},
              {"bond_onsets_between_bodies", c.bond_onsets_between_bodies},
              {"bond_onsets_within_bodies", c.bond_onsets_within_bodies},
              {"multibody_collisions", c.multibody_collisions},
              {"overlapped_collisions", c.overlapped_collisions},
              {"restructurings", c.restructurings},
              {"contact_onsets_engine", onsets_now_ - onsets_at_start_}};
  j["observer_wall_s"] = seconds_;
  return j;
}

Json RiserCollisions::state() const {
  Json pairs = Json::array();
  for (const auto& [ij, s] : pairs_)
    pairs.push_back({ij.first, ij.second, s.outcomes.agglomerations, s.outcomes.breakages, s.outcomes.rebounds,
                     s.outcomes.decided_next_collision, s.outcomes.multibody, s.impacts, s.receding, s.sum_vn, s.sum_vn2});
  Json j;
  j["tracker"] = tracker_.state();
  j["pairs"] = pairs;
  j["daughters"] = daughters_.state();
  j["hist_11"] = hist_11_;
  j["hist_11_above"] = hist_11_above_;
  j["above_S"] = above_S_;
  j["restructurings"] = restructurings_;
  j["samples"] = samples_;
  j["t_first"] = t_first_;
  j["t_last"] = t_last_;
  j["onsets_at_start"] = onsets_at_start_;
  j["onsets_now"] = onsets_now_;
  j["bonds"] = bonds_;
  j["seconds"] = seconds_;
  return j;
}

void RiserCollisions::restore(const JsonIn& j) {
  tracker_.restore(j.at("tracker"));
  pairs_.clear();
  for (const auto& p : j.at("pairs")) {
    RiserPairStats s;
    s.outcomes.agglomerations = p.at(2).get<std::uint64_t>();
    s.outcomes.breakages = p.at(3).get<std::uint64_t>();
    s.outcomes.rebounds = p.at(4).get<std::uint64_t>();
    s.outcomes.decided_next_collision = p.at(5).get<std::uint64_t>();
    s.outcomes.multibody = p.at(6).get<std::uint64_t>();
    s.impacts = p.at(7).get<std::uint64_t>();
    s.receding = p.at(8).get<std::uint64_t>();
    s.sum_vn = p.at(9).get<double>();
    s.sum_vn2 = p.at(10).get<double>();
    pairs_[{p.at(0).get<int>(), p.at(1).get<int>()}] = s;
  }
  daughters_.restore(j.at("daughters"));
  hist_11_ = j.at("hist_11").get<std::vector<std::uint64_t>>();
  hist_11_above_ = j.at("hist_11_above").get<std::uint64_t>();
  above_S_ = j.at("above_S").get<std::uint64_t>();
  restructurings_ = j.at("restructurings").get<std::uint64_t>();
  samples_ = j.at("samples").get<std::uint64_t>();
  t_first_ = j.at("t_first").get<double>();
  t_last_ = j.at("t_last").get<double>();
  onsets_at_start_ = j.at("onsets_at_start").get<std::uint64_t>();
  onsets_now_ = j.at("onsets_now").get<std::uint64_t>();
  bonds_ = j.at("bonds").get<std::vector<std::pair<std::uint32_t, std::uint32_t>>>();
  agg_valid_ = false;  // the next sample recomputes the partition (a function of the bonds)
  seconds_ = j.at("seconds").get<double>();
}

}  // namespace cohbench::coupling
