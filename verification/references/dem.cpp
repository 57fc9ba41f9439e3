// Reference generators of the DEM engine (src/dem, the code every shear run and V-LE-* uses):
//   "dem-lees-edwards-forces" (quick): the total force and acceleration on every particle of a fixed
//       471-particle Lees-Edwards configuration at three offsets, with the positions, velocities,
//       radii and masses in the file, so that any pair loop (minimum image, Hertz + damping with the
//       LE image velocity, capillary bridge) can be checked against it;
//   "dem-haff-cooling" (long): theta(t) of a homogeneously cooling inelastic gas, replica mean and
//       standard error;
//   "dem-steady-shear" (long): steady non-cohesive simple-shear theta at 75 and 200 1/s, replica mean
//       and standard error.
// The long generators honour COHBENCH_REFERENCE_SMOKE=1 (2 replicas, fewer particles, short runs,
// labelled "smoke" in the file: a plumbing check, never a reference).
//
// Tolerances: forces are sums of closed-form pair forces (Hertz + delta^(1/4) damping, Table 2; the
//   exact capillary bridge, Eqs. 2-7, tabulated by the engine with 65537 points in sqrt(D_r - D):
//   interpolation error 2.6e-10 relative at the file's bonded gaps, recorded in the file as
//   cohesion_table_max_rel_error; the generator refuses > 1e-9); rel_tol 1e-8 with an abs floor of 1e-14 N (1e-7 of the
//   capillary plateau force), i.e. an independent pair loop must get every pair force right to
//   better than 1e-7 of the weakest (cohesive) one. Statistical files: each theta column carries
//   rel_tol = 3 sqrt(2) max_rows(stderr/mean) — three standard errors of the DIFFERENCE of two
//   independent ensembles of the same size — computed from the replica scatter of the run itself.
//
// Regenerate: cohbench reference regenerate --only '^dem-lees-edwards-forces$'
//             cohbench reference regenerate --all --only '^dem-(haff-cooling|steady-shear)$'
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "cohesion/capillary_bridge.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/validate.h"
#include "dem/gas_runs.h"
#include "dem/system.h"
#include "scene/scene.h"
#include "verify/reference.h"

using namespace cohbench;

namespace {
constexpr double kForceRelTol = 1e-8;
constexpr double kForceAbsTol = 1e-14;  // [N]
constexpr int kTablePoints = 65537;

bool smoke() {
  const char* s = std::getenv("COHBENCH_REFERENCE_SMOKE");
  return s != nullptr && std::string(s) == "1";
}

/// Uniform double in [0, 1) from the raw 64-bit output (fully specified, unlike std::uniform_real_distribution).
double uniform01(Rng& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
/// Standard normal by Box-Muller from uniform01.
double normal01(Rng& g) {
  const double u1 = 1.0 - uniform01(g), u2 = uniform01(g);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * constants::kPi * u2);
}

/// mean, standard error (replica scatter / sqrt(R)) of a sample.
std::pair<double, double> mean_se(const std::vector<double>& x) {
  const double n = static_cast<double>(x.size());
  const double m = std::accumulate(x.begin(), x.end(), 0.0) / n;
  double v = 0.0;
  for (double a : x) v += (a - m) * (a - m);
  return {m, x.size() > 1 ? std::sqrt(v / (n - 1.0) / n) : 0.0};
}
}  // namespace

