// cohbench dem — collision episodes between agglomerates. Definition: events.h, docs/theory-events.md.
#include "dem/events.h"

#include <algorithm>
#include <set>
#include <string>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::dem {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Agglomeration: return "agglomeration";
    case Outcome::Breakage: return "breakage";
    case Outcome::Rebound: return "rebound";
    case Outcome::Interrupted: return "interrupted";
  }
  throw InvalidParameter("outcome: unknown value " + std::to_string(static_cast<int>(o)));
}

void validate(const EventParams& p) {
  require_in_range("EventParams.settle_time_s", p.settle_time_s, Range::positive(), "s");
}

EventTracker::EventTracker(EventParams p) : params_(p) { validate(params_); }

namespace {
std::vector<std::uint32_t> sorted_union(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  std::vector<std::uint32_t> u;
  u.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(u));
  return u;
}
}  // namespace

std::vector<std::uint32_t> EventTracker::signature_of(const Episode& e, const Agglomerates& agg) const {
  // Canonical form of the partition of u: each member's group numbered by first appearance.
  std::vector<std::uint32_t> sig(e.u.size());
  std::map<std::uint32_t, std::uint32_t> first;
  for (std::size_t k = 0; k < e.u.size(); ++k) {
    const auto c = agg.component[e.u[k]];
    auto it = first.find(c);
    if (it == first.end()) it = first.emplace(c, static_cast<std::uint32_t>(first.size())).first;
    sig[k] = it->second;
  }
  return sig;
}

void EventTracker::assign(std::uint64_t id) {
  for (auto p : episodes_.at(id).u) episode_of_[p] = static_cast<std::int64_t>(id);
}

std::uint64_t EventTracker::merge_into_quarantine(const std::vector<std::uint64_t>& ids,
                                                  const std::vector<std::uint32_t>& extra, double t) {
  // Target: the smallest-id quarantine among ids, else a new one.
  std::uint64_t target = 0;
  bool found = false;
  for (auto id : ids)
    if (episodes_.at(id).quarantine && (!found || id < target)) {
      target = id;
      found = true;
    }
  if (!found) {
    target = next_id_++;
    Episode q;
    q.quarantine = true;
    q.t_start = t;
    episodes_.emplace(target, std::move(q));
  }
  Episode& q = episodes_.at(target);
  for (auto id : ids) {
    if (id == target) continue;
    Episode& e = episodes_.at(id);
    if (!e.quarantine) {  // a two-body episode disturbed by a third body: interrupted
      EpisodeRecord r;
      r.outcome = Outcome::Interrupted;
      r.size_i = static_cast<int>(std::min(e.a.size(), e.b.size()));
      r.size_j = static_cast<int>(std::max(e.a.size(), e.b.size()));
      r.t_start_s = e.t_start;
      r.t_end_s = t;
      closed_.push_back(std::move(r));
    }
    q.u = sorted_union(q.u, e.u);
    episodes_.erase(id);
  }
  std::vector<std::uint32_t> ex = extra;
  std::sort(ex.begin(), ex.end());
  ex.erase(std::unique(ex.begin(), ex.end()), ex.end());
  q.u = sorted_union(q.u, ex);
  q.t_change = t;
  q.signature.clear();  // recomputed at the progress step
  assign(target);
  return target;
}

void EventTracker::enforce_closure(double t, const Agglomerates& agg) {
  // Invariant after this: every current agglomerate lies wholly inside one open episode or is free.
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t c = 0; c < agg.count(); ++c) {
      const auto& mem = agg.members[c];
      // all free, or all in one episode: nothing to close (the common case)
      if (same_for_all(mem, episode_of_)) continue;
      std::set<std::uint64_t> eps;
      std::vector<std::uint32_t> free;
      for (auto p : mem) {
        if (episode_of_[p] < 0)
          free.push_back(p);
        else
          eps.insert(static_cast<std::uint64_t>(episode_of_[p]));
      }
      if (eps.empty() || (eps.size() == 1 && free.empty())) continue;
      merge_into_quarantine(std::vector<std::uint64_t>(eps.begin(), eps.end()), free, t);
      changed = true;
    }
  }
}

