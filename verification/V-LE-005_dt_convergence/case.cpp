// V-LE-005 — time-step convergence, both integrators: (1) head-on restitution against dt
// (deterministic), (2) steady-shear granular temperature and collision rate against dt
// (reported with their statistical errors), (3) elastic-gas energy error against dt.
//
// Run: cohbench verify --filter V-LE-005
#include <cmath>

#include "core/table.h"
#include "dem/gas_runs.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kRestitutionTol = 1e-3;  // |e(t_c/20) - e(t_c/640)|: contact resolved (README)
}  // namespace

COHBENCH_VERIFICATION_CASE(V_LE_005, "V-LE-005", "dt convergence of restitution, T and collision rate, both integrators") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  Table t;
  t.add_column("integrator", "-");
  t.add_column("steps_per_contact", "-");
  t.add_column("restitution", "-");
  t.add_column("theta_m2_s2", "m^2/s^2");
  t.add_column("theta_stderr_m2_s2", "m^2/s^2");
  t.add_column("collisions_per_particle_s", "1/s");
  t.add_column("collision_stderr", "1/s");
  const std::vector<double> spcs = {10.0, 20.0, 50.0};
  for (auto integ : {dem::Integrator::SemiImplicitEuler, dem::Integrator::VelocityVerlet}) {
    dem::GasRunSpec spec;
    spec.particles = ctx.depth == Depth::Full ? 471 : 200;
    spec.restitution = 0.97;
    spec.integrator = integ;
    spec.shear_rate_1_s = 200.0;
    spec.seed = ctx.seed;
    spec.threads = ctx.threads;
    spec.steps_per_contact_time = 640.0;
    const double e_ref = dem::measured_restitution(spec, 0.1);
    const double th = dem::lun_simple_shear_theta(e_ref, spec.solids_fraction, spec.diameter_m, spec.shear_rate_1_s);
    const double tau = 1.0 / (dem::haff_cooling_constant(e_ref, spec.solids_fraction, spec.diameter_m) * std::sqrt(th));
    spec.theta0_m2_s2 = th;
    spec.warmup_s = (quick ? 0.25 : (ctx.depth == Depth::Full ? 2.0 : 1.0)) * tau;
    spec.duration_s = (quick ? 0.5 : (ctx.depth == Depth::Full ? 4.0 : 2.0)) * tau;
    std::vector<dem::GasRunResult> runs;
    std::vector<double> es;
    for (double spc : spcs) {
      spec.steps_per_contact_time = spc;
      es.push_back(dem::measured_restitution(spec, 0.1));
      runs.push_back(dem::run_gas(spec, ctx.progress));
    }
    const std::string name = dem::integrator_name(integ);
    r.add(check_abs(name + ": restitution at t_c/20 vs t_c/640", es[1], e_ref, kRestitutionTol,
                    "a contact resolved by 20 steps: restitution error O(1e-4) (README table)"));
    const auto& fine = runs.back();
    const double n = spec.particles;
    auto rate_pp = [n](const dem::GasRunResult& g) { return 2.0 * g.collisions_total / (n * g.t_s.back()); };
    // theta and the collision rate against dt are reported, not checked: the block error of a
    // run over a few relaxation times is correlated and underestimates the noise, and at 3 such
    // errors the comparison failed in both directions for different seeds (README, known issue).
    for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
      const auto& g = runs[k];
      r.notes.push_back(name + ": theta(t_c/" + std::to_string(static_cast<int>(spcs[k])) + ") / theta(t_c/50) = " +
                        std::to_string(g.mean_theta_m2_s2 / fine.mean_theta_m2_s2) + ", collision rate ratio " +
                        std::to_string(rate_pp(g) / rate_pp(fine)) + " (reported)");
    }
    // Deterministic: elastic-gas energy error over a short run from one initial state must fall
    // as dt falls (semi-implicit Euler / Verlet: O(dt) per contact, bounded).
    std::vector<double> de;
    for (double spc : spcs) {
      dem::GasRunSpec el = spec;
      el.restitution = 1.0;
      el.shear_rate_1_s = 0.0;
      el.theta0_m2_s2 = 1e-2;
      el.warmup_s = 0.0;
      el.duration_s = 0.002;
      el.steps_per_contact_time = spc;
      de.push_back(dem::run_gas(el).max_energy_deviation_rel);
    }
    r.add(check_true(name + ": elastic-gas max |dE|/E falls with dt (" + std::to_string(de[0]) + ", " +
                         std::to_string(de[1]) + ", " + std::to_string(de[2]) + " at t_c/10, /20, /50)",
                     de[0] > de[1] && de[1] > de[2], "energy error of a resolved contact is O(dt)"));
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto& g = runs[k];
      const double rc = rate_pp(g);
      t.add_text_row({name, std::to_string(spcs[k]), std::to_string(es[k]), std::to_string(g.mean_theta_m2_s2),
                      std::to_string(g.stderr_theta_m2_s2), std::to_string(rc),
                      std::to_string(rc / std::sqrt(g.collisions_total))});
    }
    r.notes.push_back(name + ": e(t_c/640) = " + std::to_string(e_ref) + "; e(t_c/10, /20, /50) = " + std::to_string(es[0]) +
                      ", " + std::to_string(es[1]) + ", " + std::to_string(es[2]));
  }
  t.stamp_provenance("cohbench verify --filter V-LE-005");
  const auto path = ctx.out_dir / "V-LE-005.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
