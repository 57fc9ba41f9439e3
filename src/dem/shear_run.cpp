// cohbench dem — oscillating-shear driver (see shear_run.h).
#include "dem/shear_run.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <variant>

#include "core/atomic_file.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/table.h"
#include "core/validate.h"
#include "dem/checkpoint.h"
#include "dem/events.h"
#include "dem/observe_snapshot.h"
#include "dem/snapshot.h"
#include "dem/statistics.h"
#include "dem/system.h"

namespace cohbench::dem {

namespace {

using Clock = std::chrono::steady_clock;

Json scene_json(const scene::Scene& s) {
  Json j = Json::object();
  for (const auto& k : s.keys()) std::visit([&](const auto& v) { j[k] = v; }, s.value(k));
  return j;
}

/// Everything derived from the scene that fixes the run (identical for a fresh and a resumed run).
struct Plan {
  DemConfig cfg;
  double contact_time_s = 0;   // t_c at dem.reference_impact_speed [s]
  std::int64_t sample_steps = 1;   // K
  std::int64_t total_steps = 0;
  std::int64_t output_every = 1;   // samples per time-series row
  std::int64_t temperature_every = 1;  // samples per averaged temperature sample
  std::int64_t checkpoint_every = 1;  // samples per checkpoint
  std::int64_t snapshot_every = 0;    // samples per snapshot (0 = off)
  bool snapshot_xyz = true, snapshot_vtp = false;  // shear.snapshot_format
  double settle_time_s = 0;
  double max_collision_s = 0;   // τ_max [s]
  double decide_s = 0;          // τ_decide [s]
  int max_size = 5;
  int blocks = 20;
  std::vector<IntervalSpec> intervals;
  double window_start = 0, window_end = 0;
  double mass_kg = 0, diameter_m = 0;
};

Plan make_plan(const scene::Scene& sc, int threads) {
  Plan p;
  p.cfg = dem_config(sc);
  p.cfg.threads = threads;
  p.diameter_m = sc.real("particle.diameter");
  p.mass_kg = sc.real("particle.density") * constants::kPi / 6.0 * std::pow(p.diameter_m, 3);
  p.contact_time_s = hertz_contact_time(0.5 * p.diameter_m, p.mass_kg, p.cfg.youngs_modulus_pa, p.cfg.poisson_ratio,
                                        sc.real("dem.reference_impact_speed"));
  const double dt = p.cfg.dt_s;
  // K dt <= shear.sample_contact_times * t_c (<= t_c/10 by the key's range).
  p.sample_steps = observer_sample_steps("shear.sample_contact_times", sc.real("shear.sample_contact_times"),
                                         p.contact_time_s, dt);
  p.settle_time_s = sc.real("shear.settle_contact_times") * p.contact_time_s;
  p.max_collision_s = sc.real("shear.max_collision_contact_times") * p.contact_time_s;
  p.decide_s = sc.real("shear.decide_contact_times") * p.contact_time_s;
  p.max_size = static_cast<int>(sc.integer("shear.max_size"));
  p.blocks = static_cast<int>(sc.integer("shear.summary_blocks"));
  const double sample_dt = static_cast<double>(p.sample_steps) * dt;
  auto every = [&](double interval_s) {
    return std::max<std::int64_t>(1, std::llround(interval_s / sample_dt));
  };
  p.output_every = every(sc.real("shear.output_interval"));
  p.temperature_every = sc.integer("shear.temperature_sample_every");
  p.checkpoint_every = every(sc.real("shear.checkpoint_interval"));
  const double snap = sc.real("shear.snapshot_interval");
  p.snapshot_every = snap > 0 ? every(snap) : 0;
  const std::string fmt = sc.choice("shear.snapshot_format");
  p.snapshot_xyz = fmt != "vtp";
  p.snapshot_vtp = fmt != "xyz";
  // Protocol intervals over all oscillations.
  const auto osc = sc.integer("shear.oscillations");
  double t = 0;
  int index = 0;
  for (std::int64_t c = 0; c < osc; ++c)
    for (const auto& st : p.cfg.protocol) {
      p.intervals.push_back({index++, st.rate_1_s, t, t + st.duration_s});
      t += st.duration_s;
    }
  p.total_steps = std::llround(t / dt);
  const auto& last = p.intervals.back();
  p.window_start = 0.5 * (last.t_start_s + last.t_end_s);  // second half of the last interval
  p.window_end = last.t_end_s + sample_dt;                 // (the last sample sits at t_end)
  return p;
}

// The bond list of the last force evaluation, as (p, q) with p < q, sorted (every sample).
void take_bonds(const DemSystem& sys, std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds) {
  const auto& b = sys.bonded_pairs();
  bonds.clear();
  for (const auto& [i, j] : b) bonds.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
}

// Positions, velocities and the box state (the samples whose temperatures are measured).
void take_kinematics(const DemSystem& sys, Snapshot& s) {
  const int n = sys.size();
  s.time_s = sys.time();
  s.box_length_m = sys.box_length();
  s.shear_rate_s = sys.shear_rate();
  s.offset_m = sys.offset();
  s.position_m.resize(n);
  s.velocity_m_s.resize(n);
  for (int i = 0; i < n; ++i) {
    s.position_m[i] = sys.position(i);
    s.velocity_m_s[i] = sys.velocity(i);
  }
  if (s.mass_kg.size() != static_cast<std::size_t>(n)) {  // constant through a run: copied once
    s.mass_kg = sys.masses();
    s.radius_m = sys.radii();
  }
}

class ShearRun {
 public:
  ShearRun(scene::Scene sc, const ShearRunOptions& opt, const JsonIn* checkpoint)
      : scene_(std::move(sc)), opt_(opt), plan_(make_plan(scene_, opt.threads)),
        sys_(plan_.cfg, random_particles(plan_.cfg, initial_state(scene_), derive_seed(opt.seed, opt.replicate))),
        tracker_(EventParams{plan_.settle_time_s, plan_.max_collision_s, plan_.decide_s}),
        stats_(plan_.max_size, static_cast<std::size_t>(sys_.size()), std::pow(sys_.box_length(), 3),
               static_cast<double>(plan_.sample_steps) * plan_.cfg.dt_s, plan_.intervals, plan_.window_start,
               plan_.window_end, plan_.blocks) {
    series_.add_column("t_s", "s");
    series_.add_column("shear_rate_1_s", "1/s");
    series_.add_column("theta_m2_s2", "m^2/s^2");
    series_.add_column("T_J", "J");
    series_.add_column("theta_fit_m2_s2", "m^2/s^2");
    series_.add_column("fitted_shear_rate_1_s", "1/s");
    series_.add_column("theta_imposed_m2_s2", "m^2/s^2");
    series_.add_column("drift_x_m_s", "m/s");
    series_.add_column("agglomerates", "-");
    series_.add_column("largest_size", "-");
    for (int i = 1; i <= plan_.max_size; ++i) series_.add_column("n_" + std::to_string(i), "-");
    series_.add_column("particles_above_S", "-");
    series_.add_column("open_episodes", "-");
    for (const char* c : {"agglomerations_cum", "breakages_cum", "rebounds_cum", "restructurings_cum",
                          "collisions_started_cum", "contact_onsets_cum"})
      series_.add_column(c, "-");
    if (checkpoint) restore(*checkpoint);
  }

