// cohbench dem — collisions between agglomerates. Definition: events.h, docs/theory-events.md.
#include "dem/events.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::dem {

namespace {
constexpr const char* kStateFormat = "cohbench-events/2";
constexpr double kDefaultMaxOverSettle = 10.0;  // τ_max = 10 τ_settle unless given
constexpr double kDefaultDecideOverSettle = 0.5;  // τ_decide = τ_settle / 2 unless given
constexpr double kTimeSlack = 1e-9;  // relative: elapsed times are differences of sample times

std::vector<std::uint32_t> sorted_union(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  std::vector<std::uint32_t> u;
  u.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(u));
  return u;
}
}  // namespace

std::int64_t observer_sample_steps(const char* key, double fraction, double contact_time_s, double dt_s,
                                   bool require_tenth) {
  const auto k = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(fraction * contact_time_s / dt_s)));
  if (require_tenth && static_cast<double>(k) * dt_s > 0.1 * contact_time_s * (1 + 1e-12))
    throw InvalidParameter(std::string(key) + ": dt = " + format_number(dt_s) + " s exceeds t_c/10 = " +
                           format_number(0.1 * contact_time_s) + " s, so the observers cannot sample every t_c/10");
  return k;
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Agglomeration: return "agglomeration";
    case Outcome::Breakage: return "breakage";
    case Outcome::Rebound: return "rebound";
  }
  throw InvalidParameter("outcome: unknown value " + std::to_string(static_cast<int>(o)));
}

const char* decided_by_name(DecidedBy d) {
  switch (d) {
    case DecidedBy::Settled: return "settled";
    case DecidedBy::NextCollision: return "next_collision";
    case DecidedBy::MaxDuration: return "max_duration";
  }
  throw InvalidParameter("decided_by: unknown value " + std::to_string(static_cast<int>(d)));
}

void validate(const EventParams& p) {
  require_in_range("EventParams.settle_time_s", p.settle_time_s, Range::positive(), "s");
  if (p.max_duration_s > 0)
    require_in_range("EventParams.max_duration_s", p.max_duration_s, Range::at_least(p.settle_time_s), "s");
  if (p.decide_time_s >= 0)
    require_in_range("EventParams.decide_time_s", p.decide_time_s, Range::closed(0.0, p.settle_time_s), "s");
}

EventTracker::EventTracker(EventParams p) : params_(p) {
  validate(params_);
  if (params_.max_duration_s <= 0) params_.max_duration_s = kDefaultMaxOverSettle * params_.settle_time_s;
  if (params_.decide_time_s < 0) params_.decide_time_s = kDefaultDecideOverSettle * params_.settle_time_s;
}

void EventTracker::build_adjacency(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds) {
  // Undirected CSR of the current bond graph (built at most once per sample, when needed).
  const std::size_t n = prev_comp_.size();
  adj_start_.assign(n + 1, 0);
  for (const auto& [p, q] : bonds) {
    ++adj_start_[p + 1];
    ++adj_start_[q + 1];
  }
  for (std::size_t k = 0; k < n; ++k) adj_start_[k + 1] += adj_start_[k];
  adj_.resize(adj_start_[n]);
  std::vector<std::uint32_t> fill(adj_start_.begin(), adj_start_.end() - 1);
  for (const auto& [p, q] : bonds) {
    adj_[fill[p]++] = q;
    adj_[fill[q]++] = p;
  }
  adj_valid_ = true;
}

void EventTracker::restricted_signature(const Episode& e, std::vector<std::uint32_t>& sig) {
  // Components of the bond graph restricted to U, numbered by first appearance over ascending u.
  const std::uint64_t in_u = stamp_now_ + 1, seen = stamp_now_ + 2;
  stamp_now_ += 2;
  for (auto p : e.u) stamp_[p] = in_u;
  std::uint32_t groups = 0;
  for (auto p : e.u) {
    if (stamp_[p] != in_u) continue;
    const std::uint32_t g = groups++;
    stamp_[p] = seen;
    group_[p] = g;
    queue_.clear();
    queue_.push_back(p);
    for (std::size_t h = 0; h < queue_.size(); ++h) {
      const auto x = queue_[h];
      for (auto k = adj_start_[x]; k < adj_start_[x + 1]; ++k) {
        const auto y = adj_[k];
        if (stamp_[y] != in_u) continue;  // outside U, or already grouped
        stamp_[y] = seen;
        group_[y] = g;
        queue_.push_back(y);
      }
    }
  }
  sig.resize(e.u.size());
  for (std::size_t k = 0; k < e.u.size(); ++k) sig[k] = group_[e.u[k]];
}

