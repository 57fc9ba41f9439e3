// Reference generator "scene-derived": quantities derived from the embedded scenes' parameters.
// Regenerate with: cohbench reference regenerate --only '^scene-derived$'
#include <cmath>

#include "core/constants.h"
#include "scene/scene.h"
#include "scene_derived.h"
#include "verify/reference.h"

namespace cohbench::verify {

Table scene_derived_table() {
  using constants::kPi;
  const auto shear = scene::Scene::embedded(scene::kShearScene);
  const auto riser = scene::Scene::embedded(scene::kRiserScene);
  Table t;
  t.set_meta("description", "derived scene quantities: particle mass, asperity radius (Table 2), Laplace pressure (Eq. 4), box sizes");
  {
    std::string in = "the embedded scenes (`cohbench scene show NAME`): oscillating-shear";
    bool first = true;
    for (const char* k : {"particle.diameter", "particle.density", "cohesion.asperity_wavelength",
                          "cohesion.asperity_constant", "cohesion.asperity_rms", "cohesion.liquid_molar_density",
                          "cohesion.gas_constant", "cohesion.temperature", "cohesion.relative_humidity",
                          "cohesion.surface_tension", "dem.box_length_over_diameter"}) {
      in += std::string(first ? " " : ", ") + k + " = " + format_number(shear.real(k));
      first = false;
    }
    in += ", dem.particles = " + std::to_string(shear.integer("dem.particles")) + "; riser riser.width = " +
          format_number(riser.real("riser.width")) + ", riser.height = " + format_number(riser.real("riser.height")) +
          ", riser.solids_fraction_sweep =";
    for (double eps : riser.reals("riser.solids_fraction_sweep")) in += " " + format_number(eps);
    in += " (SI units)";
    t.set_meta("inputs", in);
  }
  t.add_column("quantity", "-");
  t.add_column("value", "SI (see unit column)", 1e-12, 0.0);
  t.add_column("unit", "-");
  auto row = [&t](const std::string& name, double v, const std::string& unit) {
    t.add_text_row({name, format_number(v), unit});
  };
  const double d = shear.real("particle.diameter");
  const double rho = shear.real("particle.density");
  row("particle_mass", rho * kPi * d * d * d / 6.0, "kg");
  // Table 2: r_s = lambda_s^2 / (32 k1 rms_s)
  const double lam = shear.real("cohesion.asperity_wavelength");
  row("asperity_radius", lam * lam / (32.0 * shear.real("cohesion.asperity_constant") * shear.real("cohesion.asperity_rms")), "m");
  // Eq. 4: dp = -rho_l R_g T ln(RH)
  const double dp = -shear.real("cohesion.liquid_molar_density") * shear.real("cohesion.gas_constant") *
                    shear.real("cohesion.temperature") * std::log(shear.real("cohesion.relative_humidity"));
  row("laplace_pressure", dp, "Pa");
  row("kelvin_radius", shear.real("cohesion.surface_tension") / dp, "m");
  const double box = shear.real("dem.box_length_over_diameter") * d;
  row("shear_box_length", box, "m");
  row("shear_box_solids_fraction",
      static_cast<double>(shear.integer("dem.particles")) * kPi * d * d * d / 6.0 / (box * box * box), "-");
  const double w = riser.real("riser.width"), h = riser.real("riser.height");
  row("riser_volume", w * w * h, "m^3");
  for (double eps : riser.reals("riser.solids_fraction_sweep"))
    row("riser_particles_at_eps_" + format_number(eps), eps * w * w * h / (kPi * d * d * d / 6.0), "-");
  return t;
}

}  // namespace cohbench::verify

COHBENCH_REFERENCE(scene_derived, "scene-derived",
                   "quantities derived from the embedded scenes (mass, r_s, Eq. 4 pressure, box sizes)") {
  return cohbench::verify::scene_derived_table();
}
