// Reference generators "capillary-bridge-force" and "capillary-rupture-energy": the exact
// capillary-bridge model of src/cohesion/capillary_bridge.h (Eqs. 2-7, Table 1, Table 2; ERRATA
// reading R_o = r_s) — the same CapillaryBridge the DEM's force table, V-COH-001 and
// `cohbench eval capillary` are built from.
//
// Tolerances (a closed-form model solved by root finding, docs/check-your-implementation.md):
//   beta is found by GSL Brent to 1e-15 relative, but near rupture D(beta) is flat, so the
//   geometry's sensitivity to rounding in D grows as (1 - D/D_r)^(-1/2). Measured with the
//   independent stdlib-Python model docs/examples/capillary_bridge.py (golden section for D_r,
//   bisection for beta, a cancellation-free quadratic): agreement to < 1e-11 up to
//   1 - D/D_r = 1e-5, 9e-11 at 1e-6, 4e-10 at 1e-7 and 9e-10 at 1e-8 (the closest row). rel_tol
//   1e-8 is 10x that, and still catches any misread equation (those change F by percents). W is
//   a GSL QAG integral to 1e-10 relative: rel_tol 1e-8.
//
// Regenerate: cohbench reference regenerate --only '^capillary-(bridge-force|rupture-energy)$'
#include <cmath>
#include <limits>
#include <vector>

#include "cohesion/capillary_bridge.h"
#include "core/validate.h"
#include "scene/scene.h"
#include "verify/reference.h"

using namespace cohbench;

namespace {
constexpr double kGeomRelTol = 1e-8;   // see the file comment
constexpr double kEnergyRelTol = 1e-8; // QAG to 1e-10, factor 100

cohesion::CapillaryParams table1_params() {
  return cohesion::capillary_params(scene::Scene::embedded(scene::kShearScene));
}

std::string params_text(const cohesion::CapillaryParams& p) {
  return "sigma = " + format_number(p.surface_tension) + " N/m, T = " + format_number(p.temperature) +
         " K, rho_l = " + format_number(p.liquid_molar_density) + " mol/m^3, R_g = " + format_number(p.gas_constant) +
         " J/(mol K), lambda_s = " + format_number(p.asperity_wavelength) + " m, rms_s = " +
         format_number(p.asperity_rms) + " m, k1 = " + format_number(p.asperity_constant) + ", D_min = " +
         format_number(p.min_separation) + " m, R_o = r_s (asperity reading, ERRATA)";
}
}  // namespace

COHBENCH_REFERENCE(capillary_bridge_force, "capillary-bridge-force",
                   "capillary bridge F, beta, a1, a2 on a D grid through rupture (dense near D_r), Table 1 at RH = 0.1 "
                   "(Eqs. 2-7)") {
  const auto p = table1_params();
  const cohesion::CapillaryBridge b(p);
  const double dmin = b.min_separation(), dr = b.rupture_distance();
  Table t;
  t.set_meta("description",
             "exact capillary bridge (Kellogg2023 Eqs. 2-7, Table 2 r_s) at the Table 1 inputs, RH = " +
                 format_number(p.relative_humidity) + "; region 'plateau' for D < D_min: F = F(D_min) (Eq. 3; geometry "
                 "columns nan); 'bridge' for D_min <= D < D_r; 'ruptured' for D > D_r: F = 0 (geometry nan). F is the magnitude of the attractive force.");
  t.set_meta("inputs", params_text(p) + ", RH = " + format_number(p.relative_humidity));
  t.set_meta("asperity_radius_m", format_number(b.asperity_radius()));
  t.set_meta("laplace_pressure_pa", format_number(b.laplace_pressure()));
  t.set_meta("rupture_distance_m", format_number(dr));
  t.add_column("D_m", "m");
  t.add_column("D_over_D_r", "-");
  t.add_column("region", "-");
  t.add_column("F_N", "N", kGeomRelTol, 0.0);
  t.add_column("beta_rad", "rad", kGeomRelTol, 0.0);
  t.add_column("a1_m", "m", kGeomRelTol, 0.0);
  t.add_column("a2_m", "m", kGeomRelTol, 0.0);
  std::vector<double> ds = {-2e-9, -0.5e-9, 0.0, 0.5 * dmin};
  // Bridge region: 40 points uniform in u in [0, 1), D = D_min + (D_r - D_min)(1 - (1 - u)^2), dense
  // near D_r, then 1 - D/D_r = 1e-3 ... 1e-8; beyond rupture two points. D_r itself is not a row
  // (a knife edge: an implementation whose D_r is one ulp smaller would call it ruptured); the
  // rupture geometry is in capillary-rupture-energy.
  const int n = 40;
  for (int k = 0; k < n; ++k) {
    const double u = static_cast<double>(k) / n;
    ds.push_back(dmin + (dr - dmin) * (1.0 - (1.0 - u) * (1.0 - u)));
  }
  for (int e = 3; e <= 8; ++e) ds.push_back(dr * (1.0 - std::pow(10.0, -e)));
  ds.push_back(dr * (1.0 + 1e-6));
  ds.push_back(1.5 * dr);
  std::sort(ds.begin(), ds.end());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double d : ds) {
    std::string region;
    double beta = nan, a1 = nan, a2 = nan;
    if (d < dmin) {
      region = "plateau";
    } else if (d > dr) {
      region = "ruptured";
    } else {
      region = "bridge";
      const auto g = b.solve(d);
      beta = g.beta, a1 = g.a1, a2 = g.a2;
    }
    t.add_text_row({format_number(d), format_number(d / dr), region, format_number(b.force(d)), format_number(beta),
                    format_number(a1), format_number(a2)});
  }
  return t;
}

COHBENCH_REFERENCE(capillary_rupture_energy, "capillary-rupture-energy",
                   "capillary bridge rupture distance D_r, rupture geometry and cohesive energy W at several RH "
                   "(Eqs. 2-7)") {
  auto p = table1_params();
  Table t;
  t.set_meta("description",
             "exact capillary bridge (Kellogg2023 Eqs. 2-7) versus relative humidity: Laplace pressure (Eq. 4), Kelvin "
             "radius sigma/dp, rupture distance D_r (maximum of D(beta)), the rupture geometry, F(D_min) (Eq. 3 "
             "plateau) and W = integral of F from D_min to D_r");
  t.set_meta("inputs", params_text(p));
  t.add_column("RH", "-");
  t.add_column("laplace_pressure_Pa", "Pa", kGeomRelTol, 0.0);
  t.add_column("kelvin_radius_m", "m", kGeomRelTol, 0.0);
  t.add_column("D_r_m", "m", kGeomRelTol, 0.0);
  t.add_column("beta_r_rad", "rad", kGeomRelTol, 0.0);
  t.add_column("F_D_r_N", "N", kGeomRelTol, 0.0);
  t.add_column("F_D_min_N", "N", kGeomRelTol, 0.0);
  t.add_column("W_J", "J", kEnergyRelTol, 0.0);
  for (double rh : {0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9}) {
    p.relative_humidity = rh;
    const cohesion::CapillaryBridge b(p);
    const auto& g = b.rupture_geometry();
    t.add_row({rh, b.laplace_pressure(), cohesion::kelvin_radius(p), b.rupture_distance(), g.beta, g.force,
               b.force(b.min_separation()), b.cohesive_energy()});
  }
  return t;
}