void EventTracker::link(std::uint64_t id) {
  for (auto p : episodes_.at(id).u) episodes_of_[p].push_back(id);
}

void EventTracker::unlink(std::uint64_t id) {
  for (auto p : episodes_.at(id).u) {
    auto& v = episodes_of_[p];
    v.erase(std::remove(v.begin(), v.end(), id), v.end());
  }
}

void EventTracker::decide(std::uint64_t id, double t, DecidedBy how) {
  const Episode& e = episodes_.at(id);
  if (e.signature.size() != e.u.size())
    throw NumericalFailure("EventTracker: collision decided before its partition was recorded (internal error)");
  EpisodeRecord r;
  r.size_i = static_cast<int>(e.a.size());
  r.size_j = static_cast<int>(e.b.size());
  r.t_start_s = e.t_start;
  r.t_end_s = t;
  r.decided_by = how;
  r.multibody = e.multibody;
  r.overlapped = e.overlapped;
  std::uint32_t groups = 0;
  for (auto g : e.signature) groups = std::max(groups, g + 1);
  if (groups == 1) {
    r.outcome = Outcome::Agglomeration;
  } else {
    bool ab = groups == 2;
    if (ab) {  // A wholly in one group and B wholly in the other
      auto group_of = [&](std::uint32_t p) {
        return e.signature[static_cast<std::size_t>(std::lower_bound(e.u.begin(), e.u.end(), p) - e.u.begin())];
      };
      const auto ga = group_of(e.a.front()), gb = group_of(e.b.front());
      ab = ga != gb;
      for (auto p : e.a) ab = ab && group_of(p) == ga;
      for (auto p : e.b) ab = ab && group_of(p) == gb;
    }
    r.outcome = ab ? Outcome::Rebound : Outcome::Breakage;
    if (!ab) {
      std::vector<int> sizes(groups, 0);
      for (auto g : e.signature) ++sizes[g];
      r.fragments = std::move(sizes);
      std::sort(r.fragments.rbegin(), r.fragments.rend());
    }
  }
  ++counts_.collisions_decided;
  switch (how) {
    case DecidedBy::Settled: ++counts_.decided_settled; break;
    case DecidedBy::NextCollision: ++counts_.decided_next_collision; break;
    case DecidedBy::MaxDuration: ++counts_.decided_max_duration; break;
  }
  closed_.push_back(std::move(r));
  unlink(id);
  episodes_.erase(id);
}

