// cohbench coupling — the `riser-dem` driver: a RiserDem run with its time series, summary,
// checkpoints (bit-exact resume) and optional snapshots. Outputs (all written atomically) in DIR:
//   timeseries.csv  one row per riser.output_interval: t, phi_i, J_i, theta_i, slip_i, ...
//   stats.json      cohbench-riser-dem-stats/1: the summary plus the spec and cost split
//   summary.json    what --json prints (keys listed in docs/theory-riser-dem.md)
//   checkpoint.json every riser.checkpoint_interval and at the end
//   (riser.collision_tracking: summary key "collisions", riser_collisions.h)
//   snapshots/      particles_NNNNNN.vtk and gas_NNNNNN.vtk (legacy VTK) when asked, indexed with
//                   their simulated times by particles.vtk.series and gas.vtk.series (ParaView)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/table.h"
#include "core/validate.h"
#include "coupling/riser_dem.h"
#include "core/json_read.h"
#include "dem/checkpoint.h"

namespace cohbench::coupling {

namespace {
using Clock = std::chrono::steady_clock;

struct Series {
  std::vector<RiserSample> rows;
};

// JSON has no infinity: a limit that does not apply is stored as the string "inf" (and NaN as
// null), so that a resumed run's rows are those of the uninterrupted one.
Json extended_number(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

Json sample_json(const RiserSample& s) {
  Json j;
  j["t"] = s.t_s;
  j["phi"] = s.phi, j["flux"] = s.flux, j["theta"] = s.theta, j["slip"] = s.slip, j["u"] = s.u;
  j["phi_above"] = s.phi_above, j["flux_total"] = s.flux_total, j["u_gas"] = s.u_gas;
  j["flux_above"] = s.flux_above, j["flux_all"] = s.flux_all;
  j["dispersion"] = s.dispersion_index, j["axial_rms"] = s.axial_rms_over_poisson;
  j["theta_global"] = s.theta_global, j["theta_local"] = s.theta_local;
  j["theta_axes"] = s.theta_axes;
  j["momentum_balance"] = s.momentum_balance, j["momentum_total_y"] = s.momentum_total_y;
  j["gas_mass_error"] = s.gas_mass_error;
  j["ke_s"] = s.kinetic_energy_solids, j["ke_g"] = s.kinetic_energy_gas, j["drag_power"] = s.drag_power;
  j["k"] = s.dem_steps_per_gas_step;
  j["gas_dt"] = extended_number(s.gas_dt_s), j["gas_dt_adv"] = extended_number(s.gas_dt_advective_s);
  j["gas_dt_visc"] = extended_number(s.gas_dt_viscous_s), j["gas_dt_cd"] = extended_number(s.gas_dt_central_s);
  j["gas_drag_rate"] = extended_number(s.gas_drag_rate_max_1_s);
  return j;
}
RiserSample sample_from_json(const JsonIn& j) {
  RiserSample s;
  s.t_s = j.at("t").get<double>();
  s.phi = j.at("phi").get<std::vector<double>>();
  s.flux = j.at("flux").get<std::vector<double>>();
  s.theta = j.at("theta").get<std::vector<double>>();
  s.slip = j.at("slip").get<std::vector<double>>();
  s.u = j.at("u").get<std::vector<double>>();
  s.phi_above = j.at("phi_above").get<double>();
  s.flux_total = j.at("flux_total").get<double>();
  s.u_gas = j.at("u_gas").get<double>();
  // added after the first riser checkpoints: NaN when an older checkpoint lacks them
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto num = [&](const char* key) { return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : nan; };
  s.flux_above = num("flux_above");
  s.flux_all = num("flux_all");
  s.dispersion_index = num("dispersion");
  s.axial_rms_over_poisson = num("axial_rms");
  s.theta_global = num("theta_global");
  s.theta_local = num("theta_local");
  s.theta_axes = j.at("theta_axes").get<std::array<double, 3>>();
  s.momentum_balance = j.at("momentum_balance").get<double>();
  s.momentum_total_y = j.at("momentum_total_y").get<double>();
  s.gas_mass_error = j.at("gas_mass_error").get<double>();
  s.kinetic_energy_solids = j.at("ke_s").get<double>();
  s.kinetic_energy_gas = j.at("ke_g").get<double>();
  s.drag_power = j.at("drag_power").get<double>();
  s.dem_steps_per_gas_step = j.at("k").get<int>();
  // extended_number's encoding; absent in older checkpoints: NaN
  auto ext = [&](const char* key) {
    if (j.contains(key) && j.at(key).is_string()) {
      const auto v = j.at(key).get<std::string>();
      if (v == "inf" || v == "-inf") return v == "inf" ? std::numeric_limits<double>::infinity()
                                                       : -std::numeric_limits<double>::infinity();
    }
    return num(key);
  };
  s.gas_dt_s = ext("gas_dt");
  s.gas_dt_advective_s = ext("gas_dt_adv");
  s.gas_dt_viscous_s = ext("gas_dt_visc");
  s.gas_dt_central_s = ext("gas_dt_cd");
  s.gas_drag_rate_max_1_s = ext("gas_drag_rate");
  return s;
}

std::string fmt(double v) {
  std::ostringstream o;
  o << std::setprecision(10) << v;
  return o.str();
}

std::string timeseries_csv(const std::vector<RiserSample>& rows, int S, const std::string& generator) {
  std::ostringstream o;
  o << "# cohbench riser-dem time series (docs/theory-riser-dem.md). Velocities in the reported frame\n"
    << "# (mean gas velocity = riser.target_gas_velocity) except u_gas_computed_m_s; theta per unit mass.\n"
    << "# generator: " << generator << "\n# commit: " << build_commit() << "\n# date: " << utc_timestamp() << "\n";
  o << "t_s";
  for (int i = 1; i <= S; ++i) o << ",phi_" << i;
  o << ",phi_above_S";
  for (int i = 1; i <= S; ++i) o << ",J_" << i << "_kg_m2_s";
  o << ",J_total_kg_m2_s";
  for (int i = 1; i <= S; ++i) o << ",theta_" << i << "_m2_s2";
  for (int i = 1; i <= S; ++i) o << ",slip_" << i << "_m_s";
  o << ",u_gas_computed_m_s,theta_x_m2_s2,theta_y_m2_s2,theta_z_m2_s2,momentum_total_y_kg_m_s,momentum_balance,"
       "gas_mass_error,ke_solids_J,ke_gas_J,drag_power_W,dem_steps_per_gas_step,J_above_S_kg_m2_s,J_all_kg_m2_s,"
       "dispersion_index,axial_rms_over_poisson,theta_global_m2_s2,theta_local_m2_s2,gas_dt_s,gas_dt_advective_s,"
       "gas_dt_viscous_s,gas_dt_central_advection_s,gas_drag_rate_max_1_s\n";
  for (const auto& r : rows) {
    o << fmt(r.t_s);
    for (double v : r.phi) o << ',' << fmt(v);
    o << ',' << fmt(r.phi_above);
    for (double v : r.flux) o << ',' << fmt(v);
    o << ',' << fmt(r.flux_total);
    for (double v : r.theta) o << ',' << fmt(v);
    for (double v : r.slip) o << ',' << fmt(v);
    o << ',' << fmt(r.u_gas);
    for (double v : r.theta_axes) o << ',' << fmt(v);
    o << ',' << fmt(r.momentum_total_y) << ',' << fmt(r.momentum_balance) << ',' << fmt(r.gas_mass_error) << ','
      << fmt(r.kinetic_energy_solids) << ',' << fmt(r.kinetic_energy_gas) << ',' << fmt(r.drag_power) << ','
      << r.dem_steps_per_gas_step << ',' << fmt(r.flux_above) << ',' << fmt(r.flux_all)
      << ',' << fmt(r.dispersion_index) << ',' << fmt(r.axial_rms_over_poisson) << ',' << fmt(r.theta_global) << ','
      << fmt(r.theta_local) << ',' << fmt(r.gas_dt_s) << ',' << fmt(r.gas_dt_advective_s) << ','
      << fmt(r.gas_dt_viscous_s) << ',' << fmt(r.gas_dt_central_s) << ',' << fmt(r.gas_drag_rate_max_1_s) << "\n";
  }
  return o.str();
}

/// Mean and standard error from B block averages of the values (time-ordered).
std::pair<double, double> block_mean(const std::vector<double>& v, int blocks) {
  if (v.empty()) return {0.0, 0.0};
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  const int b = std::min<int>(blocks, static_cast<int>(v.size()));
  if (b < 2) return {mean, 0.0};
  std::vector<double> bm(static_cast<std::size_t>(b), 0.0);
  std::vector<int> bc(static_cast<std::size_t>(b), 0);
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::size_t q = k * static_cast<std::size_t>(b) / v.size();
    bm[q] += v[k];
    ++bc[q];
  }
  double var = 0.0;
  for (int q = 0; q < b; ++q) {
    bm[static_cast<std::size_t>(q)] /= bc[static_cast<std::size_t>(q)];
    var += (bm[static_cast<std::size_t>(q)] - mean) * (bm[static_cast<std::size_t>(q)] - mean);
  }
  var /= (b - 1);
  return {mean, std::sqrt(var / b)};
}

std::string vtk_particles(const dem::DemSystem& sys) {
  std::ostringstream o;
  o << std::setprecision(9);
  o << "# vtk DataFile Version 3.0\ncohbench riser-dem particles t = " << sys.time()
    << " s\nASCII\nDATASET POLYDATA\nPOINTS " << sys.size() << " double\n";
  for (int i = 0; i < sys.size(); ++i) o << sys.x()[i] << ' ' << sys.y()[i] << ' ' << sys.z()[i] << '\n';
  o << "POINT_DATA " << sys.size() << "\nSCALARS radius_m double 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < sys.size(); ++i) o << sys.radii()[i] << '\n';
  o << "VECTORS velocity_m_s double\n";
  for (int i = 0; i < sys.size(); ++i) o << sys.vx()[i] << ' ' << sys.vy()[i] << ' ' << sys.vz()[i] << '\n';
  return o.str();
}

std::string vtk_gas(const gas::GasSolver& g) {
  const auto& grid = g.grid();
  std::ostringstream o;
  o << std::setprecision(9);
  o << "# vtk DataFile Version 3.0\ncohbench riser-dem gas t = " << g.time() << " s (cell centres)\nASCII\n"
    << "DATASET STRUCTURED_POINTS\nDIMENSIONS " << grid.n(0) << ' ' << grid.n(1) << ' ' << grid.n(2) << "\nORIGIN "
    << 0.5 * grid.h(0) << ' ' << 0.5 * grid.h(1) << ' ' << 0.5 * grid.h(2) << "\nSPACING " << grid.h(0) << ' ' << grid.h(1)
    << ' ' << grid.h(2) << "\nPOINT_DATA " << grid.size() << "\nSCALARS eps_g double 1\nLOOKUP_TABLE default\n";
  for (std::size_t c = 0; c < grid.size(); ++c) o << g.eps()[c] << '\n';  // index i + nx (j + ny k): VTK order
  o << "SCALARS pressure_periodic_pa double 1\nLOOKUP_TABLE default\n";
  for (std::size_t c = 0; c < grid.size(); ++c) o << g.pressure()[c] << '\n';
  o << "VECTORS velocity_m_s double\n";
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const auto v = g.cell_velocity(c);
    o << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
  }
  return o.str();
}

class RiserRun {
 public:
  RiserRun(scene::Scene sc, const RiserDemOptions& opt, const JsonIn* checkpoint)
      : scene_(std::move(sc)), opt_(opt), spec_(riser_dem_spec(scene_, opt.particles_override)) {
    spec_.dem.threads = opt.threads;
    const std::uint64_t seed = derive_seed(opt.seed, static_cast<std::uint64_t>(opt.replicate));
    dem::InitialState init;
    init.particles = spec_.particles;
    init.diameter_m = spec_.diameter_m;
    init.density_kg_m3 = spec_.density_kg_m3;
    init.random_velocity_m_s = 0.0;  // particles at rest (Sec. 2.2.1)
    auto particles = dem::random_particles(spec_.dem, init, seed);
    riser_ = std::make_unique<RiserDem>(spec_, std::move(particles));
    if (spec_.collision_tracking) {
      collisions_ = std::make_unique<RiserCollisions>(spec_.collisions, static_cast<std::size_t>(spec_.particles));
      RiserCollisions* c = collisions_.get();
      riser_->set_step_observer([c](const dem::DemSystem& sys) { c->observe(sys); }, spec_.collisions.sample_steps);
    }
    if (checkpoint != nullptr) {
      riser_->restore(checkpoint->at("riser"));
      for (const auto& r : checkpoint->at("rows")) series_.rows.push_back(sample_from_json(r));
      next_output_ = checkpoint->at("next_output").get<double>();
      next_checkpoint_ = checkpoint->at("next_checkpoint").get<double>();
      next_snapshot_ = checkpoint->at("next_snapshot").get<double>();
      snapshot_index_ = checkpoint->at("snapshot_index").get<int>();
      if (checkpoint->contains("snapshot_times"))
        snapshot_times_ = checkpoint->at("snapshot_times").get<std::vector<double>>();
      else  // checkpoints before the .series files: the times are in the snapshots' headers
        snapshot_times_ = snapshot_times_from_headers();
      run_commits_ = checkpoint->at("run_commits").get<std::vector<std::string>>();
      wall_before_ = checkpoint->at("wall_s").get<double>();
      // the cost split of the run so far (absent in checkpoints before it was kept: then the
      // summary's cost_s covers the segments since the first resume that saved it)
      if (checkpoint->contains("cost_s")) cost_before_ = checkpoint->at("cost_s").get<std::array<double, 6>>();
      opt_.snapshot_interval_s = checkpoint->at("snapshot_interval").get<double>();
      if (collisions_) collisions_->restore(checkpoint->at("collisions"));
    } else {
      series_.rows.push_back(riser_->sample());
      if (collisions_) collisions_->observe(riser_->system());  // step 0: the initial partition
      next_output_ = spec_.output_interval_s;
      next_checkpoint_ = spec_.checkpoint_interval_s;
      next_snapshot_ = 0.0;
    }
  }