  ShearRunResult run(ProgressSink* progress) {
    const auto wall0 = Clock::now();
    wall0_ = wall0;
    running_ = true;
    const std::int64_t steps0 = sys_.steps();
    const std::int64_t K = plan_.sample_steps;
    if (sys_.steps() < plan_.total_steps && (run_commits_.empty() || run_commits_.back() != build_commit()))
      run_commits_.push_back(build_commit());  // this build advances the run
    bool stopped = false, interrupted = false;
    if (samples_ == 0) sample();  // t = 0: the initial partition (no statistics yet, see sample())
    while (sys_.steps() + K <= plan_.total_steps) {
      sys_.run(K);
      sample();
      if (stop_requested(opt_.stop)) {  // the whole state is at a sample boundary: checkpoint it
        checkpoint(false);
        stopped = interrupted = true;
        break;
      }
      if (samples_ % plan_.checkpoint_every == 0) {
        checkpoint(false);
        if (opt_.stop_after_steps >= 0 && sys_.steps() >= opt_.stop_after_steps) {
          stopped = true;
          break;
        }
      }
      report_progress(progress, static_cast<double>(sys_.steps()) / static_cast<double>(plan_.total_steps), "shear");
    }
    if (!stopped && sys_.steps() < plan_.total_steps) sys_.run(plan_.total_steps - sys_.steps());  // unsampled tail
    wall_s_ += std::chrono::duration<double>(Clock::now() - wall0).count();
    running_ = false;
    const std::int64_t steps_now = sys_.steps() - steps0;
    const double wall_now = std::chrono::duration<double>(Clock::now() - wall0).count();
    ShearRunResult r;
    r.finished = !stopped;
    r.interrupted = interrupted;
    r.stats = stats_json();
    r.summary = summary_json(steps_now, wall_now);
    if (r.finished) {
      checkpoint(true);
      write_outputs(r);
    }
    return r;
  }

