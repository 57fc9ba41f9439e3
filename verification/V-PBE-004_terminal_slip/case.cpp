// V-PBE-004 — single-size terminal slip: the steady state of the riser ODEs (S = 1, no
// cohesion) must satisfy the drag balance K_g(w) w = eps_s eps_g g (rho_s - rho_g) (Eq. 20 with
// dP/H = g (rho_s eps_s + rho_g eps_g)), solved independently by GSL Brent root finding on the
// slip w with K_g from the independently coded App. A (verification/references/app_a_drag.h, not
// the product's bso_drag, so a drag error does not cancel). eps_s brackets the drag branch switch at 0.01 (ERRATA): 0.01 exactly (dilute branch
// by Appendix A's "<= 0.01"), 0.01 (1 + 1e-9) (dense branch), and 0.0075, 0.0125.
//
// Run: cohbench verify --filter V-PBE-004
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>

#include "../references/app_a_drag.h"
#include "continuum/riser_solver.h"
#include "core/table.h"
#include "kinetic/drag_bso.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::continuum;

namespace {
constexpr double kRelTol = 1e-6;  // steady residual 1e-9 and stepper tolerance 1e-12

struct Balance {
  RiserParams p;
  double operator()(double w) const {
    const double d = p.d1;
    const double re = reference::app_a_reynolds(p.rho_g, p.mu_g, p.eps_s, w, d);
    const double F = reference::app_a_F(p.eps_s, re);
    const double K = reference::app_a_volumetric(p.mu_g, p.eps_s, p.eps_s, d, F);
    return K * w - p.eps_s * (1 - p.eps_s) * p.gravity * (p.rho_s - p.rho_g);
  }
};

double gsl_f(double w, void* par) { return (*static_cast<Balance*>(par))(w); }

double slip_root(const RiserParams& p) {
  Balance b{p};
  gsl_function f{&gsl_f, &b};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &f, 1e-6, 10.0);
  double w = 0;
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(s);
    w = gsl_root_fsolver_root(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-14) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  return w;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_PBE_004, "V-PBE-004", "single-size terminal slip equals the drag balance (both sides of phi = 0.01)") {
  CaseResult r;
  Table t;
  t.add_column("eps_s", "-");
  t.add_column("slip_ode_m_s", "m/s");
  t.add_column("slip_root_m_s", "m/s");
  t.add_column("rel_error", "-");
  t.add_column("branch", "-");
  std::vector<double> slips;
  for (double eps : {0.0075, 0.01, 0.01 * (1 + 1e-9), 0.0125}) {
    RiserParams p;
    p.sizes = 1;
    p.eps_s = eps;
    p.aggregation = p.breakage = false;
    // One size has no generation: with dissipation theta cools for ever (Haff), never steady.
    // The slip does not depend on theta, so collisional energy exchange is switched off here.
    p.collisional_energy = false;
    p.abs_tol = p.rel_tol = 1e-12;
    p.steady_tol = 1e-9;
    const RiserRhs rhs(p, cohesionless_inputs(1, p.d1));
    const RiserResult res = solve_transient(rhs);
    const double w_ode = res.u_gas - res.u(0);
    const double w_root = slip_root(p);
    const auto br = kinetic::bso_drag(eps, kinetic::bso_reynolds(p.rho_g, p.mu_g, eps, w_root, p.d1)).branch;
    slips.push_back(w_ode);
    t.add_text_row({format_number(eps), format_number(w_ode), format_number(w_root),
                    format_number(std::abs(w_ode - w_root) / w_root), kinetic::to_string(br)});
    r.add(check_rel("slip u_g - u_1 at eps_s = " + format_number(eps) + " (" + kinetic::to_string(br) + ")", w_ode, w_root,
                    kRelTol, 0, "steady residual 1e-9, stepper tolerance 1e-12"));
  }
  // The branch switch at 0.01 is a jump of the drag law (ERRATA); report and pin it.
  const double jump = (slips[2] - slips[1]) / slips[1];
  r.notes.push_back("relative slip jump across phi = 0.01: " + format_number(jump));
  r.add(check_ge("slip jump across phi = 0.01 is resolved (|jump| > 1e-3)", std::abs(jump), 1e-3,
                 "F is discontinuous at phi = 0.01 by construction (App. A); the ODE must see both branches"));
  t.stamp_provenance("cohbench verify --filter V-PBE-004");
  t.write(ctx.out_dir / "V-PBE-004.csv");
  r.csv_files.push_back(ctx.out_dir / "V-PBE-004.csv");
  return r;
}