  RiserDemResult run(ProgressSink* progress) {
    const auto t0 = Clock::now();
    std::filesystem::create_directories(opt_.out_dir);
    if (riser_->time() < spec_.duration_s && (run_commits_.empty() || run_commits_.back() != build_commit()))
      run_commits_.push_back(build_commit());
    if (opt_.snapshot_interval_s > 0 && next_snapshot_ <= riser_->time()) write_snapshot();
    const double tiny = 1e-12 * spec_.duration_s;
    while (riser_->time() < spec_.duration_s - tiny) {
      riser_->advance();
      const double t = riser_->time();
      if (t >= next_output_ - tiny) {
        series_.rows.push_back(riser_->sample());
        while (next_output_ <= t + tiny) next_output_ += spec_.output_interval_s;
      }
      if (opt_.snapshot_interval_s > 0 && t >= next_snapshot_ - tiny) write_snapshot();
      if (t >= next_checkpoint_ - tiny) {
        while (next_checkpoint_ <= t + tiny) next_checkpoint_ += spec_.checkpoint_interval_s;
        wall_ = wall_before_ + std::chrono::duration<double>(Clock::now() - t0).count();
        checkpoint(false);
        write_series();
        if (opt_.stop_after_s >= 0 && t >= opt_.stop_after_s) {
          RiserDemResult r;
          r.finished = false;
          return r;
        }
      }
      if (stop_requested(opt_.stop)) {  // the step is done: checkpoint it and return unfinished
        wall_ = wall_before_ + std::chrono::duration<double>(Clock::now() - t0).count();
        checkpoint(false);
        write_series();
        RiserDemResult r;
        r.finished = false;
        r.interrupted = true;
        return r;
      }
      if (progress != nullptr) report_progress(progress, std::min(1.0, t / spec_.duration_s), "riser-dem");
    }
    wall_ = wall_before_ + std::chrono::duration<double>(Clock::now() - t0).count();
    if (series_.rows.empty() || series_.rows.back().t_s < riser_->time() - tiny) series_.rows.push_back(riser_->sample());
    checkpoint(true);
    write_series();
    RiserDemResult r = results();
    write_file_atomic(opt_.out_dir / "stats.json", r.stats.dump(2) + "\n");
    write_file_atomic(opt_.out_dir / "summary.json", r.summary.dump(2) + "\n");
    return r;
  }