 private:
  void sample() {
    // Every sample: bonds, agglomerates (recomputed only when the bond list changed) and the
    // collision tracker. Temperatures, number densities and the fraction above S every
    // temperature_every-th sample (and for output rows and snapshots): consecutive samples are
    // t_c/10 apart, far below the collision time, so averaging every one of them adds cost, not
    // information (docs/shear-statistics.md).
    Snapshot& s = snap_;
    std::swap(s.bonds, prev_bonds_);
    take_bonds(sys_, s.bonds);
    const double t = sys_.time();
    if (!agg_valid_ || s.bonds != prev_bonds_) find_agglomerates(static_cast<std::size_t>(sys_.size()), s.bonds, agg_, uf_);
    agg_valid_ = true;
    const Agglomerates& agg = agg_;
    tracker_.observe(t, agg, s.bonds);
    // Persistent labels exist for the snapshots only (nothing else reads them): skip their
    // per-sample cost when snapshots are off.
    if (plan_.snapshot_every > 0) labels_.update(agg);
    const bool averaged = samples_ % plan_.temperature_every == 0;
    const bool row_now = samples_ % plan_.output_every == 0;
    const bool snap_now = plan_.snapshot_every > 0 && samples_ % plan_.snapshot_every == 0;
    bool singlet_onset = false;
    for (const auto& o : tracker_.last_onsets()) singlet_onset = singlet_onset || (o.size_i == 1 && o.size_j == 1);
    if (averaged || row_now || snap_now || singlet_onset) take_kinematics(sys_, s);
    if (singlet_onset && samples_ > 0) record_impact_speeds(s);
    Temperatures temps;
    if (averaged || row_now || snap_now) temps = measure_temperatures(s, agg, plan_.max_size);
    // The t = 0 sample only initialises the partition; statistics start with the first K steps.
    if (samples_ > 0) {
      if (averaged)
        stats_.add_sample(t, temps, agg);
      else
        stats_.add_exposure(t);
    }
    for (auto& e : tracker_.take_closed()) {
      stats_.add_episode(e);
      switch (e.outcome) {
        case Outcome::Agglomeration: ++cum_[0]; break;
        case Outcome::Breakage: ++cum_[1]; break;
        case Outcome::Rebound: ++cum_[2]; break;
      }
    }
    for (auto& rr : tracker_.take_restructurings()) {
      stats_.add_restructuring(rr);
      ++cum_[3];
    }
    if (row_now) {
      std::vector<double> row = {s.time_s, s.shear_rate_s, temps.theta_particle_m2_s2, temps.T_particle_J,
                                 temps.theta_fit_m2_s2, temps.fitted_shear_rate_s,
                                 temps.theta_imposed_m2_s2, temps.drift_x_m_s,
                                 static_cast<double>(agg.count())};
      std::size_t largest = 0;
      for (const auto& m : agg.members) largest = std::max(largest, m.size());
      row.push_back(static_cast<double>(largest));
      for (auto c : temps.count_by_size) row.push_back(static_cast<double>(c));
      row.push_back(static_cast<double>(temps.particles_above_S));
      row.push_back(static_cast<double>(tracker_.open_episodes()));
      for (auto c : cum_) row.push_back(static_cast<double>(c));
      row.push_back(static_cast<double>(tracker_.counts().collisions_started));
      row.push_back(static_cast<double>(sys_.contact_onsets()));
      series_.add_row(row);
    }
    if (snap_now) {
      std::vector<std::uint64_t> pl(s.size());
      std::vector<std::uint32_t> sz(s.size());
      for (std::size_t c = 0; c < agg.count(); ++c)
        for (auto p : agg.members[c]) {
          pl[p] = labels_.labels()[c];
          sz[p] = static_cast<std::uint32_t>(agg.members[c].size());
        }
      char name[64];
      if (plan_.snapshot_xyz) {
        std::snprintf(name, sizeof name, "snap_%08lld.xyz", static_cast<long long>(samples_));
        write_extended_xyz(opt_.out_dir / "snapshots" / name, s, pl, sz);
      }
      if (plan_.snapshot_vtp) {
        std::snprintf(name, sizeof name, "snap_%08lld.vtp", static_cast<long long>(samples_));
        write_file_atomic(opt_.out_dir / "snapshots" / name, vtk_polydata(s, pl, sz));
        write_collection();
      }
    }
    ++samples_;
  }

