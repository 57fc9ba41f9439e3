// cohbench dem — homogeneous granular-gas runs (see gas_runs.h).
#include "dem/gas_runs.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/constants.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/validate.h"
#include "dem/events.h"
#include "dem/observe_snapshot.h"
#include "kinetic/radial_distribution.h"

namespace cohbench::dem {

namespace {
constexpr int kBlocks = 10;  // block averages for the standard error of theta
constexpr double kTrackSampleContactTimes = 0.1;  // tracker sample interval / t_c (shear.sample_contact_times)
constexpr double kTrackSettleContactTimes = 10.0; // tau_settle / t_c (shear.settle_contact_times)

double theta_of(const DemSystem& s) {
  double m = 0.0;
  for (double mi : s.masses()) m += mi;
  return 2.0 * s.peculiar_kinetic_energy() / (3.0 * m);
}
}  // namespace

DemConfig gas_config(const GasRunSpec& spec) {
  require_in_range("GasRunSpec.particles", spec.particles, Range::at_least(2), "-");
  require_in_range("GasRunSpec.solids_fraction", spec.solids_fraction, Range::open(0.0, 0.35), "-");
  require_in_range("GasRunSpec.diameter_m", spec.diameter_m, Range::positive(), "m");
  require_in_range("GasRunSpec.steps_per_contact_time", spec.steps_per_contact_time, Range::at_least(1.0), "-");
  require_in_range("GasRunSpec.duration_s", spec.duration_s, Range::positive(), "s");
  require_in_range("GasRunSpec.warmup_s", spec.warmup_s, Range::non_negative(), "s");
  require_in_range("GasRunSpec.samples", spec.samples, Range::at_least(kBlocks), "-");
  require_in_range("GasRunSpec.theta0_m2_s2", spec.theta0_m2_s2, Range::non_negative(), "m^2/s^2");
  DemConfig c;
  const double d = spec.diameter_m;
  c.box_length_m = d * std::cbrt(spec.particles * constants::kPi / (6.0 * spec.solids_fraction));
  c.protocol = {{spec.shear_rate_1_s, 1.0}};
  c.integrator = spec.integrator;
  c.youngs_modulus_pa = spec.youngs_modulus_pa;
  c.poisson_ratio = spec.poisson_ratio;
  c.restitution = spec.restitution;
  c.damping_force = spec.damping_force;
  c.threads = spec.threads;
  const double mass = spec.density_kg_m3 * constants::kPi / 6.0 * d * d * d;
  c.dt_s = hertz_contact_time(0.5 * d, mass, c.youngs_modulus_pa, c.poisson_ratio, spec.reference_impact_speed_m_s) /
           spec.steps_per_contact_time;
  return c;
}

GasRunResult run_gas(const GasRunSpec& spec, ProgressSink* progress) {
  const DemConfig cfg = gas_config(spec);
  InitialState init;
  init.particles = spec.particles;
  init.diameter_m = spec.diameter_m;
  init.density_kg_m3 = spec.density_kg_m3;
  init.random_velocity_m_s = std::sqrt(spec.theta0_m2_s2);
  // (random_particles already removes the mean peculiar velocity: zero momentum in the streaming frame)
  DemSystem sys(cfg, random_particles(cfg, init, spec.seed));
  GasRunResult r;
  r.dt_s = cfg.dt_s;
  r.box_length_m = cfg.box_length_m;
  const double volume = std::pow(cfg.box_length_m, 3);
  r.number_density_m3 = spec.particles / volume;
  r.contact_time_s = cfg.dt_s * spec.steps_per_contact_time;
  const auto wall0 = std::chrono::steady_clock::now();
  const auto warm_steps = static_cast<std::int64_t>(std::llround(spec.warmup_s / cfg.dt_s));
  const auto run_steps = std::max<std::int64_t>(spec.samples, std::llround(spec.duration_s / cfg.dt_s));
  const std::int64_t every = std::max<std::int64_t>(1, run_steps / spec.samples);
  const double total = static_cast<double>(warm_steps + run_steps);
  for (std::int64_t k = 0; k < warm_steps; ++k) {
    sys.step();
    if (progress != nullptr && k % 10000 == 0) report_progress(progress, k / total, "gas warm-up");
  }
  const std::uint64_t on0 = sys.contact_onsets();
  const double t0 = sys.time();
  // The shear pipeline's collision tracker (track_collisions): bonds = contacts (no cohesion).
  const std::int64_t track_every =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(kTrackSampleContactTimes * spec.steps_per_contact_time)));
  EventTracker tracker(EventParams{kTrackSettleContactTimes * r.contact_time_s});
  Agglomerates agg;
  UnionFind uf;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bonds;
  double t_window_end = HUGE_VAL;  // collisions starting after the window are not counted
  double singlet_samples = 0, singlet_count = 0, singlet_c2 = 0;  // window samples of the singlets
  auto track = [&](bool count) {
    bonds.clear();
    for (const auto& [i, j] : sys.bonded_pairs()) bonds.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    find_agglomerates(static_cast<std::size_t>(sys.size()), bonds, agg, uf);
    if (count) {  // n_1 and theta_1 as the shear statistics sample them (observe_snapshot.h)
      singlet_samples += 1;
      for (const auto& m : agg.members) {
        if (m.size() != 1) continue;
        const int p = static_cast<int>(m[0]);
        const double cx = sys.vx()[p] - sys.streaming(sys.y()[p]), cy = sys.vy()[p], cz = sys.vz()[p];
        singlet_count += 1;
        singlet_c2 += cx * cx + cy * cy + cz * cz;
      }
    }
    const auto started0 = tracker.counts().collisions_started;
    tracker.observe(sys.time(), agg, bonds);
    if (count) r.tracked_started += static_cast<double>(tracker.counts().collisions_started - started0);
    for (const auto& e : tracker.take_closed()) {
      if (e.t_start_s <= t0 || e.t_start_s > t_window_end) continue;  // outside the window
      if (e.size_j > 1) {  // a body in a (transient) multi-particle contact
        r.tracked_with_clusters += 1;
        continue;
      }
      r.tracked_collisions += 1;
      (e.outcome == Outcome::Agglomeration ? r.tracked_agglomerations
       : e.outcome == Outcome::Breakage    ? r.tracked_breakages
                                            : r.tracked_rebounds) += 1;
    }
    tracker.take_restructurings();
  };
  if (spec.track_collisions) track(false);
  auto sample = [&]() {
    r.t_s.push_back(sys.time() - t0);
    r.theta_m2_s2.push_back(theta_of(sys));
    r.energy_J.push_back(sys.kinetic_energy() + sys.elastic_energy());
    r.collisions.push_back(static_cast<double>(sys.contact_onsets() - on0));
  };
  sample();
  r.theta0_sampled_m2_s2 = r.theta_m2_s2.front();
  for (std::int64_t k = 1; k <= run_steps; ++k) {
    sys.step();
    if (spec.track_collisions && k % track_every == 0) track(true);
    if (k % every == 0 || k == run_steps) sample();
    if (progress != nullptr && k % 10000 == 0) report_progress(progress, (warm_steps + k) / total, "gas");
  }
  const double duration = sys.time() - t0;
  r.steps = sys.steps();
  if (singlet_samples > 0) {
    r.mean_singlet_number_density_m3 = singlet_count / singlet_samples / volume;
    r.mean_singlet_theta_m2_s2 = singlet_count > 0 ? singlet_c2 / (3.0 * singlet_count) : 0.0;  // theta = <C.C>/3
  }
  // Collisions started in the window are followed to their outcome (bounded by tau_max); the
  // extra steps are not part of the window (nor of r.steps).
  t_window_end = sys.time();
  // Every collision is decided at most tau_max after its onset (END (c), events.h).
  const auto extra = static_cast<std::int64_t>(std::ceil(tracker.params().max_duration_s / cfg.dt_s)) + track_every;
  for (std::int64_t k = 1; spec.track_collisions && k <= extra; ++k) {
    sys.step();
    if (k % track_every == 0) track(false);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.particle_steps_per_second = wall > 0 ? static_cast<double>(r.steps) * spec.particles / wall : 0.0;
  r.cost = sys.cost();
  r.collisions_total = r.collisions.back();
  r.collision_rate_m3_s = r.collisions_total / (volume * duration);
  // time averages (samples equally spaced; drop the first so each sample stands for one interval)
  const std::size_t ns = r.theta_m2_s2.size() - 1;
  double sum = 0, sumsq = 0;
  for (std::size_t k = 1; k <= ns; ++k) {
    sum += r.theta_m2_s2[k];
    sumsq += std::sqrt(r.theta_m2_s2[k]);
  }
  r.mean_theta_m2_s2 = sum / ns;
  r.mean_sqrt_theta_m_s = sumsq / ns;
  std::vector<double> blocks(kBlocks, 0.0);
  const std::size_t per = ns / kBlocks;
  for (int b = 0; b < kBlocks; ++b) {
    for (std::size_t k = 0; k < per; ++k) blocks[b] += r.theta_m2_s2[1 + b * per + k];
    blocks[b] /= static_cast<double>(per);
  }
  double bm = 0, bv = 0;
  for (double b : blocks) bm += b / kBlocks;
  for (double b : blocks) bv += (b - bm) * (b - bm) / (kBlocks - 1);
  r.stderr_theta_m2_s2 = std::sqrt(bv / kBlocks);
  for (double e : r.energy_J)
    r.max_energy_deviation_rel = std::max(r.max_energy_deviation_rel, std::abs(e - r.energy_J.front()) / r.energy_J.front());
  return r;
}