void EventTracker::observe(double t, const Agglomerates& agg) {
  const std::size_t n = agg.component.size();
  if (!have_prev_) {
    have_prev_ = true;
    episode_of_.assign(n, -1);
  } else {
    if (n != prev_comp_.size())
      throw InvalidParameter("EventTracker: particle count changed from " + std::to_string(prev_comp_.size()) +
                             " to " + std::to_string(n));
    // 1. Third bodies touching open episodes.
    enforce_closure(t, agg);
    // 2. New contacts between free agglomerates that were apart at the previous sample.
    std::vector<bool> started(prev_members_.size(), false);
    for (std::size_t c = 0; c < agg.count(); ++c) {
      const auto& mem = agg.members[c];
      if (episode_of_[mem.front()] >= 0) continue;  // wholly inside an episode (invariant)
      if (same_for_all(mem, prev_comp_)) continue;  // one parent: no new contact (the common case)
      std::set<std::uint32_t> parents;
      for (auto p : mem) parents.insert(prev_comp_[p]);
      if (parents.size() < 2) continue;
      for (auto x : parents) started[x] = true;
      std::vector<std::uint32_t> u;
      for (auto x : parents) u = sorted_union(u, prev_members_[x]);
      // Members of these parents already claimed by an episode started at this sample
      // (a parent that split and met two bodies at once): quarantine.
      std::set<std::uint64_t> clash;
      for (auto p : u)
        if (episode_of_[p] >= 0) clash.insert(static_cast<std::uint64_t>(episode_of_[p]));
      if (parents.size() > 2 || !clash.empty()) {
        if (parents.size() > 2) ++multibody_starts_;
        merge_into_quarantine(std::vector<std::uint64_t>(clash.begin(), clash.end()), u, t);
        continue;
      }
      const auto x = *parents.begin(), y = *std::next(parents.begin());
      Episode e;
      e.a = prev_members_[x];
      e.b = prev_members_[y];
      // Order: the smaller body first (ties: the one with the smaller first member).
      if (e.b.size() < e.a.size()) std::swap(e.a, e.b);
      e.u = std::move(u);
      e.t_start = t;
      e.t_change = t;
      const auto id = next_id_++;
      episodes_.emplace(id, std::move(e));
      assign(id);
    }
    // Parents split over several agglomerates may leave a piece beside a free body: re-close.
    enforce_closure(t, agg);
    // 3. Restructuring: a free previous agglomerate now split, with no new contact.
    for (std::size_t x = 0; x < prev_members_.size(); ++x) {
      if (started[x]) continue;
      const auto& mem = prev_members_[x];
      if (mem.size() < 2) continue;
      if (same_for_all(mem, agg.component)) continue;  // still one piece (the common case)
      bool all_free = true;
      std::map<std::uint32_t, int> pieces;
      for (auto p : mem) {
        all_free = all_free && episode_of_[p] < 0;
        ++pieces[agg.component[p]];
      }
      if (!all_free || pieces.size() < 2) continue;
      RestructuringRecord r;
      r.t_s = t;
      r.size = static_cast<int>(mem.size());
      for (const auto& [c, k] : pieces) r.fragments.push_back(k);
      std::sort(r.fragments.rbegin(), r.fragments.rend());
      restructurings_.push_back(std::move(r));
    }
    // 4. Progress: an episode ends when its partition has been unchanged for tau_settle.
    constexpr double kTimeSlack = 1e-9;  // relative: t - t_change is a difference of sample times
    std::vector<std::uint64_t> done;
    for (auto& [id, e] : episodes_) {
      auto sig = signature_of(e, agg);
      if (sig != e.signature) {  // (a new episode has t_change = t already)
        e.t_change = t;
        e.signature = std::move(sig);
      }
      if (t - e.t_change < params_.settle_time_s * (1.0 - kTimeSlack)) continue;
      done.push_back(id);
    }
    for (auto id : done) {
      Episode& e = episodes_.at(id);
      if (e.quarantine) {
        ++quarantines_closed_;
      } else {
        EpisodeRecord r;
        r.size_i = static_cast<int>(e.a.size());
        r.size_j = static_cast<int>(e.b.size());
        r.t_start_s = e.t_start;
        r.t_end_s = t;
        std::map<std::uint32_t, std::vector<std::uint32_t>> groups;
        for (std::size_t k = 0; k < e.u.size(); ++k) groups[e.signature[k]].push_back(e.u[k]);
        if (groups.size() == 1) {
          r.outcome = Outcome::Agglomeration;
        } else {
          bool ab = groups.size() == 2;
          if (ab) {
            const auto& g0 = groups.begin()->second;
            const auto& g1 = std::next(groups.begin())->second;
            ab = (g0 == e.a && g1 == e.b) || (g0 == e.b && g1 == e.a);
          }
          r.outcome = ab ? Outcome::Rebound : Outcome::Breakage;
          if (!ab) {
            for (const auto& [g, m] : groups) r.fragments.push_back(static_cast<int>(m.size()));
            std::sort(r.fragments.rbegin(), r.fragments.rend());
          }
        }
        closed_.push_back(std::move(r));
      }
      for (auto p : e.u) episode_of_[p] = -1;
      episodes_.erase(id);
    }
  }
  prev_comp_ = agg.component;  // copy-assignment reuses the storage of the previous sample
  prev_members_ = agg.members;
}