  // Normal approach speed of each singlet-singlet collision at its first sample: v_n = -(v_p - v_q'
  // ) . n, q' the minimum image of q (its velocity gains shift_y γ̇ L in x), n = (r_p - r_q')/|..|.
  void record_impact_speeds(const Snapshot& s) {
    for (const auto& o : tracker_.last_onsets()) {
      if (o.size_i != 1 || o.size_j != 1) continue;
      int shift = 0;
      const auto d = minimum_image(s.position_m[o.p], s.position_m[o.q], s.box_length_m, s.offset_m, shift);
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const auto& vp = s.velocity_m_s[o.p];
      const auto& vq = s.velocity_m_s[o.q];
      const double rv[3] = {vp[0] - vq[0] - shift * s.shear_rate_s * s.box_length_m, vp[1] - vq[1], vp[2] - vq[2]};
      stats_.add_impact_speed_11(s.time_s, -(rv[0] * d[0] + rv[1] * d[1] + rv[2] * d[2]) / r);
    }
  }

  // snapshots/snapshots.pvd: every snap_*.vtp in the folder (a resumed run's earlier ones too),
  // in order, at time = sample index x sample interval.
  void write_collection() const {
    std::vector<std::pair<long long, std::string>> files;
    for (const auto& e : std::filesystem::directory_iterator(opt_.out_dir / "snapshots")) {
      const std::string f = e.path().filename().string();
      const std::string digits = f.size() == 17 ? f.substr(5, 8) : std::string();
      if (f.rfind("snap_", 0) == 0 && f.size() == 17 && f.substr(13) == ".vtp" &&
          std::all_of(digits.begin(), digits.end(), [](unsigned char ch) { return std::isdigit(ch) != 0; }))
        files.emplace_back(std::stoll(digits), f);  // (other files in the folder are not ours)
    }
    std::sort(files.begin(), files.end());
    std::vector<CollectionEntry> entries;
    const double sample_dt = static_cast<double>(plan_.sample_steps) * plan_.cfg.dt_s;
    for (const auto& [k, f] : files) entries.push_back({f, static_cast<double>(k) * sample_dt});
    write_file_atomic(opt_.out_dir / "snapshots" / "snapshots.pvd", paraview_collection(entries));
  }