 private:
  void write_snapshot() {
    char name[32];
    std::snprintf(name, sizeof name, "%06d", snapshot_index_);
    write_file_atomic(opt_.out_dir / "snapshots" / (std::string("particles_") + name + ".vtk"), vtk_particles(riser_->system()));
    write_file_atomic(opt_.out_dir / "snapshots" / (std::string("gas_") + name + ".vtk"), vtk_gas(riser_->gas()));
    snapshot_times_.resize(static_cast<std::size_t>(snapshot_index_));
    snapshot_times_.push_back(riser_->time());
    ++snapshot_index_;
    next_snapshot_ += opt_.snapshot_interval_s;
    write_snapshot_series();
  }

  // ParaView's file-series index (ParaView >= 5.5): one JSON list of (file, simulated time [s])
  // per kind, so that the time axis is the run's time, not the file number. A .pvd collection
  // would not do: its reader (vtkXMLCollectionReader) opens VTK XML files only, and the snapshots
  // are legacy VTK (docs/theory-riser-dem.md, "Outputs").
  void write_snapshot_series() const {
    for (const char* kind : {"particles", "gas"}) {
      Json files = Json::array();
      for (std::size_t k = 0; k < snapshot_times_.size(); ++k) {
        char name[48];
        std::snprintf(name, sizeof name, "%s_%06zu.vtk", kind, k);
        files.push_back({{"name", name}, {"time", snapshot_times_[k]}});
      }
      const Json series = {{"file-series-version", "1.0"}, {"files", files}};
      write_file_atomic(opt_.out_dir / "snapshots" / (std::string(kind) + ".vtk.series"), series.dump(1) + "\n");
    }
  }

