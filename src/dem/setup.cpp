// cohbench dem — the engine's set-up from a scene: random non-overlapping placement (Sec. 2.1.1),
// the particle physics of either scene (contact, dt rule, capillary cohesion) and the shear scene's
// DemConfig. Kept apart from system.cpp: the engine's dynamics live there, its set-up here.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "core/constants.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/validate.h"
#include "cohesion/capillary_bridge.h"
#include "cohesion/capillary_surrogates.h"
#include "dem/pair_law.h"
#include "dem/placement.h"
#include "dem/system.h"
#include "scene/scene.h"

namespace cohbench::dem {

std::vector<Particle> random_particles(const DemConfig& cfg, const InitialState& init, std::uint64_t seed) {
  require_in_range("InitialState.particles", init.particles, Range::at_least(1), "-");
  require_in_range("InitialState.diameter_m", init.diameter_m, Range::positive(), "m");
  require_in_range("InitialState.density_kg_m3", init.density_kg_m3, Range::positive(), "kg/m^3");
  require_in_range("InitialState.min_gap_m", init.min_gap_m, Range::non_negative(), "m");
  const auto box = cfg.box();
  const double lx = box[0], ly = box[1], lz = box[2];
  const double d = init.diameter_m, sep = d + init.min_gap_m;
  const int n = init.particles;
  const double phi = n * constants::kPi / 6.0 * d * d * d / (lx * ly * lz);
  // Random sequential addition jams near 0.38; refuse clearly well before.
  require_in_range("solids fraction N pi d^3 / (6 V_box)", phi, Range::open(0.0, kMaxPlacementSolidsFraction), "-");
  Rng pos_rng = make_rng(seed, 0x504f53ULL);  // "POS"
  Rng vel_rng = make_rng(seed, 0x56454cULL);  // "VEL"
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int ncx = std::max(1, static_cast<int>(std::floor(lx / sep)));
  const int ncy = std::max(1, static_cast<int>(std::floor(ly / sep)));
  const int ncz = std::max(1, static_cast<int>(std::floor(lz / sep)));
  const double csx = lx / ncx, csy = ly / ncy, csz = lz / ncz;
  std::vector<std::vector<int>> cells(static_cast<std::size_t>(ncx) * ncy * ncz);
  auto cell_of = [](double v, double cs, int nc) { return std::min(nc - 1, std::max(0, static_cast<int>(v / cs))); };
  auto cidx = [ncx, ncy, ncz](int a, int b, int c) {
    return (static_cast<std::size_t>((a + ncx) % ncx) * ncy + (b + ncy) % ncy) * ncz + (c + ncz) % ncz;
  };
  std::vector<Particle> out;
  out.reserve(n);
  const std::int64_t max_tries = 2000LL * n + 100000;
  std::int64_t tries = 0;
  while (static_cast<int>(out.size()) < n) {
    if (++tries > max_tries)
      throw InvalidParameter("random placement: could not place " + std::to_string(n) + " non-overlapping spheres (d = " +
                             format_number(d) + " m) in a box of " + format_number(lx) + " x " + format_number(ly) +
                             " x " + format_number(lz) +
                             " m after " + std::to_string(max_tries) + " tries; lower dem.particles or the solids fraction");
    const std::array<double, 3> r{u01(pos_rng) * lx, u01(pos_rng) * ly, u01(pos_rng) * lz};
    const int cx = cell_of(r[0], csx, ncx), cy = cell_of(r[1], csy, ncy), cz = cell_of(r[2], csz, ncz);
    bool ok = true;
    for (int a = -1; a <= 1 && ok; ++a)
      for (int b = -1; b <= 1 && ok; ++b)
        for (int c = -1; c <= 1 && ok; ++c) {
          const auto& cell = cells[cidx(cx + a, cy + b, cz + c)];
          for (int k : cell) {
            int shift = 0;
            const auto dd = minimum_image(r, out[k].position_m, box, 0.0, shift);
            if (dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2] < sep * sep) {
              ok = false;
              break;
            }
          }
        }
    if (!ok) continue;
    Particle p;
    p.id = static_cast<std::int64_t>(out.size());
    p.radius_m = 0.5 * d;
    p.mass_kg = init.density_kg_m3 * constants::kPi / 6.0 * d * d * d;
    p.position_m = r;
    cells[cidx(cx, cy, cz)].push_back(static_cast<int>(out.size()));
    out.push_back(p);
  }
  const double rate0 = cfg.protocol.empty() ? 0.0 : cfg.protocol.front().rate_1_s;
  const double sd = init.random_velocity_m_s >= 0.0 ? init.random_velocity_m_s
                                                    : (rate0 > 0.0 ? kInitialRandomFraction * rate0 * d
                                                                   : kInitialRandomSpeedAtRest);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<std::array<double, 3>> c(out.size());
  std::array<double, 3> mean_c{0.0, 0.0, 0.0};
  double mass = 0.0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    c[k] = {sd * gauss(vel_rng), sd * gauss(vel_rng), sd * gauss(vel_rng)};
    for (int a = 0; a < 3; ++a) mean_c[a] += out[k].mass_kg * c[k][a];
    mass += out[k].mass_kg;
  }
  // Zero net peculiar momentum: under Lees-Edwards a net y-momentum P_y (conserved: neither the
  // pair forces nor the face crossings change it) drives a uniform x-drift that never decays,
  // d<v_x - u(y)>/dt = -gamma_dot P_y / M (each net upward crossing takes gamma_dot L off one
  // particle's v_x), and theta about the imposed profile grows as (gamma_dot P_y t / M)^2 / 3. A hot
  // start (sd = 0.022 m/s, 471 particles) left P_y/M = 1.1e-3 m/s and a drift of 0.30 m/s after
  // 2 s; docs/theory-dem.md section 5.
  for (int a = 0; a < 3; ++a) mean_c[a] = out.empty() ? 0.0 : mean_c[a] / mass;
  for (std::size_t k = 0; k < out.size(); ++k) {
    auto& p = out[k];
    p.velocity_m_s = {streaming_velocity(p.position_m[1], rate0, ly) + c[k][0] - mean_c[0], c[k][1] - mean_c[1],
                      c[k][2] - mean_c[2]};
  }
  return out;
}