  Json stats_json() const {
    Json j;
    j["format"] = "cohbench-shear-stats/1";
    j["commit"] = build_commit();   // the build that wrote this file
    j["run_commits"] = run_commits_;  // the builds that advanced the run (a resumed run: several)
    j["date"] = utc_timestamp();
    j["seed"] = opt_.seed;
    j["replicate"] = opt_.replicate;
    j["scene"] = scene_json(scene_);
    const double L = sys_.box_length();
    j["particles"] = sys_.size();
    j["box_length_m"] = L;
    j["box_volume_m3"] = L * L * L;
    j["particle_mass_kg"] = plan_.mass_kg;
    j["particle_diameter_m"] = plan_.diameter_m;
    j["sizes"] = plan_.max_size;
    j["dt_s"] = plan_.cfg.dt_s;
    j["steps"] = sys_.steps();
    j["sample_interval_s"] = static_cast<double>(plan_.sample_steps) * plan_.cfg.dt_s;
    j["temperature_sample_every"] = plan_.temperature_every;
    j["intervals"] = stats_.intervals_json();
    j["daughters"] = stats_.daughters_json();
    j["restructuring_breakages"] = stats_.restructuring_breakages();
    j["fraction_particles_above_S"] = stats_.fraction_particles_above_S();
    // Additions to the format (docs/shear-statistics.md).
    j["cohesion"] = plan_.cfg.cohesion;
    j["temperature_frame"] = "measured_profile";   // docs/conventions.md "Granular temperature"
    j["collision_definition"] = "every-onset";     // docs/theory-events.md
    j["bond_distance_m"] = sys_.bond_distance();
    j["contact_time_s"] = plan_.contact_time_s;
    j["settle_time_s"] = plan_.settle_time_s;
    j["max_collision_time_s"] = tracker_.params().max_duration_s;
    j["decide_time_s"] = tracker_.params().decide_time_s;
    j["open_episodes_at_end"] = tracker_.open_episodes();
    j["collisions_total"] = stats_.collisions_total();
    j["contact_onsets"] = sys_.contact_onsets();
    j["collision_accounting"] = collision_accounting();
    return j;
  }

  // Every collision onset between distinct bodies in exactly one class (docs/theory-events.md,
  // "Accounting"): in the table (sizes <= S), above S, or pending at the end of the run.
  Json collision_accounting() const {
    const auto& c = tracker_.counts();
    const std::uint64_t in_table = stats_.collisions_total(), above = stats_.collisions_above_S_total();
    const std::uint64_t pending = tracker_.open_episodes();
    const double started = static_cast<double>(c.collisions_started);
    auto frac = [&](std::uint64_t k) { return started > 0 ? static_cast<double>(k) / started : 0.0; };
    Json j;
    j["contact_onsets"] = sys_.contact_onsets();  // the engine's raw count (overlap onsets, all pairs)
    j["bond_onsets_between_bodies"] = c.bond_onsets_between_bodies;
    j["bond_onsets_within_bodies"] = c.bond_onsets_within_bodies;
    j["collisions_started"] = c.collisions_started;
    j["collisions_in_table"] = in_table;
    j["collisions_above_S"] = above;
    j["collisions_pending_at_end"] = pending;
    j["fraction_in_table"] = frac(in_table);
    j["fraction_above_S"] = frac(above);
    j["fraction_pending_at_end"] = frac(pending);
    j["counted_fraction"] = frac(in_table + above);  // every decided collision has one outcome
    j["balanced"] = in_table + above + pending == c.collisions_started && c.collisions_decided == in_table + above;
    j["decided_settled"] = c.decided_settled;
    j["decided_next_collision"] = c.decided_next_collision;
    j["decided_max_duration"] = c.decided_max_duration;
    j["fraction_decided_next_collision"] = frac(c.decided_next_collision);
    j["multibody_collisions"] = c.multibody_collisions;
    j["overlapped_collisions"] = c.overlapped_collisions;
    j["fraction_overlapped"] = frac(c.overlapped_collisions);
    j["restructurings"] = c.restructurings;
    // Onsets seen at the samples (bonds) against the engine's count of overlap onsets: equal for a
    // non-cohesive run (bond = contact) unless a contact ended and restarted within one sample.
    const double raw = static_cast<double>(sys_.contact_onsets());
    j["collisions_per_contact_onset"] = raw > 0 ? started / raw : 0.0;
    return j;
  }