double measured_restitution(const GasRunSpec& spec, double impact_speed_m_s) {
  require_in_range("impact_speed_m_s", impact_speed_m_s, Range::positive(), "m/s");
  DemConfig c = gas_config(spec);
  c.protocol = {{0.0, 1.0}};
  c.box_length_m = 10.0 * spec.diameter_m;
  c.threads = 1;
  const double d = spec.diameter_m, l = c.box_length_m;
  const double mass = spec.density_kg_m3 * constants::kPi / 6.0 * d * d * d;
  Particle a, b;
  a.id = 0;
  b.id = 1;
  a.radius_m = b.radius_m = 0.5 * d;
  a.mass_kg = b.mass_kg = mass;
  const double gap0 = 0.002 * d;  // start just apart
  a.position_m = {0.5 * l - 0.5 * (d + gap0), 0.5 * l, 0.5 * l};
  b.position_m = {0.5 * l + 0.5 * (d + gap0), 0.5 * l, 0.5 * l};
  a.velocity_m_s = {0.5 * impact_speed_m_s, 0, 0};
  b.velocity_m_s = {-0.5 * impact_speed_m_s, 0, 0};
  DemSystem s(c, {a, b});
  const std::int64_t limit = 10000000;
  std::int64_t k = 0;
  while (s.contact_onsets() == 0 && k++ < limit) s.step();
  while (!s.contact_pairs().empty() && k++ < limit) s.step();
  if (k >= limit) throw NumericalFailure("measured_restitution: the head-on collision did not end within 1e7 steps");
  return (s.vx()[1] - s.vx()[0]) / impact_speed_m_s;  // Table 2 model, as integrated
}