/// Cohesion from the scene: F_coh(D) of Eqs. (2)-(7) and the rupture distance D_r.
void attach_cohesion(DemConfig& c, const scene::Scene& s) {
  const auto bridge = std::make_shared<const cohesion::CapillaryBridge>(cohesion::capillary_params(s));
  c.min_separation_m = bridge->min_separation();
  c.rupture_distance_m = bridge->rupture_distance();
  if (!bridge->cohesive()) {  // e.g. the particle-radius reading: no bridge above D_min
    c.cohesion = false;
    return;
  }
  // The law the scene selects (cohesion.surrogate: exact | polynomial5 | sqrt-chebyshev); the
  // engine tabulates it once (cohesion_table_points) for the pair loop.
  const auto table = std::make_shared<const cohesion::CapillaryForceTable>(cohesion::CapillaryForceTable::from_scene(s));
  if (!table->enabled()) {
    c.cohesion = false;
    return;
  }
  c.min_separation_m = table->min_separation();
  c.rupture_distance_m = table->rupture_distance();
  c.cohesion_force_n = [table](double gap_m) { return table->force(gap_m); };  // Eqs. (2), (3) via the surrogate
}

InitialState initial_state(const scene::Scene& s) {
  InitialState init;
  init.particles = static_cast<int>(s.integer("dem.particles"));
  init.diameter_m = s.real("particle.diameter");
  init.density_kg_m3 = s.real("particle.density");
  const double rate0 = s.reals("shear.rates").front();
  if (rate0 > 0.0)  // (at rest the engine's fixed fallback speed applies)
    init.random_velocity_m_s = s.real("shear.initial_random_fraction") * rate0 * init.diameter_m;
  return init;
}

DemConfig dem_config(const scene::Scene& s) {
  DemConfig c;
  const double d = s.real("particle.diameter");
  const double n = static_cast<double>(s.integer("dem.particles"));
  const double eps = s.real("shear.solids_fraction");
  // L from N and eps_s (Table 1: N = 471, eps_s = 0.1 => L/d = 13.51); dem.box_length_over_diameter
  // is the printed value, checked for consistency by V-INF-001.
  c.box_length_m = d * std::cbrt(n * constants::kPi / (6.0 * eps));
  const auto& rates = s.reals("shear.rates");
  const auto& durs = s.reals("shear.durations");
  c.protocol.clear();
  for (std::size_t k = 0; k < rates.size(); ++k) c.protocol.push_back({rates[k], durs[k]});
  c.integrator = s.choice("dem.integrator") == "velocity-verlet" ? Integrator::VelocityVerlet
                                                                 : Integrator::SemiImplicitEuler;
  apply_particle_physics(c, s);
  return c;
}

void apply_particle_physics(DemConfig& c, const scene::Scene& s) {
  const double d = s.real("particle.diameter");
  const double rho = s.real("particle.density");
  c.youngs_modulus_pa = s.real("particle.youngs_modulus");
  c.poisson_ratio = s.real("particle.poisson_ratio");
  c.restitution = s.real("particle.restitution");
  c.damping_force = s.choice("contact.damping_force") == "tensile" ? DampingForce::Tensile : DampingForce::Clipped;
  const double mass = rho * constants::kPi / 6.0 * d * d * d;
  const double v_ref = s.real("dem.reference_impact_speed");
  const double tc = hertz_contact_time(0.5 * d, mass, c.youngs_modulus_pa, c.poisson_ratio, v_ref);
  const double spc = s.real("dem.steps_per_contact_time");
  c.dt_s = tc / spc;
  if (spc < kMinStepsPerContact && !s.boolean("dem.allow_underresolved_dt"))
    throw InvalidParameter("dem.steps_per_contact_time = " + format_number(spc) + ": dt = t_c/" + format_number(spc) +
                           " = " + format_number(c.dt_s) + " s cannot resolve a Hertz contact (t_c = " +
                           format_number(tc) + " s at dem.reference_impact_speed = " + format_number(v_ref) +
                           " m/s); must be >= " + format_number(kMinStepsPerContact) +
                           " (set dem.allow_underresolved_dt=true to override)");
  c.cohesion = s.boolean("cohesion.enabled");
  if (c.cohesion) attach_cohesion(c, s);
}

DemSystem DemSystem::from_scene(const scene::Scene& s, std::uint64_t seed) {
  const DemConfig cfg = dem_config(s);
  return DemSystem(cfg, random_particles(cfg, initial_state(s), seed));
}

}  // namespace cohbench::dem