COHBENCH_REFERENCE(dem_lees_edwards_forces, "dem-lees-edwards-forces",
                   "forces and accelerations of a fixed 471-particle Lees-Edwards configuration (contacts, capillary "
                   "bridges, across the sheared faces) at three offsets; positions and velocities included") {
  scene::Scene sc = scene::Scene::embedded(scene::kShearScene);
  sc.set("cohesion.surrogate", std::string("exact"), "reference generator");
  dem::DemConfig cfg = dem::dem_config(sc);
  cfg.cohesion_table_points = kTablePoints;
  cfg.threads = 1;
  const double L = cfg.box_length_m, d = sc.real("particle.diameter");
  const double R = 0.5 * d, m = sc.real("particle.density") * constants::kPi / 6.0 * d * d * d;
  const double dr = cfg.rupture_distance_m, dmin = cfg.min_separation_m;
  const double rate = cfg.protocol.front().rate_1_s;  // gamma_dot at t = 0
  const int n = static_cast<int>(sc.integer("dem.particles"));
  // Configuration (seed kDefaultSeed, stream 1): each new particle is, with probability 0.7, put
  // next to a random earlier one at a chosen surface gap (an overlap up to 1 % of d, a gap inside
  // the plateau D < D_min, inside the bridge D_min..D_r, or just past rupture), in a random
  // direction (across the periodic faces too); otherwise anywhere. A placement is kept if it
  // overlaps no other particle by more than 1 % of d (offset 0 images).
  Rng g = make_rng(kDefaultSeed, 1);
  std::vector<dem::Particle> ps;
  auto wrap = [L](double x) { return x - L * std::floor(x / L); };
  while (static_cast<int>(ps.size()) < n) {
    dem::Particle p;
    p.id = static_cast<std::int64_t>(ps.size());
    p.radius_m = R;
    p.mass_kg = m;
    if (!ps.empty() && uniform01(g) < 0.7) {
      const auto& q = ps[static_cast<std::size_t>(uniform01(g) * ps.size())];
      const double c = uniform01(g), w = uniform01(g);
      const double gap = c < 0.4 ? -0.01 * d * w : (c < 0.55 ? dmin * w : (c < 0.9 ? dmin + (dr - dmin) * w : dr * (1.0 + 0.2 * w)));
      const double ct = 2.0 * uniform01(g) - 1.0, ph = 2.0 * constants::kPi * uniform01(g), st = std::sqrt(1.0 - ct * ct);
      const double r = 2.0 * R + gap;
      p.position_m = {wrap(q.position_m[0] + r * st * std::cos(ph)), wrap(q.position_m[1] + r * st * std::sin(ph)),
                      wrap(q.position_m[2] + r * ct)};
    } else {
      p.position_m = {uniform01(g) * L, uniform01(g) * L, uniform01(g) * L};
    }
    bool ok = true;
    for (const auto& q : ps) {
      const auto dd = dem::minimum_image(p.position_m, q.position_m, L, 0.0);
      ok = ok && std::sqrt(dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2]) > 2.0 * R - 0.0100001 * d;
    }
    if (!ok) continue;
    p.velocity_m_s = {dem::streaming_velocity(p.position_m[1], rate, L) + 0.01 * normal01(g), 0.01 * normal01(g),
                      0.01 * normal01(g)};
    ps.push_back(p);
  }
  dem::DemSystem sys(cfg, ps);
  Table t;
  t.set_meta("description",
             "total force on each particle (sum over all pairs within range, minimum image in a Lees-Edwards box: the "
             "image above (y + L) is displaced by +offset in x and moves with +gamma_dot L in x) and acceleration F/m. "
             "Pair force along n_ij = r_ij/|r_ij| (r_ij = r_i - r_j), overlap delta = R_i + R_j - |r_ij|, gap D = "
             "-delta: Hertz (4/3) E_eff sqrt(R_eff) delta^1.5 + eta(delta) v_n with eta = c delta^(1/4) (Kellogg2023 "
             "Table 2 corrected, e_int = " + format_number(cfg.restitution) + ", " +
                 contact::damping_force_name(cfg.damping_force) +
                 ": max(0, F_n)), v_n = -(v_i - v_j - s gamma_dot L x_hat) . n_ij > 0 on approach, where s = +1 when the "
                 "interacting image of j is the one above (y_j + L, x_j + offset: r_ij first brought to |dy| <= L/2 "
                 "with that x shift, then x and z to the nearest image), -1 below, 0 inside the box; capillary bridge "
                 "(Eqs. 2-7, exact, Table 1 at RH " + format_number(sc.real("cohesion.relative_humidity")) +
                 ") attracting with F(D) for D <= D_r (F(D_min) below D_min, Eq. 3), added to the contact force; no "
                 "tangential force, gravity or gas");
  t.set_meta("inputs", "N = " + std::to_string(n) + ", L = " + format_number(L) + " m, R = " + format_number(R) +
                           " m, m = " + format_number(m) + " kg, E = " + format_number(cfg.youngs_modulus_pa) +
                           " Pa, nu = " + format_number(cfg.poisson_ratio) + ", gamma_dot = " + format_number(rate) +
                           " 1/s, D_min = " + format_number(dmin) + " m, D_r = " + format_number(dr) +
                           " m; positions wrapped into [0, L), velocities in the lab frame (streaming included)");
  t.set_meta("configuration_seed", std::to_string(kDefaultSeed) + " (stream 1; see verification/references/dem.cpp)");
  for (const char* c : {"offset_over_L", "offset_m", "id", "radius_m", "mass_kg", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s",
                        "vz_m_s"})
    t.add_column(c, std::string(c).find("_m_s") != std::string::npos ? "m/s"
                    : std::string(c).find("kg") != std::string::npos ? "kg"
                    : (std::string(c) == "id" || std::string(c) == "offset_over_L") ? "-" : "m");
  for (const char* c : {"fx_N", "fy_N", "fz_N"}) t.add_column(c, "N", kForceRelTol, kForceAbsTol);
  for (const char* c : {"ax_m_s2", "ay_m_s2", "az_m_s2"}) t.add_column(c, "m/s^2", kForceRelTol, kForceAbsTol / m);
  int contacts = 0, bonds = 0;
  for (double off : {0.0, 0.37, 1.0 - 0.3 / 13.51}) {
    auto st = sys.state();
    st.offset_m = off * L;
    st.fx.clear(), st.fy.clear(), st.fz.clear();  // recompute the forces at this offset
    sys.set_state(st);
    contacts += static_cast<int>(sys.contact_pairs().size());
    bonds += static_cast<int>(sys.bonded_pairs().size());
    for (int i = 0; i < sys.size(); ++i) {
      const double mi = sys.masses()[i];
      t.add_row({off, sys.offset(), static_cast<double>(sys.ids()[i]), sys.radii()[i], mi, sys.x()[i], sys.y()[i],
                 sys.z()[i], sys.vx()[i], sys.vy()[i], sys.vz()[i], sys.fx()[i], sys.fy()[i], sys.fz()[i],
                 sys.fx()[i] / mi, sys.fy()[i] / mi, sys.fz()[i] / mi});
    }
  }
  t.set_meta("pairs", "contacts (overlap > 0) and bonded pairs (gap < D_r) summed over the three offsets: " +
                          std::to_string(contacts) + ", " + std::to_string(bonds));
  // The tolerance argument needs the engine's cohesion table to match the exact bridge: measured
  // at the gaps of the last offset's bonded pairs inside the bridge region.
  const cohesion::CapillaryBridge exact(cohesion::capillary_params(sc));
  double table_err = 0.0;
  for (const auto& [i, j] : sys.bonded_pairs()) {
    const auto r = sys.displacement(i, j);
    const double gap = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - sys.radii()[i] - sys.radii()[j];
    if (gap > dmin && gap < dr)
      table_err = std::max(table_err, std::abs(sys.tabulated_cohesion_force(gap) / exact.force(gap) - 1.0));
  }
  if (!(table_err < 1e-9))
    throw NumericalFailure("dem-lees-edwards-forces: the engine's cohesion table differs from the exact bridge by " +
                           format_number(table_err) + " relative (> 1e-9): raise kTablePoints");
  t.set_meta("cohesion_table_max_rel_error", format_number(table_err));
  return t;
}