double lun_simple_shear_theta(double e, double eps, double d, double rate) {
  require_in_range("restitution", e, Range::open(0.0, 1.0), "-");
  require_in_range("solids_fraction", eps, Range::open(0.0, 0.6), "-");
  const double g0 = kinetic::carnahan_starling_g0(eps);
  const double eta = 0.5 * (1.0 + e);
  // [Lun1984] shear viscosity mu = f2 rho_s d sqrt(theta):
  const double f2 = 5.0 * std::sqrt(constants::kPi) / 96.0 *
                    ((1.0 + 1.6 * eta * eps * g0) * (1.0 + 1.6 * eta * (3.0 * eta - 2.0) * eps * g0) /
                         (eta * (2.0 - eta) * g0) +
                     768.0 / (25.0 * constants::kPi) * eta * eps * eps * g0);
  // [Lun1984] collisional dissipation Gamma = f5 rho_s theta^{3/2} / d:
  const double f5 = 12.0 / std::sqrt(constants::kPi) * (1.0 - e * e) * eps * eps * g0;
  // steady simple shear: mu gamma_dot^2 = Gamma  =>  theta = f2 d^2 gamma_dot^2 / f5
  return f2 * d * d * rate * rate / f5;
}

double haff_cooling_constant(double e, double eps, double d) {
  require_in_range("restitution", e, Range::open(0.0, 1.0), "-");
  require_in_range("solids_fraction", eps, Range::open(0.0, 0.6), "-");
  const double g0 = kinetic::carnahan_starling_g0(eps);
  // (3/2) rho_s eps d theta/dt = -Gamma = -(12/sqrt(pi)) (1 - e^2) eps^2 g0 rho_s theta^{3/2}/d
  return 8.0 / std::sqrt(constants::kPi) * (1.0 - e * e) * eps * g0 / d;
}

}  // namespace cohbench::dem