void EventTracker::observe(double t, const Agglomerates& agg,
                           const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds) {
  const std::size_t n = agg.component.size();
  last_onsets_.clear();
  if (!have_prev_) {
    have_prev_ = true;
    episodes_of_.assign(n, {});
  } else {
    if (n != prev_comp_.size())
      throw InvalidParameter("EventTracker: particle count changed from " + std::to_string(prev_comp_.size()) +
                             " to " + std::to_string(n));
    stamp_.resize(n, 0);
    group_.resize(n, 0);
    touched_.resize(n, 0);
    adj_valid_ = false;
    if (bonds == prev_bonds_) {
      // Nothing changed since the previous sample (the common case): no onset, no split, no
      // partition change; only the time-based ends (a) and (c).
      std::vector<std::pair<std::uint64_t, DecidedBy>> done;
      for (const auto& [id, e] : episodes_) {
        if (t - e.t_change >= params_.settle_time_s * (1.0 - kTimeSlack))
          done.emplace_back(id, DecidedBy::Settled);
        else if (t - e.t_start >= params_.max_duration_s * (1.0 - kTimeSlack))
          done.emplace_back(id, DecidedBy::MaxDuration);
      }
      for (const auto& [id, how] : done) decide(id, t, how);
      return;
    }
    touched_list_.clear();
    // 1. Bond changes since the previous sample (both lists sorted by (p, q)).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> onset;  // body pairs (X < Y)
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, std::pair<std::uint32_t, std::uint32_t>>>
        onset_bond;  // ((X, Y), (p, q)): every new bond between distinct bodies
    std::size_t a = 0, b = 0;
    auto touch = [&](std::uint32_t p) {
      if (!touched_[p]) touched_list_.push_back(p);
      touched_[p] = 1;
    };
    auto mark = [&](const std::pair<std::uint32_t, std::uint32_t>& pq) {
      touch(pq.first);
      touch(pq.second);
    };
    while (a < bonds.size() || b < prev_bonds_.size()) {
      if (b == prev_bonds_.size() || (a < bonds.size() && bonds[a] < prev_bonds_[b])) {  // new bond
        const auto& [p, q] = bonds[a++];
        if (p >= n || q >= n) throw InvalidParameter("EventTracker: bond index beyond the particle count");
        touch(p);
        touch(q);
        const auto x = prev_comp_[p], y = prev_comp_[q];
        if (x == y) {
          ++counts_.bond_onsets_within_bodies;
        } else {
          ++counts_.bond_onsets_between_bodies;
          onset.emplace_back(std::min(x, y), std::max(x, y));
          onset_bond.push_back({{std::min(x, y), std::max(x, y)}, {p, q}});
        }
      } else if (a == bonds.size() || prev_bonds_[b] < bonds[a]) {  // broken bond
        mark(prev_bonds_[b++]);
      } else {
        ++a;
        ++b;
      }
    }
    std::sort(onset.begin(), onset.end());
    onset.erase(std::unique(onset.begin(), onset.end()), onset.end());
    std::sort(onset_bond.begin(), onset_bond.end());
    // Bodies of this sample's onsets, with the number of onsets each takes part in.
    std::vector<std::pair<std::uint32_t, int>> bodies;
    for (const auto& [x, y] : onset) {
      bodies.emplace_back(x, 1);
      bodies.emplace_back(y, 1);
    }
    std::sort(bodies.begin(), bodies.end());
    {
      std::vector<std::pair<std::uint32_t, int>> merged;
      for (const auto& bc : bodies)
        if (!merged.empty() && merged.back().first == bc.first)
          ++merged.back().second;
        else
          merged.push_back(bc);
      bodies.swap(merged);
    }
    auto onsets_of = [&](std::uint32_t x) {
      auto it = std::lower_bound(bodies.begin(), bodies.end(), std::make_pair(x, 0));
      return (it != bodies.end() && it->first == x) ? it->second : 0;
    };
    // 2. END (b): a pending collision holding a member of a body touched now is decided from the
    //    partition of the previous sample when the onset re-joins two of its own groups, or when
    //    that partition has been quiet for τ_decide; otherwise it goes on (overlapped).
    std::vector<std::uint64_t> touched_eps;
    for (const auto& [x, k] : bodies)
      for (auto p : prev_members(x))
        for (auto id : episodes_of_[p]) touched_eps.push_back(id);
    std::sort(touched_eps.begin(), touched_eps.end());
    touched_eps.erase(std::unique(touched_eps.begin(), touched_eps.end()), touched_eps.end());
    for (auto id : touched_eps) {
      Episode& e = episodes_.at(id);
      auto in_u = [&](std::uint32_t body) {  // the body holds a member of U
        for (auto p : prev_members(body))
          if (std::binary_search(e.u.begin(), e.u.end(), p)) return true;
        return false;
      };
      bool recontact = false;
      for (const auto& [x, y] : onset) recontact = recontact || (in_u(x) && in_u(y));
      if (recontact || t - e.t_change >= params_.decide_time_s * (1.0 - kTimeSlack)) {
        decide(id, t, DecidedBy::NextCollision);
      } else if (!e.overlapped) {
        e.overlapped = true;
        ++counts_.overlapped_collisions;
      }
    }
    // 3. ONSET: one collision per pair of previous bodies.
    std::vector<std::uint64_t> started;
    for (const auto& [x, y] : onset) {
      Episode e;
      e.a.assign(prev_members(x).begin(), prev_members(x).end());
      e.b.assign(prev_members(y).begin(), prev_members(y).end());
      if (e.b.size() < e.a.size()) std::swap(e.a, e.b);  // the smaller body first (ties: smaller first member)
      e.u = sorted_union(e.a, e.b);
      e.t_start = e.t_change = t;
      e.multibody = onsets_of(x) > 1 || onsets_of(y) > 1;
      ++counts_.collisions_started;
      if (e.multibody) ++counts_.multibody_collisions;
      {  // the first new bond (in bond order) of this body pair
        const auto it = std::lower_bound(onset_bond.begin(), onset_bond.end(), std::make_pair(std::make_pair(x, y), std::make_pair(0u, 0u)));
        OnsetBond ob;
        ob.p = it->second.first;
        ob.q = it->second.second;
        ob.size_i = static_cast<int>(e.a.size());
        ob.size_j = static_cast<int>(e.b.size());
        last_onsets_.push_back(ob);
      }
      const auto id = next_id_++;
      episodes_.emplace(id, std::move(e));
      link(id);
      started.push_back(id);
    }
    // 4. RESTRUCTURING: a previous body split now, not met by another body, holding no member
    //    of a pending collision.
    for (std::size_t x = 0; x < prev_count(); ++x) {
      const auto mem = prev_members(static_cast<std::uint32_t>(x));
      if (mem.size() < 2) continue;
      bool one_piece = true;  // still one piece (the common case)
      for (auto p : mem) one_piece = one_piece && agg.component[p] == agg.component[mem.front()];
      if (one_piece) continue;
      if (onsets_of(static_cast<std::uint32_t>(x)) > 0) continue;
      bool free = true;
      for (auto p : mem) free = free && episodes_of_[p].empty();
      if (!free) continue;
      std::map<std::uint32_t, int> pieces;
      for (auto p : mem) ++pieces[agg.component[p]];
      RestructuringRecord r;
      r.t_s = t;
      r.size = static_cast<int>(mem.size());
      for (const auto& [c, k] : pieces) r.fragments.push_back(k);
      std::sort(r.fragments.rbegin(), r.fragments.rend());
      restructurings_.push_back(std::move(r));
      ++counts_.restructurings;
    }
    // 5. Progress: the restricted partition of every pending collision; END (a) and (c).
    std::vector<std::uint32_t> sig;
    std::vector<std::pair<std::uint64_t, DecidedBy>> done;
    for (auto& [id, e] : episodes_) {
      bool changed = e.signature.empty();  // started at this sample
      for (std::size_t k = 0; !changed && k < e.u.size(); ++k) changed = touched_[e.u[k]] != 0;
      if (changed) {
        if (!adj_valid_) build_adjacency(bonds);
        restricted_signature(e, sig);
        if (sig != e.signature) {
          if (!e.signature.empty()) e.t_change = t;
          e.signature = sig;
        }
      }
      if (t - e.t_change >= params_.settle_time_s * (1.0 - kTimeSlack))
        done.emplace_back(id, DecidedBy::Settled);
      else if (t - e.t_start >= params_.max_duration_s * (1.0 - kTimeSlack))
        done.emplace_back(id, DecidedBy::MaxDuration);
    }
    for (const auto& [id, how] : done) decide(id, t, how);
    for (auto p : touched_list_) touched_[p] = 0;
  }
  prev_comp_ = agg.component;  // copy-assignment reuses the storage of the previous sample
  set_prev(agg);
  prev_bonds_ = bonds;
}