std::vector<EpisodeRecord> EventTracker::take_closed() {
  std::vector<EpisodeRecord> out;
  out.swap(closed_);
  return out;
}

std::vector<RestructuringRecord> EventTracker::take_restructurings() {
  std::vector<RestructuringRecord> out;
  out.swap(restructurings_);
  return out;
}

std::size_t EventTracker::open_episodes() const {
  std::size_t k = 0;
  for (const auto& [id, e] : episodes_) k += e.quarantine ? 0 : 1;
  return k;
}

std::size_t EventTracker::open_quarantines() const { return episodes_.size() - open_episodes(); }

Json EventTracker::state() const {
  Json j;
  j["settle_time_s"] = params_.settle_time_s;
  j["have_prev"] = have_prev_;
  j["prev_comp"] = prev_comp_;
  j["episode_of"] = episode_of_;
  j["next_id"] = next_id_;
  j["multibody_starts"] = multibody_starts_;
  j["quarantines_closed"] = quarantines_closed_;
  Json eps = Json::array();
  for (const auto& [id, e] : episodes_)
    eps.push_back(Json{{"id", id}, {"quarantine", e.quarantine}, {"a", e.a}, {"b", e.b}, {"u", e.u},
                       {"t_start", e.t_start}, {"t_change", e.t_change}, {"signature", e.signature}});
  j["episodes"] = eps;
  if (!closed_.empty() || !restructurings_.empty())
    throw InvalidParameter("EventTracker::state: closed records must be taken before a checkpoint");
  return j;
}

void EventTracker::restore(const Json& j) {
  params_.settle_time_s = j.at("settle_time_s").get<double>();
  validate(params_);
  have_prev_ = j.at("have_prev").get<bool>();
  prev_comp_ = j.at("prev_comp").get<std::vector<std::uint32_t>>();
  episode_of_ = j.at("episode_of").get<std::vector<std::int64_t>>();
  next_id_ = j.at("next_id").get<std::uint64_t>();
  multibody_starts_ = j.at("multibody_starts").get<std::uint64_t>();
  quarantines_closed_ = j.at("quarantines_closed").get<std::uint64_t>();
  // Members of the previous partition, rebuilt from prev_comp (components numbered densely).
  std::uint32_t nc = 0;
  for (auto c : prev_comp_) nc = std::max(nc, c + 1);
  prev_members_.assign(nc, {});
  for (std::uint32_t p = 0; p < prev_comp_.size(); ++p) prev_members_[prev_comp_[p]].push_back(p);
  episodes_.clear();
  for (const auto& ej : j.at("episodes")) {
    Episode e;
    e.quarantine = ej.at("quarantine").get<bool>();
    e.a = ej.at("a").get<std::vector<std::uint32_t>>();
    e.b = ej.at("b").get<std::vector<std::uint32_t>>();
    e.u = ej.at("u").get<std::vector<std::uint32_t>>();
    e.t_start = ej.at("t_start").get<double>();
    e.t_change = ej.at("t_change").get<double>();
    e.signature = ej.at("signature").get<std::vector<std::uint32_t>>();
    episodes_.emplace(ej.at("id").get<std::uint64_t>(), std::move(e));
  }
  closed_.clear();
  restructurings_.clear();
}

}  // namespace cohbench::dem