COHBENCH_REFERENCE_LONG(dem_haff_cooling, "dem-haff-cooling",
                        "homogeneous cooling of a 471-particle inelastic gas (e_int = 0.9, eps_s = 0.1): theta(t), replica "
                        "mean and standard error, with Haff's law (statistical)") {
  const bool sm = smoke();
  dem::GasRunSpec spec;
  spec.particles = sm ? 200 : 471;
  spec.restitution = 0.9;
  spec.theta0_m2_s2 = 1e-2;
  const int replicas = sm ? 2 : 8;
  const double e_meas = dem::measured_restitution(spec, 0.1);
  const double a = dem::haff_cooling_constant(e_meas, spec.solids_fraction, spec.diameter_m);
  const double t_end = 2.0 / (a * std::sqrt(spec.theta0_m2_s2));  // theta falls by ~4 (V-LE-003)
  spec.warmup_s = 0.05 * t_end;
  spec.duration_s = sm ? 0.1 * t_end : t_end;
  spec.samples = 20;
  std::vector<std::vector<double>> th;  // [replica][sample]
  std::vector<double> times, th0;
  for (int k = 0; k < replicas; ++k) {
    spec.seed = derive_seed(kDefaultSeed, static_cast<std::uint64_t>(k));
    const auto run = dem::run_gas(spec, nullptr);
    th.push_back(run.theta_m2_s2);
    th0.push_back(run.theta0_sampled_m2_s2);
    times = run.t_s;
    report_progress(progress, (k + 1.0) / replicas, "Haff cooling replicas");
  }
  Table t;
  t.set_meta("description",
             "DEM of a homogeneous inelastic gas without shear, cohesion, gravity or gas: N frictionless spheres, Hertz + "
             "damping (Table 2 corrected, clipped), semi-implicit Euler with dt = t_c(1 m/s)/50, Gaussian velocities of "
             "theta0 per component (zero total momentum), warm-up " + format_number(spec.warmup_s) +
                 " s discarded, then theta = sum m |v|^2/(3 sum m) sampled at t (since the end of warm-up). theta_haff: "
                 "Haff's law with the Lun 1984 rate for the measured head-on restitution, from the replica-mean theta "
                 "at t = 0" + std::string(sm ? ". SMOKE RUN (COHBENCH_REFERENCE_SMOKE=1): a plumbing check, not a "
                                               "reference" : ""));
  t.set_meta("inputs", "N = " + std::to_string(spec.particles) + ", eps_s = " + format_number(spec.solids_fraction) +
                           ", d = " + format_number(spec.diameter_m) + " m, rho = " + format_number(spec.density_kg_m3) +
                           " kg/m^3, E = " + format_number(spec.youngs_modulus_pa) + " Pa, nu = " +
                           format_number(spec.poisson_ratio) + ", e_int = " + format_number(spec.restitution) +
                           " (measured head-on " + format_number(e_meas) + "), theta0 = " +
                           format_number(spec.theta0_m2_s2) + " m^2/s^2, " + std::to_string(replicas) +
                           " replicas (seeds derive_seed(" + std::to_string(kDefaultSeed) + ", k))");
  if (sm) t.set_meta("smoke", "yes");
  std::vector<std::vector<double>> rows;
  double worst = 0.0;
  const double th0_mean = mean_se(th0).first;
  for (std::size_t s = 0; s < times.size(); ++s) {
    std::vector<double> col;
    for (const auto& r : th) col.push_back(r[s]);
    const auto [mu, se] = mean_se(col);
    worst = std::max(worst, se / mu);
    const double haff = th0_mean / std::pow(1.0 + 0.5 * a * std::sqrt(th0_mean) * times[s], 2);
    rows.push_back({times[s], mu, se, haff});
  }
  const double tol = 3.0 * std::sqrt(2.0) * worst;
  t.add_column("t_s", "s");  // an input: the sample times (since the end of warm-up)
  t.add_column("theta_m2_s2", "m^2/s^2", tol, 0.0);
  t.add_column("theta_stderr_m2_s2", "m^2/s^2", 1.0, 0.0);  // a standard error: uncertain by ~1/sqrt(2(R-1)), compared loosely
  t.add_column("theta_haff_m2_s2", "m^2/s^2", tol, 0.0);     // from the replica-mean theta(0): as statistical
  for (const auto& r : rows) t.add_row(r);
  return t;
}