  // The simulated times of the snapshots already written (indices 0 .. snapshot_index_ - 1), from
  // the second line of each particle file ("cohbench riser-dem particles t = T s").
  std::vector<double> snapshot_times_from_headers() const {
    std::vector<double> t;
    for (int k = 0; k < snapshot_index_; ++k) {
      char name[48];
      std::snprintf(name, sizeof name, "particles_%06d.vtk", k);
      const auto path = opt_.out_dir / "snapshots" / name;
      std::ifstream in(path);
      std::string line1, line2;
      std::getline(in, line1);
      std::getline(in, line2);
      const auto at = line2.find("t = ");
      if (!in || at == std::string::npos)
        throw std::runtime_error("riser-dem --resume: snapshot " + path.string() +
                        " is missing or has no \"t = \" header line; its time is needed for the .vtk.series index");
      t.push_back(std::stod(line2.substr(at + 4)));
    }
    return t;
  }

  std::string generator() const {
    return "cohbench riser-dem --out " + opt_.out_dir.string() + " --seed " + std::to_string(opt_.seed) + " --replicate " +
           std::to_string(opt_.replicate);
  }
  void write_series() const {
    write_file_atomic(opt_.out_dir / "timeseries.csv", timeseries_csv(series_.rows, spec_.sizes, generator()));
  }
  void checkpoint(bool finished) const {
    Json j;
    j["format"] = kRiserCheckpointFormat;
    j["scene_name"] = scene_.name();
    j["scene_toml"] = scene_.to_toml();
    j["seed"] = opt_.seed;
    j["replicate"] = opt_.replicate;
    j["particles_override"] = opt_.particles_override;
    j["finished"] = finished;
    j["next_output"] = next_output_;
    j["next_checkpoint"] = next_checkpoint_;
    j["next_snapshot"] = next_snapshot_;
    j["snapshot_index"] = snapshot_index_;
    j["snapshot_times"] = snapshot_times_;
    j["snapshot_interval"] = opt_.snapshot_interval_s;
    j["run_commits"] = run_commits_;
    j["wall_s"] = wall_;
    j["cost_s"] = cost_total();
    Json rows = Json::array();
    for (const auto& r : series_.rows) rows.push_back(sample_json(r));
    j["rows"] = rows;
    j["riser"] = riser_->state();
    if (collisions_) j["collisions"] = collisions_->state();
    write_file_atomic(opt_.out_dir / dem::kCheckpointFile, j.dump() + "\n");
  }