  Json summary_json(std::int64_t steps_now, double wall_now) const {
    const auto th = stats_.theta_window();
    const auto T = stats_.T_window();
    auto num = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
    Json j;
    j["granular_temperature_m2_s2"] = Json{{"mean", num(th.mean)}, {"stderr", num(th.stderr_)},
                                           {"samples", th.samples}, {"blocks", th.blocks}};
    j["granular_temperature_J"] = Json{{"mean", num(T.mean)}, {"stderr", num(T.stderr_)}};
    const auto thi = stats_.theta_imposed_window();
    j["granular_temperature_imposed_m2_s2"] = Json{{"mean", num(thi.mean)}, {"stderr", num(thi.stderr_)}};
    j["temperature_frame"] = "measured_profile";
    j["window_s"] = {plan_.window_start, std::min(plan_.window_end, plan_.intervals.back().t_end_s)};
    j["particle_steps_per_second"] =
        wall_now > 0 ? static_cast<double>(steps_now) * sys_.size() / wall_now : 0.0;
    j["particles"] = sys_.size();
    j["steps"] = sys_.steps();
    j["dt_s"] = plan_.cfg.dt_s;
    j["simulated_time_s"] = sys_.time();
    j["sample_interval_s"] = static_cast<double>(plan_.sample_steps) * plan_.cfg.dt_s;
    j["contact_time_s"] = plan_.contact_time_s;
    j["settle_time_s"] = plan_.settle_time_s;
    j["collisions"] = stats_.collisions_total();
    const Json acc = collision_accounting();
    j["collisions_started"] = acc.at("collisions_started");
    j["counted_fraction"] = acc.at("counted_fraction");
    j["collision_accounting"] = acc;
    j["restructuring_breakages"] = stats_.restructuring_breakages();
    j["contact_onsets"] = sys_.contact_onsets();
    const auto& c = sys_.cost();
    j["cost_split_s"] = Json{{"neighbours", c.neighbours_s}, {"forces", c.forces_s}, {"integration", c.integration_s},
                             {"list_builds", c.list_builds}};
    j["wall_s_this_process"] = wall_now;
    j["wall_s_total"] = wall_s_;
    j["resumed"] = resumed_;
    j["out"] = opt_.out_dir.string();
    return j;
  }

  void checkpoint(bool finished) {
    Json j;
    j["format"] = kCheckpointFormat;
    j["finished"] = finished;
    j["scene_name"] = scene_.name();
    j["scene_toml"] = scene_.to_toml();
    j["seed"] = opt_.seed;
    j["replicate"] = opt_.replicate;
    j["samples"] = samples_;
    j["cumulative"] = cum_;
    // the wall time of every process so far, this one's up to now (a killed run keeps it)
    j["wall_s"] = running_ ? wall_s_ + std::chrono::duration<double>(Clock::now() - wall0_).count() : wall_s_;
    j["run_commits"] = run_commits_;
    j["dem"] = dem_state_to_json(sys_.state());
    j["events"] = tracker_.state();
    j["labels"] = Json{{"particle_labels", labels_.particle_labels()}, {"next", labels_.next_label()}};
    j["statistics"] = stats_.state();
    Json rows = Json::array();
    for (const auto& r : series_.rows) rows.push_back(r);
    j["series_rows"] = rows;
    write_checkpoint(opt_.out_dir, j);
    series_.write(opt_.out_dir / "timeseries.csv");  // the series so far, also for a killed run
  }

