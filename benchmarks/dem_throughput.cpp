// Benchmark: DEM engine throughput (particle-steps per second) and cost split (neighbours,
// forces, integration; statistics are the observers' and not in the engine loop) for
//   - the paper's 471-particle non-cohesive scene (eps_s = 0.1, L/d = 13.51, e = 0.97,
//     steady simple shear at 200 1/s, dt = t_c/50 at 1 m/s), and
//   - a ~22,000-particle dilute box (eps_s = 0.02), same particles and shear,
// on 1 and 2 OpenMP threads. Systems start at the Lun et al. (1984) steady temperature and are
// warmed for 2000 steps before timing.
//
// Extra modes for the LAMMPS peer (benchmarks/lammps/run_peer.sh):
//   bench_dem_throughput --write-lammps-data FILE --particles N --eps E [--seed S]
// writes the same initial state as a LAMMPS data file (atom_style sphere, triclinic box);
//   bench_dem_throughput --peer-run STEPS --particles N --eps E [--seed S] [--threads T]
// runs that state in the engine and prints throughput and the steady theta.
//   bench_dem_throughput --write-lammps-riser FILE --eps E [--seed S] [--theta T]
//   bench_dem_throughput --peer-riser STEPS --eps E [--seed S] [--theta T] [--threads T]
// the same for the riser's particles-only box: the Table 3 box
// W x H x W of the riser scene (`unbounded-riser`, its contact law, dt and skin), N from eps_s,
// cohesion off (LAMMPS has no capillary bridge), no gas, no gravity (in the riser the mean
// pressure gradient carries the weight), random velocities of variance T [m^2/s^2] per component
// (default 1e-3, the riser's developed singlet theta), fully periodic, no shear: a cooling
// granular gas, timed over STEPS steps (benchmarks/lammps/run_riser_peer.sh, in.riser).
// Results: benchmarks/results/dem_throughput.md, benchmarks/results/riser_dem.md.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/atomic_file.h"
#include "coupling/riser_dem.h"
#include "dem/gas_runs.h"
#include "scene/scene.h"

using namespace cohbench;

namespace {

dem::GasRunSpec spec_for(int n, double eps) {
  dem::GasRunSpec s;
  s.particles = n;
  s.solids_fraction = eps;
  s.restitution = 0.97;
  s.shear_rate_1_s = 200.0;
  s.theta0_m2_s2 = dem::lun_simple_shear_theta(0.97, eps, s.diameter_m, s.shear_rate_1_s);
  return s;
}

dem::DemSystem make_system(const dem::GasRunSpec& s, int threads, std::uint64_t seed) {
  dem::DemConfig cfg = dem::gas_config(s);
  cfg.threads = threads;
  dem::InitialState init;
  init.particles = s.particles;
  init.diameter_m = s.diameter_m;
  init.density_kg_m3 = s.density_kg_m3;
  init.random_velocity_m_s = std::sqrt(s.theta0_m2_s2);
  return dem::DemSystem(cfg, dem::random_particles(cfg, init, seed));
}

void run_bench(benchmark::State& state, int n, double eps) {
  const int threads = static_cast<int>(state.range(0));
  auto sys = make_system(spec_for(n, eps), threads, 1);
  sys.run(2000);
  sys.reset_timers();
  std::int64_t steps = 0;
  for (auto _ : state) {
    sys.run(200);
    steps += 200;
  }
  const auto& c = sys.cost();
  const double total = c.neighbours_s + c.forces_s + c.integration_s;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps) * n, benchmark::Counter::kIsRate);
  state.counters["frac_neighbours"] = c.neighbours_s / total;
  state.counters["frac_forces"] = c.forces_s / total;
  state.counters["frac_integration"] = c.integration_s / total;
  state.counters["list_builds_per_1000_steps"] = 1000.0 * static_cast<double>(c.list_builds) / static_cast<double>(steps);
  state.counters["theta_m2_s2"] = 2.0 * sys.peculiar_kinetic_energy() / (3.0 * n * sys.masses()[0]);
}

void BM_Dem471(benchmark::State& state) { run_bench(state, 471, 0.1); }
void BM_Dem22k(benchmark::State& state) { run_bench(state, 22000, 0.02); }
BENCHMARK(BM_Dem471)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_Dem22k)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

