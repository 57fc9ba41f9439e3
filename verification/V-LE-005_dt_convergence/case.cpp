// V-LE-005 — time-step convergence, both integrators: (1) head-on restitution against dt
// (deterministic), (2) steady-shear granular temperature and collision rate against dt, from
// independent paired replicas: the shift must lie between none and the shift that the measured
// restitution e(dt) predicts through Lun et al. (1984), within a family-wise 1e-3 false-alarm
// tolerance, (3) elastic-gas energy error against dt.
//
// Run: cohbench verify --filter V-LE-005
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gsl/gsl_cdf.h>

#include "core/rng.h"
#include "core/table.h"
#include "dem/gas_runs.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kRestitutionTol = 1e-3;  // |e(t_c/20) - e(t_c/640)|: contact resolved (README)
// Family-wise false-alarm probability of the statistical checks of one run of this case (all
// integrators, levels and quantities together, Bonferroni): a correct engine fails it with
// probability <= kFamilyAlpha whatever the seed.
constexpr double kFamilyAlpha = 1e-3;

struct Level {
  double spc = 0;  // steps per contact time
  double e = 0;    // measured restitution at 0.1 m/s
  std::vector<double> theta, rate;  // per replica [m^2/s^2], [1/(particle s)]
};

double mean_of(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

// Ratio estimator Q = mean(a)/mean(b) over paired replicas and its standard error (delta method:
// the sample standard deviation of a_k - Q b_k over sqrt(R) mean(b)).
void paired_ratio(const std::vector<double>& a, const std::vector<double>& b, double& q, double& se) {
  const double ma = mean_of(a), mb = mean_of(b);
  q = ma / mb;
  double ss = 0;
  for (std::size_t k = 0; k < a.size(); ++k) ss += std::pow(a[k] - q * b[k], 2);
  const double r = static_cast<double>(a.size());
  se = std::sqrt(ss / (r - 1.0)) / (std::sqrt(r) * mb);
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_LE_005, "V-LE-005", "dt convergence of restitution, T and collision rate, both integrators") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  const bool full = ctx.depth == Depth::Full;
  const int replicas = quick ? 16 : 24;
  Table t;
  t.add_column("integrator", "-");
  t.add_column("steps_per_contact", "-");
  t.add_column("restitution", "-");
  t.add_column("theta_m2_s2", "m^2/s^2");
  t.add_column("theta_ratio", "-");
  t.add_column("theta_ratio_stderr", "-");
  t.add_column("theta_ratio_predicted", "-");
  t.add_column("collisions_per_particle_s", "1/s");
  t.add_column("rate_ratio", "-");
  t.add_column("rate_ratio_stderr", "-");
  t.add_column("rate_ratio_predicted", "-");
  const std::vector<double> spcs = {10.0, 20.0, 50.0};  // the last is the reference level
  // 2 integrators x 2 coarse levels x 2 quantities, two-sided; Student t with R - 1 dof.
  const double n_checks = 2.0 * static_cast<double>(spcs.size() - 1) * 2.0;
  const double k_sigma = gsl_cdf_tdist_Qinv(kFamilyAlpha / (2.0 * n_checks), replicas - 1.0);
  for (auto integ : {dem::Integrator::SemiImplicitEuler, dem::Integrator::VelocityVerlet}) {
    dem::GasRunSpec spec;
    spec.particles = full ? 471 : 200;
    spec.restitution = 0.97;
    spec.integrator = integ;
    spec.shear_rate_1_s = 200.0;
    spec.threads = ctx.threads;
    spec.steps_per_contact_time = 640.0;
    const double e_ref = dem::measured_restitution(spec, 0.1);
    const double th = dem::lun_simple_shear_theta(e_ref, spec.solids_fraction, spec.diameter_m, spec.shear_rate_1_s);
    const double tau = 1.0 / (dem::haff_cooling_constant(e_ref, spec.solids_fraction, spec.diameter_m) * std::sqrt(th));
    spec.theta0_m2_s2 = th;
    spec.warmup_s = (quick ? 0.2 : (full ? 1.0 : 0.5)) * tau;
    spec.duration_s = (quick ? 0.4 : (full ? 2.0 : 1.0)) * tau;
    std::vector<Level> lv(spcs.size());
    for (std::size_t l = 0; l < spcs.size(); ++l) {
      lv[l].spc = spcs[l];
      spec.steps_per_contact_time = spcs[l];
      lv[l].e = dem::measured_restitution(spec, 0.1);
    }
    // Replica k starts from the same initial state at every dt (common random numbers): the
    // paired differences then carry less noise, and their scatter over k is the honest error.
    for (int k = 0; k < replicas; ++k) {
      spec.seed = derive_seed(ctx.seed, static_cast<std::uint64_t>(k));
      for (auto& L : lv) {
        spec.steps_per_contact_time = L.spc;
        const auto g = dem::run_gas(spec, ctx.progress);
        L.theta.push_back(g.mean_theta_m2_s2);
        L.rate.push_back(2.0 * g.collisions_total / (spec.particles * g.t_s.back()));
      }
    }
    const std::string name = dem::integrator_name(integ);
    r.add(check_abs(name + ": restitution at t_c/20 vs t_c/640", lv[1].e, e_ref, kRestitutionTol,
                    "a contact resolved by 20 steps: restitution error O(1e-4) (README table)"));
    const Level& fine = lv.back();
    const double th_fine_lun = dem::lun_simple_shear_theta(fine.e, spec.solids_fraction, spec.diameter_m, spec.shear_rate_1_s);
    for (std::size_t l = 0; l < lv.size(); ++l) {
      const Level& L = lv[l];
      double qt = 1, set = 0, qr = 1, ser = 0;
      // Prediction: dt changes theta only through e(dt) (Lun: theta ~ f2/f5(e)); Eq. (17) gives
      // the collision rate ~ sqrt(theta) at fixed eps_s.
      const double pt = dem::lun_simple_shear_theta(L.e, spec.solids_fraction, spec.diameter_m, spec.shear_rate_1_s) / th_fine_lun;
      const double pr = std::sqrt(pt);
      if (l + 1 < lv.size()) {
        paired_ratio(L.theta, fine.theta, qt, set);
        paired_ratio(L.rate, fine.rate, qr, ser);
        const std::string lvl = "t_c/" + std::to_string(static_cast<int>(L.spc));
        const std::string why = "paired independent replicas (R = " + std::to_string(replicas) + "); tolerance = " +
                                std::to_string(k_sigma).substr(0, 4) + " x stderr, the Student-t quantile for a family-wise "
                                "false-alarm probability of 1e-3 over the case's 8 statistical checks";
        // The dt bias must lie in the band between no shift (1) and the shift the restitution
        // error alone predicts (p), within the statistical tolerance: the error is the ratio's
        // distance from that band (0 inside it).
        auto band_distance = [](double q, double p) { return std::max({0.0, std::min(1.0, p) - q, q - std::max(1.0, p)}); };
        r.add(check_le(name + ": theta(" + lvl + ")/theta(t_c/50) = " + std::to_string(qt).substr(0, 6) +
                           ": distance from the band [1, e(dt) prediction " + std::to_string(pt).substr(0, 6) + "]",
                       band_distance(qt, pt), k_sigma * set, why));
        r.add(check_le(name + ": collision rate(" + lvl + ")/rate(t_c/50) = " + std::to_string(qr).substr(0, 6) +
                           ": distance from the band [1, prediction " + std::to_string(pr).substr(0, 6) + "]",
                       band_distance(qr, pr), k_sigma * ser, why));
        r.notes.push_back(name + " " + lvl + ": theta ratio " + std::to_string(qt) + " +- " + std::to_string(set) +
                          " (predicted " + std::to_string(pt) + "), collision-rate ratio " + std::to_string(qr) + " +- " +
                          std::to_string(ser) + " (predicted " + std::to_string(pr) + ")");
      }
      t.add_text_row({name, std::to_string(L.spc), std::to_string(L.e), std::to_string(mean_of(L.theta)),
                      std::to_string(qt), std::to_string(set), std::to_string(pt), std::to_string(mean_of(L.rate)),
                      std::to_string(qr), std::to_string(ser), std::to_string(pr)});
    }
    // Deterministic: elastic-gas energy error over a short run from one initial state must fall
    // as dt falls (semi-implicit Euler / Verlet: O(dt) per contact, bounded).
    std::vector<double> de;
    for (double spc : spcs) {
      dem::GasRunSpec el = spec;
      el.seed = ctx.seed;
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
    r.notes.push_back(name + ": e(t_c/640) = " + std::to_string(e_ref) + "; e(t_c/10, /20, /50) = " + std::to_string(lv[0].e) +
                      ", " + std::to_string(lv[1].e) + ", " + std::to_string(lv[2].e));
  }
  t.stamp_provenance("cohbench verify --filter V-LE-005");
  const auto path = ctx.out_dir / "V-LE-005.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