  RiserDemResult results() const {
    const int S = spec_.sizes;
    const double t_end = riser_->time();
    std::vector<const RiserSample*> win;
    for (const auto& r : series_.rows)
      if (r.t_s >= spec_.averaging_start_s) win.push_back(&r);
    auto stat = [&](auto&& get) {
      std::vector<double> v;
      for (const auto* r : win) v.push_back(get(*r));
      return block_mean(v, spec_.summary_blocks);
    };
    Json s;
    s["eps_s"] = spec_.solids_fraction;
    s["particles"] = spec_.particles;
    s["gas_cells"] = static_cast<std::int64_t>(riser_->gas().grid().size());
    s["grid_cells"] = {spec_.grid.cells[0], spec_.grid.cells[1], spec_.grid.cells[2]};
    s["box_m"] = spec_.box_m;
    s["simulated_time_s"] = t_end;
    s["averaging_window_s"] = {spec_.averaging_start_s, t_end};
    s["averaging_samples"] = win.size();
    Json phi = Json::array(), phi_se = Json::array(), flux = Json::array(), flux_se = Json::array(), slip = Json::array(),
         slip_se = Json::array(), theta = Json::array(), theta_se = Json::array();
    for (int i = 0; i < S; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      auto p = stat([k](const RiserSample& r) { return r.phi[k]; });
      auto f = stat([k](const RiserSample& r) { return r.flux[k]; });
      // slip and theta of a size: averaged over the samples where the size is present
      std::vector<double> sv, tv;
      for (const auto* r : win)
        if (r->phi[k] > 0) sv.push_back(r->slip[k]), tv.push_back(r->theta[k]);
      auto sl = block_mean(sv, spec_.summary_blocks);
      auto th = block_mean(tv, spec_.summary_blocks);
      phi.push_back(p.first), phi_se.push_back(p.second);
      flux.push_back(f.first), flux_se.push_back(f.second);
      if (sv.empty()) {
        slip.push_back(nullptr), slip_se.push_back(nullptr), theta.push_back(nullptr), theta_se.push_back(nullptr);
      } else {
        slip.push_back(sl.first), slip_se.push_back(sl.second), theta.push_back(th.first), theta_se.push_back(th.second);
      }
    }
    s["phi"] = phi;
    s["phi_stderr"] = phi_se;
    auto above = stat([](const RiserSample& r) { return r.phi_above; });
    s["fraction_above_S"] = above.first;
    s["fraction_above_S_stderr"] = above.second;
    s["entrainment_kg_m2_s"] = flux;
    s["entrainment_stderr_kg_m2_s"] = flux_se;
    auto jt = stat([](const RiserSample& r) { return r.flux_total; });
    s["total_entrainment_kg_m2_s"] = jt.first;
    s["total_entrainment_stderr_kg_m2_s"] = jt.second;
    // all particles (above S included): the total Figure 4 compares with the continuum's
    auto ja = stat([](const RiserSample& r) { return r.flux_all; });
    auto jab = stat([](const RiserSample& r) { return r.flux_above; });
    s["total_entrainment_all_kg_m2_s"] = ja.first;
    s["total_entrainment_all_stderr_kg_m2_s"] = ja.second;
    s["entrainment_above_S_kg_m2_s"] = jab.first;
    s["entrainment_above_S_stderr_kg_m2_s"] = jab.second;
    // structure on bins of 4 x 4 x 4 gas cells (RiserSample; docs/theory-figure4.md)
    s["dispersion_index"] = stat([](const RiserSample& r) { return r.dispersion_index; }).first;
    s["axial_rms_over_poisson"] = stat([](const RiserSample& r) { return r.axial_rms_over_poisson; }).first;
    s["theta_global_m2_s2"] = stat([](const RiserSample& r) { return r.theta_global; }).first;
    s["theta_local_m2_s2"] = stat([](const RiserSample& r) { return r.theta_local; }).first;
    s["slip_velocity_m_s"] = slip;
    s["slip_velocity_stderr_m_s"] = slip_se;
    s["theta_m2_s2"] = theta;
    s["theta_stderr_m2_s2"] = theta_se;
    for (int a = 0; a < 3; ++a) {
      auto th = stat([a](const RiserSample& r) { return r.theta_axes[static_cast<std::size_t>(a)]; });
      s[std::string("theta_") + "xyz"[a] + "_m2_s2"] = th.first;
    }
    s["u_gas_m_s"] = spec_.target_gas_velocity_m_s;
    auto ugc = stat([](const RiserSample& r) { return r.u_gas; });
    s["u_gas_computed_frame_m_s"] = ugc.first;
    // steady: the total entrainment of the two halves of the window agree within 2 combined stderr
    bool steady = false;
    std::string crit = "the window holds fewer than 4 samples";
    if (win.size() >= 4) {
      std::vector<double> a, b;
      for (std::size_t k = 0; k < win.size(); ++k) (k < win.size() / 2 ? a : b).push_back(win[k]->flux_total);
      const auto ma = block_mean(a, std::max(2, spec_.summary_blocks / 2));
      const auto mb = block_mean(b, std::max(2, spec_.summary_blocks / 2));
      const double se = std::hypot(ma.second, mb.second);
      steady = std::abs(ma.first - mb.first) <= 2.0 * se;
      crit = "|J_total(first half of the window) - J_total(second half)| <= 2 x combined block stderr: |" +
             format_number(ma.first) + " - " + format_number(mb.first) + "| vs 2 x " + format_number(se);
    }
    s["steady"] = steady;
    s["steady_criterion"] = crit;
    double mb = 0.0, me = 0.0, pmax = 0.0;
    for (const auto& r : series_.rows) {
      mb = std::max(mb, r.momentum_balance);
      me = std::max(me, r.gas_mass_error);
      pmax = std::max(pmax, std::abs(r.momentum_total_y));
    }
    s["momentum_balance_error"] = mb;
    s["momentum_total_y_max_kg_m_s"] = pmax;
    s["gas_mass_error"] = me;
    const double steps = static_cast<double>(riser_->dem_steps());
    s["particle_steps_per_second"] = wall_ > 0 ? steps * spec_.particles / wall_ : 0.0;
    s["wall_s"] = wall_;
    s["isolated_terminal_slip_m_s"] = riser_->isolated_terminal_slip();
    s["homogeneous_slip_m_s"] = riser_->homogeneous_slip(spec_.solids_fraction);  // App. A at eps_s (continuum, singlets)
    const auto md = riser_->mean_drag_y();
    s["mean_drag_per_particle_n"] = md[0];
    s["mean_drag_app_a_at_mean_slip_n"] = md[1];
    s["filter_width_m"] = spec_.filter_width_m;
    s["self_correction"] = spec_.self_correction;
    s["drag_fraction"] = spec_.drag_fraction == DragFraction::Mean ? "mean" : "local";
    s["frozen_particles"] = spec_.frozen;
    s["dem_steps"] = riser_->dem_steps();
    s["pressure_iterations_per_gas_step"] =
        riser_->gas_steps() > 0 ? static_cast<double>(riser_->pressure_iterations()) / riser_->gas_steps() : 0.0;
    s["pressure_iterations_max"] = riser_->max_pressure_iterations();
    s["gas_steps"] = riser_->gas_steps();
    {
      // the gas step over the whole series (docs/theory-riser-dem.md, "The gas step"): its mean,
      // and the largest drag Courant number lambda_max dt_gas of the samples
      double dts = 0.0, lam_dt = 0.0;
      int nd = 0;
      for (const auto& r : series_.rows) {
        if (std::isfinite(r.gas_dt_s)) dts += r.gas_dt_s, ++nd;
        if (std::isfinite(r.gas_dt_s) && std::isfinite(r.gas_drag_rate_max_1_s))
          lam_dt = std::max(lam_dt, r.gas_drag_rate_max_1_s * r.gas_dt_s);
      }
      s["gas_dt_mean_s"] = nd > 0 ? dts / nd : 0.0;
      s["gas_drag_courant_max"] = lam_dt;
      // M coupling intervals of K dt per gas step of M K dt (riser.intervals_per_gas_step)
      s["intervals_per_gas_step"] = spec_.intervals_per_gas_step;
      s["coupling_interval_mean_s"] = nd > 0 ? dts / nd / spec_.intervals_per_gas_step : 0.0;
      s["gas_scheme"] = gas::to_string(spec_.gas.scheme);
    }
    const auto c = cost_total();  // the whole run, over its resumed segments
    s["cost_s"] = {{"pairs", c[0]},
                   {"neighbours", c[1]},
                   {"integration", c[2]},
                   {"external_force_hook", c[3]},
                   {"gas", c[4]},
                   {"coupling_transfer", c[5]}};
    s["collision_tracking"] = spec_.collision_tracking;
    if (collisions_) {
      s["cost_s"]["collision_observer"] = collisions_->seconds();
      s["collisions"] = collisions_->summary();
    }
    s["finished"] = true;
    RiserDemResult r;
    r.summary = s;
    r.stats = s;
    r.stats["format"] = "cohbench-riser-dem-stats/1";
    r.stats["commit"] = build_commit();
    r.stats["run_commits"] = run_commits_;
    r.stats["date"] = utc_timestamp();
    r.stats["scene_toml"] = scene_.to_toml();
    r.stats["seed"] = opt_.seed;
    r.stats["replicate"] = opt_.replicate;
    r.finished = true;
    return r;
  }