  void restore(const JsonIn& j) {
    resumed_ = true;
    samples_ = j.at("samples").get<std::int64_t>();
    const auto cum = j.at("cumulative").get<std::vector<std::uint64_t>>();
    if (cum.size() != cum_.size()) throw InvalidParameter("checkpoint: cumulative counters malformed");
    std::copy(cum.begin(), cum.end(), cum_.begin());
    wall_s_ = j.at("wall_s").get<double>();
    // Checkpoints written before run_commits existed carry none (or, rewritten by a build that
    // resumed them when finished, an empty list): the builds that advanced the run so far are then
    // unknown, which the list says instead of dropping them.
    if (j.contains("run_commits")) run_commits_ = j.at("run_commits").get<std::vector<std::string>>();
    if (run_commits_.empty()) run_commits_.push_back(kUnrecordedCommit);
    sys_.set_state(dem_state_from_json(j.at("dem")));
    tracker_.restore(j.at("events"));
    labels_.restore(j.at("labels").at("particle_labels").get<std::vector<std::uint64_t>>(),
                    j.at("labels").at("next").get<std::uint64_t>());
    stats_.restore(j.at("statistics"));
    series_.rows.clear();
    for (const auto& r : j.at("series_rows")) series_.rows.push_back(r.get<std::vector<std::string>>());
  }

  void write_outputs(const ShearRunResult& r) {
    write_file_atomic(opt_.out_dir / "stats.json", r.stats.dump(2) + "\n");
    write_file_atomic(opt_.out_dir / "summary.json", r.summary.dump(2) + "\n");
    Table t = series_;
    t.stamp_provenance("cohbench shear --out " + opt_.out_dir.string() + " --seed " + std::to_string(opt_.seed) +
                       " --replicate " + std::to_string(opt_.replicate));
    t.write(opt_.out_dir / "timeseries.csv");
  }

  scene::Scene scene_;
  ShearRunOptions opt_;
  Plan plan_;
  DemSystem sys_;
  EventTracker tracker_;
  PersistentLabels labels_;
  ShearStatistics stats_;
  Table series_;
  std::int64_t samples_ = 0;
  std::vector<std::string> run_commits_;  // builds that advanced the run, in order
  Snapshot snap_;      // per-sample scratch (contents valid only inside sample())
  std::vector<std::pair<std::uint32_t, std::uint32_t>> prev_bonds_;  // the previous sample's bonds
  bool agg_valid_ = false;  // agg_ holds the partition of prev_bonds_ (false after a restore)
  Agglomerates agg_;
  UnionFind uf_;
  std::array<std::uint64_t, 4> cum_{};  // agglomerations, breakages, rebounds, restructurings
  double wall_s_ = 0;  ///< wall time of the processes before this run() (and of it, once it ended)
  Clock::time_point wall0_{};
  bool running_ = false;
  bool resumed_ = false;
};

}  // namespace

ShearRunResult run_shear(const scene::Scene& scene, const ShearRunOptions& opt, ProgressSink* progress) {
  require(!opt.out_dir.empty(), "--out", "(empty)", "a run directory is required");
  require_in_range("--replicate", opt.replicate, Range::at_least(0));
  ShearRun run(scene, opt, nullptr);  // the plan's checks throw before the directory exists
  std::filesystem::create_directories(opt.out_dir);
  return run.run(progress);
}

ShearRunResult resume_shear(const std::filesystem::path& dir, const ShearRunOptions& opt, ProgressSink* progress) {
  const Json doc = read_checkpoint(dir);
  const JsonIn cp(doc, (dir / kCheckpointFile).string());
  // A finished run is returned as written: nothing is rerun and nothing is rewritten, so its
  // stats.json keeps the commit and run_commits of the builds that made it.
  if (cp.value("finished", false) && std::filesystem::exists(dir / "stats.json") &&
      std::filesystem::exists(dir / "summary.json")) {
    ShearRunResult r;
    r.finished = true;
    r.stats = parse_json_file(dir / "stats.json");
    r.summary = parse_json_file(dir / "summary.json");
    r.summary["already_finished"] = true;  // (the returned summary only; the file is untouched)
    return r;
  }
  scene::Scene sc = scene::Scene::embedded(cp.at("scene_name").get<std::string>());
  sc.apply_toml(cp.at("scene_toml").get<std::string>(), (dir / kCheckpointFile).string());
  sc.validate();
  ShearRunOptions o = opt;
  o.out_dir = dir;
  o.seed = cp.at("seed").get<std::uint64_t>();
  o.replicate = cp.at("replicate").get<int>();
  ShearRun run(sc, o, &cp);
  return run.run(progress);
}

}  // namespace cohbench::dem