COHBENCH_REFERENCE_LONG(dem_steady_shear, "dem-steady-shear",
                        "steady non-cohesive simple shear of 471 particles at 75 and 200 1/s (e_int = 0.97, eps_s = 0.1): "
                        "theta, replica mean and standard error (statistical)") {
  const bool sm = smoke();
  const int replicas = sm ? 2 : 8;
  Table t;
  std::vector<std::vector<double>> rows;
  double worst = 0.0;
  dem::GasRunSpec spec;
  spec.particles = sm ? 200 : 471;
  spec.restitution = 0.97;
  spec.samples = 200;
  const double e_meas = dem::measured_restitution(spec, 0.1);
  for (double rate : {75.0, 200.0}) {
    spec.shear_rate_1_s = rate;
    const double th = dem::lun_simple_shear_theta(e_meas, spec.solids_fraction, spec.diameter_m, rate);
    const double tau = 1.0 / (dem::haff_cooling_constant(e_meas, spec.solids_fraction, spec.diameter_m) * std::sqrt(th));
    spec.theta0_m2_s2 = th;  // start at the predicted theta (V-LE-004)
    spec.warmup_s = (sm ? 0.3 : 3.0) * tau;
    spec.duration_s = (sm ? 0.3 : 10.0) * tau;
    std::vector<double> thetas;
    for (int k = 0; k < replicas; ++k) {
      spec.seed = derive_seed(kDefaultSeed, static_cast<std::uint64_t>(k));
      thetas.push_back(dem::run_gas(spec, nullptr).mean_theta_m2_s2);
      report_progress(progress, ((rate == 75.0 ? 0 : replicas) + k + 1.0) / (2.0 * replicas), "steady shear replicas");
    }
    const auto [mu, se] = mean_se(thetas);
    worst = std::max(worst, se / mu);
    rows.push_back({rate, mu, se, th, static_cast<double>(replicas), tau, spec.warmup_s, spec.duration_s});
  }
  t.set_meta("description",
             "DEM of steady simple shear under Lees-Edwards boundaries, no cohesion, gravity or gas: N frictionless "
             "spheres, Hertz + damping (Table 2 corrected, clipped), semi-implicit Euler, dt = t_c(1 m/s)/50, started at "
             "the Lun 1984 theta with Gaussian peculiar velocities, warm-up then a time average of theta = sum m |v - "
             "u_stream(y)|^2/(3 sum m), u_stream = gamma_dot (y - L/2) (docs/conventions.md); mean over independent "
             "replicas, standard error = replica scatter/sqrt(R); theta_lun for comparison (Lun 1984, measured "
             "restitution " + format_number(e_meas) + ")" +
                 std::string(sm ? ". SMOKE RUN (COHBENCH_REFERENCE_SMOKE=1): a plumbing check, not a reference" : ""));
  t.set_meta("inputs", "N = " + std::to_string(spec.particles) + ", eps_s = " + format_number(spec.solids_fraction) +
                           ", d = " + format_number(spec.diameter_m) + " m, rho = " + format_number(spec.density_kg_m3) +
                           " kg/m^3, E = " + format_number(spec.youngs_modulus_pa) + " Pa, nu = " +
                           format_number(spec.poisson_ratio) + ", e_int = " + format_number(spec.restitution) + ", " +
                           std::to_string(replicas) + " replicas (seeds derive_seed(" + std::to_string(kDefaultSeed) +
                           ", k))");
  if (sm) t.set_meta("smoke", "yes");
  const double tol = 3.0 * std::sqrt(2.0) * worst;
  t.add_column("shear_rate_1_s", "1/s");
  t.add_column("theta_m2_s2", "m^2/s^2", tol, 0.0);
  t.add_column("theta_stderr_m2_s2", "m^2/s^2", 1.0, 0.0);  // a standard error: compared loosely
  t.add_column("theta_lun_m2_s2", "m^2/s^2", 1e-12, 0.0);
  t.add_column("replicas", "-");
  t.add_column("relaxation_time_s", "s", 1e-12, 0.0);
  t.add_column("warmup_s", "s", 1e-12, 0.0);
  t.add_column("duration_s", "s", 1e-12, 0.0);
  for (const auto& r : rows) t.add_row(r);
  return t;
}