/// LAMMPS data file of the benchmark's initial state (atom_style sphere: id type diameter density x y z).
int write_lammps_data(const std::string& path, int n, double eps, std::uint64_t seed) {
  const auto s = spec_for(n, eps);
  auto sys = make_system(s, 1, seed);
  const double l = sys.box_length();
  std::ostringstream o;
  o.precision(17);
  o << "cohbench DEM benchmark initial state (N = " << n << ", eps_s = " << eps << ", seed " << seed << ")\n\n";
  o << n << " atoms\n1 atom types\n\n";
  o << "0 " << l << " xlo xhi\n0 " << l << " ylo yhi\n0 " << l << " zlo zhi\n0 0 0 xy xz yz\n\n";
  o << "Atoms # sphere\n\n";
  for (int i = 0; i < n; ++i)
    o << i + 1 << " 1 " << 2.0 * sys.radii()[i] << ' ' << s.density_kg_m3 << ' ' << sys.x()[i] << ' ' << sys.y()[i]
      << ' ' << sys.z()[i] << '\n';
  o << "\nVelocities\n\n";
  // LAMMPS' fix deform remap v uses u_x = gamma_dot (y - ylo): shift by the engine's
  // u_stream = gamma_dot (y - L/2) convention so the peculiar velocities are the same.
  for (int i = 0; i < n; ++i)
    o << i + 1 << ' ' << sys.vx()[i] + 0.5 * s.shear_rate_1_s * l << ' ' << sys.vy()[i] << ' ' << sys.vz()[i]
      << " 0 0 0\n";
  write_file_atomic(path, o.str());
  std::printf("wrote %s: L = %.17g m, dt = %.17g s, theta0 = %.6g m^2/s^2, mass = %.17g kg\n", path.c_str(), l,
              sys.dt(), s.theta0_m2_s2, sys.masses()[0]);
  return 0;
}

