// cohbench figure4 — the orchestration: the depth's scene, the checks made before any work, the
// DEM runs (one per worker), the continuum beside them, then the points, the explanation study and
// the outputs. See figure4.h.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>

#include "continuum/inputs_table.h"
#include "continuum/riser_solver.h"
#include "core/error.h"
#include "core/json_read.h"
#include "core/validate.h"
#include "coupling/riser_dem.h"
#include "dem/checkpoint.h"
#include "dem/placement.h"
#include "figure4/figure4.h"
#include "figure4/internal.h"
#include "kinetic/success_factors.h"

namespace cohbench::figure4 {

namespace {
using detail::collision_checks;
using detail::compare;
using detail::continuum_point;
using detail::dem_point;
using detail::kNaN;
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

/// The depth's scene with the options' switches (--collisions).
scene::Scene options_scene(const scene::Scene& riser_scene, const Options& opt, const std::vector<std::string>& user_keys) {
  scene::Scene depth = depth_scene(riser_scene, opt.depth, user_keys);
  if (opt.collisions) {
    depth.set("riser.collision_tracking", true, "figure4 --collisions");
    depth.validate();
  }
  return depth;
}

/// The eps_s values of the run (the options' or the sweep's), each checked for both sides.
std::vector<double> checked_eps(const scene::Scene& depth, const Options& opt) {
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
  return eps;
}

/// One DEM run: replicate k at eps in dir, of scene sc.
struct Job {
  double eps;
  int k;
  std::filesystem::path dir;
  scene::Scene sc;
};

/// Every (eps_s, replicate) run, each folder checked (check_existing) before any work starts.
std::vector<Job> planned_jobs(const scene::Scene& depth, const std::vector<double>& eps, const Options& opt) {
  std::vector<Job> jobs;
  for (double e : eps) {
    const scene::Scene sc = run_scene(depth, e);
    for (int k = 0; k < opt.replicates; ++k) {
      Job j{e, k, run_dir(opt, e, k), sc};
      check_existing(j.sc, opt, k, j.dir);
      jobs.push_back(std::move(j));
    }
  }
  return jobs;
}

/// The DEM runs, one per worker, each single-threaded; the first failure is rethrown once all
/// workers have stopped.
void run_dem_jobs(const std::vector<Job>& jobs, const Options& opt, ProgressSink* progress) {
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
}

/// The DEM point of each eps_s beside its continuum point, compared (res.points, continuum parts
/// filled by continuum_run).
void add_dem_points(Result& res, const scene::Scene& depth, const std::vector<double>& eps, const Options& opt,
                    const continuum::RiserParams& params, const continuum::ContinuumInputs& in) {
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
}

/// max |total_entrainment_rel_error| and the phi ratio farthest from 1 in |ln r|.
void find_extremes(Result& res) {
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
}

}  // namespace

const char* to_string(Depth d) {
  switch (d) {
    case Depth::Quick: return "quick";
    case Depth::Default: return "default";
    case Depth::Full: return "full";
  }
  return "?";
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
  const scene::Scene depth = options_scene(riser_scene, opt, user_keys);
  const std::vector<double> eps = checked_eps(depth, opt);
  // Everything that can be refused is checked before the first run: the inputs table, the
  // continuum parameters and every existing run folder.
  const continuum::RiserParams params = continuum::riser_params(riser_scene);
  const std::filesystem::path inputs = opt.inputs.empty() ? default_inputs() : opt.inputs;
  const continuum::ContinuumInputs in = continuum::read_continuum_inputs(inputs, params.sizes);
  const std::vector<Job> jobs = planned_jobs(depth, eps, opt);
  std::filesystem::create_directories(opt.out_dir);

  run_dem_jobs(jobs, opt, progress);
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
  add_dem_points(res, depth, eps, opt, params, in);
  if (opt.explain) detail::explain(res, riser_scene, in, inputs, eps, opt, params.sizes, cont);
  find_extremes(res);
  res.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();

  detail::write_outputs(res, opt, inputs);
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

}  // namespace cohbench::figure4