  // pairs, neighbours, integration, hook, gas, coupling [s]: the segments before this process
  // (from the checkpoint) plus this one
  std::array<double, 6> cost_total() const {
    const auto& c = riser_->system().cost();
    const std::array<double, 6> now{c.forces_s, c.neighbours_s, c.integration_s, c.external_s, riser_->gas_seconds(),
                                    riser_->coupling_seconds()};
    std::array<double, 6> t{};
    for (std::size_t k = 0; k < 6; ++k) t[k] = cost_before_[k] + now[k];
    return t;
  }

  scene::Scene scene_;
  RiserDemOptions opt_;
  RiserDemSpec spec_;
  std::unique_ptr<RiserDem> riser_;
  std::unique_ptr<RiserCollisions> collisions_;  // riser.collision_tracking
  Series series_;
  double next_output_ = 0, next_checkpoint_ = 0, next_snapshot_ = 0;
  int snapshot_index_ = 0;
  std::vector<double> snapshot_times_;  // [s], one per snapshot written
  std::vector<std::string> run_commits_;
  double wall_before_ = 0, wall_ = 0;
  std::array<double, 6> cost_before_{};
};

}  // namespace

RiserDemResult run_riser_dem(const scene::Scene& s, const RiserDemOptions& opt, ProgressSink* progress) {
  require(!opt.out_dir.empty(), "out_dir", "(empty)", "must name the run directory");
  require_in_range("replicate", opt.replicate, Range::at_least(0));
  require_in_range("snapshot interval", opt.snapshot_interval_s, Range::non_negative(), "s");
  RiserRun run(s, opt, nullptr);
  return run.run(progress);
}