/// The engine's side of the peer comparison: the data file's system, `steps` steps; theta is
/// averaged over the last two thirds (sampled every 100 steps).
int peer_run(int n, double eps, std::uint64_t seed, std::int64_t steps, int threads) {
  const auto s = spec_for(n, eps);
  auto sys = make_system(s, threads, seed);
  double sum = 0.0;
  std::int64_t count = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 1; k <= steps; ++k) {
    sys.step();
    if (k > steps / 3 && k % 100 == 0) {
      sum += 2.0 * sys.peculiar_kinetic_energy() / (3.0 * n * sys.masses()[0]);
      ++count;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("cohbench: N %d steps %lld threads %d wall %.3f s particle_steps_per_s %.4g theta_m2_s2 %.6g "
              "(Lun 1984: %.6g) list_builds %lld\n",
              n, static_cast<long long>(steps), threads, wall, static_cast<double>(steps) * n / wall, sum / count,
              s.theta0_m2_s2, static_cast<long long>(sys.cost().list_builds));
  return 0;
}

/// The riser's particles-only box (see the header): its engine configuration and initial state.
dem::DemSystem riser_box_system(double eps, std::uint64_t seed, double theta, int threads) {
  scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  sc.set("riser.solids_fraction", eps);
  sc.set("cohesion.enabled", false);
  const auto spec = coupling::riser_dem_spec(sc);
  dem::DemConfig cfg = spec.dem;
  cfg.threads = threads;
  dem::InitialState init;
  init.particles = spec.particles;
  init.diameter_m = spec.diameter_m;
  init.density_kg_m3 = spec.density_kg_m3;
  init.random_velocity_m_s = std::sqrt(theta);
  return dem::DemSystem(cfg, dem::random_particles(cfg, init, seed));
}

/// LAMMPS data file of the riser box (orthogonal box; atom_style sphere).
int write_lammps_riser(const std::string& path, double eps, std::uint64_t seed, double theta) {
  auto sys = riser_box_system(eps, seed, theta, 1);
  const auto box = sys.config().box();
  const int n = sys.size();
  std::ostringstream o;
  o.precision(17);
  o << "cohbench riser particles-only box (N = " << n << ", eps_s = " << eps << ", seed " << seed << ")\n\n";
  o << n << " atoms\n1 atom types\n\n";
  o << "0 " << box[0] << " xlo xhi\n0 " << box[1] << " ylo yhi\n0 " << box[2] << " zlo zhi\n\n";
  o << "Atoms # sphere\n\n";
  const double density = sys.masses()[0] / (4.0 / 3.0 * 3.14159265358979323846 * std::pow(sys.radii()[0], 3));
  for (int i = 0; i < n; ++i)
    o << i + 1 << " 1 " << 2.0 * sys.radii()[i] << ' ' << density << ' ' << sys.x()[i] << ' ' << sys.y()[i] << ' '
      << sys.z()[i] << '\n';
  o << "\nVelocities\n\n";
  for (int i = 0; i < n; ++i) o << i + 1 << ' ' << sys.vx()[i] << ' ' << sys.vy()[i] << ' ' << sys.vz()[i] << " 0 0 0\n";
  write_file_atomic(path, o.str());
  std::printf("wrote %s: N = %d, box %.17g x %.17g x %.17g m, dt = %.17g s, skin = %.17g m, restitution = %.6g, "
              "integrator %s\n",
              path.c_str(), n, box[0], box[1], box[2], sys.dt(), sys.config().skin_m > 0 ? sys.config().skin_m : 0.2 * 2.0 * sys.radii()[0],
              sys.config().restitution, dem::integrator_name(sys.config().integrator));
  return 0;
}

int peer_riser(double eps, std::uint64_t seed, double theta, std::int64_t steps, int threads) {
  auto sys = riser_box_system(eps, seed, theta, threads);
  const int n = sys.size();
  sys.run(200);  // first list build and the contacts of the random placement out of the timing
  sys.reset_timers();
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& c = sys.cost();
  std::printf("cohbench riser box: N %d steps %lld threads %d wall %.3f s particle_steps_per_s %.4g "
              "(neighbours %.2f s, pairs %.2f s, integration %.2f s, list builds %lld) theta_end_m2_s2 %.4g\n",
              n, static_cast<long long>(steps), threads, wall, static_cast<double>(steps) * n / wall, c.neighbours_s,
              c.forces_s, c.integration_s, static_cast<long long>(c.list_builds),
              2.0 * sys.peculiar_kinetic_energy() / (3.0 * n * sys.masses()[0]));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  auto arg_d = [&](const char* name, double def) {
    for (int j = 1; j + 1 < argc; ++j)
      if (std::strcmp(argv[j], name) == 0) return std::atof(argv[j + 1]);
    return def;
  };
  for (int k = 1; k + 1 < argc; ++k) {
    const double eps = arg_d("--eps", 0.0075), theta = arg_d("--theta", 1e-3);
    const auto seed = static_cast<std::uint64_t>(arg_d("--seed", 1));
    if (std::strcmp(argv[k], "--write-lammps-riser") == 0) return write_lammps_riser(argv[k + 1], eps, seed, theta);
    if (std::strcmp(argv[k], "--peer-riser") == 0)
      return peer_riser(eps, seed, theta, std::atoll(argv[k + 1]), static_cast<int>(arg_d("--threads", 1)));
  }
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--write-lammps-data") == 0 && k + 1 < argc) {
      std::string path = argv[k + 1];
      int n = 471;
      double eps = 0.1;
      std::uint64_t seed = 1;
      for (int j = 1; j + 1 < argc; ++j) {
        if (std::strcmp(argv[j], "--particles") == 0) n = std::atoi(argv[j + 1]);
        if (std::strcmp(argv[j], "--eps") == 0) eps = std::atof(argv[j + 1]);
        if (std::strcmp(argv[j], "--seed") == 0) seed = std::strtoull(argv[j + 1], nullptr, 10);
      }
      return write_lammps_data(path, n, eps, seed);
    }
  }
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--peer-run") == 0 && k + 1 < argc) {
      int n = 471, threads = 1;
      double eps = 0.1;
      std::uint64_t seed = 1;
      for (int j = 1; j + 1 < argc; ++j) {
        if (std::strcmp(argv[j], "--particles") == 0) n = std::atoi(argv[j + 1]);
        if (std::strcmp(argv[j], "--eps") == 0) eps = std::atof(argv[j + 1]);
        if (std::strcmp(argv[j], "--seed") == 0) seed = std::strtoull(argv[j + 1], nullptr, 10);
        if (std::strcmp(argv[j], "--threads") == 0) threads = std::atoi(argv[j + 1]);
      }
      return peer_run(n, eps, seed, std::atoll(argv[k + 1]), threads);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