void EventTracker::set_prev(const Agglomerates& agg) {
  prev_off_.resize(agg.count() + 1);
  prev_flat_.resize(agg.component.size());
  std::uint32_t k = 0;
  for (std::size_t c = 0; c < agg.count(); ++c) {
    prev_off_[c] = k;
    for (auto p : agg.members[c]) prev_flat_[k++] = p;
  }
  prev_off_[agg.count()] = k;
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

Json EventTracker::state() const {
  if (!closed_.empty() || !restructurings_.empty())
    throw InvalidParameter("EventTracker::state: closed records must be taken before a checkpoint");
  Json j;
  j["format"] = kStateFormat;
  j["settle_time_s"] = params_.settle_time_s;
  j["max_duration_s"] = params_.max_duration_s;
  j["decide_time_s"] = params_.decide_time_s;
  j["have_prev"] = have_prev_;
  j["prev_comp"] = prev_comp_;
  std::vector<std::uint32_t> flat;
  flat.reserve(2 * prev_bonds_.size());
  for (const auto& [p, q] : prev_bonds_) {
    flat.push_back(p);
    flat.push_back(q);
  }
  j["prev_bonds"] = flat;
  j["next_id"] = next_id_;
  j["counts"] = Json{{"collisions_started", counts_.collisions_started},
                     {"collisions_decided", counts_.collisions_decided},
                     {"bond_onsets_between_bodies", counts_.bond_onsets_between_bodies},
                     {"bond_onsets_within_bodies", counts_.bond_onsets_within_bodies},
                     {"multibody_collisions", counts_.multibody_collisions},
                     {"overlapped_collisions", counts_.overlapped_collisions},
                     {"decided_settled", counts_.decided_settled},
                     {"decided_next_collision", counts_.decided_next_collision},
                     {"decided_max_duration", counts_.decided_max_duration},
                     {"restructurings", counts_.restructurings}};
  Json eps = Json::array();
  for (const auto& [id, e] : episodes_)
    eps.push_back(Json{{"id", id}, {"a", e.a}, {"b", e.b}, {"t_start", e.t_start}, {"t_change", e.t_change},
                       {"multibody", e.multibody}, {"overlapped", e.overlapped}, {"signature", e.signature}});
  j["episodes"] = eps;
  return j;
}

void EventTracker::restore(const JsonIn& j) {
  const std::string fmt = j.contains("format") ? j.at("format").get<std::string>() : std::string("(none)");
  if (fmt != kStateFormat)
    throw InvalidParameter("checkpoint: event-tracker state format '" + fmt + "', this build reads '" + kStateFormat +
                           "' (the collision definition changed: every onset is a collision, docs/theory-events.md); "
                           "rerun the replicate from its start");
  params_.settle_time_s = j.at("settle_time_s").get<double>();
  params_.max_duration_s = j.at("max_duration_s").get<double>();
  params_.decide_time_s = j.at("decide_time_s").get<double>();
  validate(params_);
  have_prev_ = j.at("have_prev").get<bool>();
  prev_comp_ = j.at("prev_comp").get<std::vector<std::uint32_t>>();
  const auto flat = j.at("prev_bonds").get<std::vector<std::uint32_t>>();
  prev_bonds_.clear();
  for (std::size_t k = 0; k + 1 < flat.size(); k += 2) prev_bonds_.emplace_back(flat[k], flat[k + 1]);
  next_id_ = j.at("next_id").get<std::uint64_t>();
  const auto& c = j.at("counts");
  counts_.collisions_started = c.at("collisions_started").get<std::uint64_t>();
  counts_.collisions_decided = c.at("collisions_decided").get<std::uint64_t>();
  counts_.bond_onsets_between_bodies = c.at("bond_onsets_between_bodies").get<std::uint64_t>();
  counts_.bond_onsets_within_bodies = c.at("bond_onsets_within_bodies").get<std::uint64_t>();
  counts_.multibody_collisions = c.at("multibody_collisions").get<std::uint64_t>();
  counts_.overlapped_collisions = c.at("overlapped_collisions").get<std::uint64_t>();
  counts_.decided_settled = c.at("decided_settled").get<std::uint64_t>();
  counts_.decided_next_collision = c.at("decided_next_collision").get<std::uint64_t>();
  counts_.decided_max_duration = c.at("decided_max_duration").get<std::uint64_t>();
  counts_.restructurings = c.at("restructurings").get<std::uint64_t>();
  // Members of the previous partition, rebuilt from prev_comp (components numbered densely).
  {
    std::uint32_t nc = 0;
    for (auto comp : prev_comp_) nc = std::max(nc, comp + 1);
    Agglomerates prev;
    prev.component = prev_comp_;
    prev.members.assign(nc, {});
    for (std::uint32_t p = 0; p < prev_comp_.size(); ++p) prev.members[prev_comp_[p]].push_back(p);
    set_prev(prev);
  }
  episodes_.clear();
  episodes_of_.assign(prev_comp_.size(), {});
  for (const auto& ej : j.at("episodes")) {
    Episode e;
    e.a = ej.at("a").get<std::vector<std::uint32_t>>();
    e.b = ej.at("b").get<std::vector<std::uint32_t>>();
    e.u = sorted_union(e.a, e.b);
    e.t_start = ej.at("t_start").get<double>();
    e.t_change = ej.at("t_change").get<double>();
    e.multibody = ej.at("multibody").get<bool>();
    e.overlapped = ej.at("overlapped").get<bool>();
    e.signature = ej.at("signature").get<std::vector<std::uint32_t>>();
    const auto id = ej.at("id").get<std::uint64_t>();
    episodes_.emplace(id, std::move(e));
    link(id);
  }
  closed_.clear();
  restructurings_.clear();
}

}  // namespace cohbench::dem