RiserDemResult resume_riser_dem(const std::filesystem::path& dir, const RiserDemOptions& opt, ProgressSink* progress) {
  const auto path = dir / dem::kCheckpointFile;
  if (!std::filesystem::exists(path)) throw InvalidParameter("--resume " + dir.string() + ": no " + path.string());
  const Json doc = parse_json_file(path);
  const JsonIn cp(doc, path.string());
  if (!cp.is_object() || cp.value("format", std::string()) != kRiserCheckpointFormat)
    cp.fail("not a riser-dem checkpoint (format " + (cp.contains("format") ? doc.at("format").dump() : std::string("missing")) +
            ", expected " + kRiserCheckpointFormat + ")");
  if (cp.at("finished").get<bool>() && std::filesystem::exists(dir / "stats.json") &&
      std::filesystem::exists(dir / "summary.json")) {
    RiserDemResult r;
    r.stats = parse_json_file(dir / "stats.json");
    r.summary = parse_json_file(dir / "summary.json");
    r.finished = true;
    return r;
  }
  scene::Scene sc = scene::Scene::embedded(cp.at("scene_name").get<std::string>());
  sc.apply_toml(cp.at("scene_toml").get<std::string>(), path.string());
  sc.validate();
  RiserDemOptions o = opt;
  o.out_dir = dir;
  o.seed = cp.at("seed").get<std::uint64_t>();
  o.replicate = cp.at("replicate").get<int>();
  o.particles_override = cp.at("particles_override").get<int>();
  RiserRun run(sc, o, &cp);
  return run.run(progress);
}

}  // namespace cohbench::coupling
