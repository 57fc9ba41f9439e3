// V-COH-002 — capillary surrogates: sqrt-chebyshev converges geometrically with the degree, the
// paper's quintic misses the sqrt(D_r - D) fall (measured), and the critical sticking velocity of
// a head-on collision is the same with the default surrogate as with the exact law.
//
// Run: cohbench verify --filter V-COH-002
#include <cmath>
#include <memory>
#include <string>

#include "cohesion/capillary_surrogates.h"
#include "contact/binary_collision.h"
#include "core/table.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {
constexpr double kDefaultMaxRelTol = 1e-6;  // degree-12 sqrt-chebyshev; floor of the exact solve ~3e-8
constexpr double kEnergyTol = 1e-9;         // degree-12 interpolant integrated by QAG
constexpr double kVcritTol = 1e-4;          // bisection to 1e-6 plus surrogate error 1e-7

double max_rel_error(const cohesion::CapillaryForceTable& t, const cohesion::CapillaryBridge& ex, int n) {
  double w = 0;
  for (int i = 0; i <= n; ++i) {
    const double d = ex.min_separation() + (ex.rupture_distance() - ex.min_separation()) * i / n;
    w = std::max(w, std::abs(t.force(d) / ex.force(d) - 1));
  }
  return w;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_COH_002, "V-COH-002", "capillary surrogates: accuracy, convergence, v_crit unchanged") {
  CaseResult r;
  const auto sc = scene::Scene::embedded(scene::kShearScene);
  auto ex = std::make_shared<const cohesion::CapillaryBridge>(cohesion::capillary_params(sc));
  const int n = ctx.depth == Depth::Quick ? 400 : 4000;
  Table t;
  t.add_column("kind", "-");
  t.add_column("order", "-");
  t.add_column("max_rel_error", "-");
  t.add_column("energy_rel_error", "-");
  const double w = ex->cohesive_energy();
  auto row = [&](cohesion::SurrogateKind k, int order) {
    const auto tab = cohesion::CapillaryForceTable::build(ex, k, order);
    const double e = max_rel_error(tab, *ex, n), ew = std::abs(tab.cohesive_energy() / w - 1);
    t.add_text_row({cohesion::surrogate_kind_name(k), std::to_string(tab.order()), format_number(e), format_number(ew)});
    return std::pair{e, ew};
  };
  const auto [poly_e, poly_w] = row(cohesion::SurrogateKind::Polynomial5, 5);
  double e4 = 0, e8 = 0;
  for (int o : {4, 6, 8, 10, 12, 16}) {
    const auto [e, ew] = row(cohesion::SurrogateKind::SqrtChebyshev, o);
    if (o == 4) e4 = e;
    if (o == 8) e8 = e;
    if (o == cohesion::kDefaultChebyshevOrder) {
      r.add(check_le("default sqrt-chebyshev max rel. error on [D_min, D_r]", e, kDefaultMaxRelTol, "degree 12, analytic in sqrt(D_r - D)"));
      r.add(check_le("default sqrt-chebyshev cohesive-energy rel. error", ew, kEnergyTol, "spectral interpolant"));
    }
  }
  r.add(check_le("geometric convergence: err(8)/err(4)", e8 / e4, 1e-2, "analytic G(s): error falls >= 10x per 2 degrees"));
  r.notes.push_back("paper polynomial5: max rel. error " + format_number(poly_e) + " (at rupture), energy error " + format_number(poly_w));
  r.add(check_ge("polynomial5 misses the rupture (documented limitation)", poly_e, 0.05, "a quintic cannot follow sqrt(D_r - D)"));
  // v_crit with the default surrogate vs the exact law (adaptive integrator).
  contact::CollisionSetup s;
  s.pair = contact::primary_pair(contact::contact_params(sc));
  s.impact_speed = 3e-3;
  s.rel_tol = 1e-9;
  const auto def = cohesion::CapillaryForceTable::build(ex, cohesion::SurrogateKind::SqrtChebyshev);
  const auto exact = cohesion::CapillaryForceTable::build(ex, cohesion::SurrogateKind::Exact);
  const auto poly = cohesion::CapillaryForceTable::build(ex, cohesion::SurrogateKind::Polynomial5);
  const double tol = ctx.depth == Depth::Quick ? 1e-5 : 1e-6;
  s.cohesion = &def;
  const double vc_def = contact::find_critical_velocity(s, tol).critical_velocity;
  s.cohesion = &exact;
  const double vc_ex = contact::find_critical_velocity(s, tol).critical_velocity;
  s.cohesion = &poly;
  const double vc_poly = contact::find_critical_velocity(s, tol).critical_velocity;
  r.add(check_rel("v_crit: sqrt-chebyshev vs exact", vc_def, vc_ex, kVcritTol, 0, "bisection + surrogate error"));
  r.notes.push_back("v_crit exact " + format_number(vc_ex) + " m/s, polynomial5 " + format_number(vc_poly) +
                    " m/s (rel. diff " + format_number(vc_poly / vc_ex - 1) + ")");
  t.stamp_provenance("cohbench verify --filter V-COH-002");
  t.write(ctx.out_dir / "V-COH-002.csv");
  r.csv_files.push_back(ctx.out_dir / "V-COH-002.csv");
  return r;
}
