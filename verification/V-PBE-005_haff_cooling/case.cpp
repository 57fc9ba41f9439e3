// V-PBE-005 — homogeneous cooling of one size (no gas, no gravity, no cohesion) against Haff's
// law theta(t) = theta_0/(1 + t/tau)^2, 1/tau = (2/3) sqrt(pi) (1 - e^2) g0 n d^2 sqrt(theta_0),
// which is what Eq. (21) with the IA dissipation N_11 (App. B) reduces to for equal masses
// (derivation in docs/theory-riser.md). The DEM issue checks the same law with particles.
//
// Run: cohbench verify --filter V-PBE-005
#include <cmath>

#include "continuum/riser_solver.h"
#include "core/constants.h"
#include "core/table.h"
#include "kinetic/radial_distribution.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::continuum;

namespace {
constexpr double kRelTol = 1e-7;  // stepper tolerance 1e-12 over t = 20 tau
}

COHBENCH_VERIFICATION_CASE(V_PBE_005, "V-PBE-005", "homogeneous cooling follows Haff's law") {
  CaseResult r;
  Table t;
  t.add_column("e", "-");
  t.add_column("t_over_tau", "-");
  t.add_column("theta_numeric_m2_s2", "m^2/s^2");
  t.add_column("theta_haff_m2_s2", "m^2/s^2");
  t.add_column("rel_error", "-");
  for (double e : {0.97, 0.8}) {
    RiserParams p;
    p.sizes = 1;
    p.eps_s = 0.05;
    p.e_int = e;
    p.gravity = 0;
    p.gas_drag = false;
    p.aggregation = p.breakage = false;
    p.initial_theta = 1e-3;
    const RiserRhs rhs(p, cohesionless_inputs(1, p.d1));
    const double n = rhs.primaries_per_volume();
    const double g0 = kinetic::lebowitz_g0({p.d1}, {p.eps_s}, 0, 0);
    const double inv_tau = (2.0 / 3.0) * std::sqrt(constants::kPi) * (1 - e * e) * g0 * n * p.d1 * p.d1 * std::sqrt(p.initial_theta);
    std::vector<double> z = rhs.initial_state();
    double tprev = 0, dt = 1e-6, worst = 0;
    for (double s : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
      const double tt = s / inv_tau;
      integrate_adaptive(rhs, Stepper::Dopri5, 1e-14, 1e-12, z, tprev, tt, dt);
      tprev = tt;
      const double num = rhs.primitives(z.data()).theta(0);
      const double ex = p.initial_theta / ((1 + s) * (1 + s));
      const double err = std::abs(num - ex) / ex;
      worst = std::max(worst, err);
      t.add_row({e, s, num, ex, err});
    }
    r.add(check_le("max rel. error theta(t) vs Haff, e = " + format_number(e), worst, kRelTol, "stepper tolerance 1e-12"));
  }
  t.stamp_provenance("cohbench verify --filter V-PBE-005");
  t.write(ctx.out_dir / "V-PBE-005.csv");
  r.csv_files.push_back(ctx.out_dir / "V-PBE-005.csv");
  return r;
}
