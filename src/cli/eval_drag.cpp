// `cohbench eval drag` — BSO/HKL gas-solid drag (App. A, ERRATA), at (phi, Re) or from a slip.
#include <cmath>

#include "cli/command.h"
#include "core/validate.h"
#include "kinetic/drag_bso.h"

namespace cohbench::cli {

COHBENCH_EVAL_MODEL(drag, "drag", "BSO/Hill-Koch-Ladd drag F(phi, Re), K_g,i (App. A, corrected)") {
  CommonFlags f;
  OptionParser p("cohbench eval drag --phi TOTAL_SOLIDS (--re RE | --eps-i E --d M --slip M_PER_S) [--json]",
                 "Benyahia-Syamlal-O'Brien extension of Hill-Koch-Ladd drag, Kellogg et al. 2023 App. A with\n"
                 "the ERRATA (F1 = sqrt(2/phi)/40, F2 numerator 17.89, radius-based Re with superficial slip).\n"
                 "phi is the total solids fraction. With --re: F and its pieces. With --eps-i --d --slip: also\n"
                 "Re = rho_g (1-phi)|slip| d/(2 mu_g) and K_volumetric = 18 mu_g (1-phi)^2 eps_i F/d^2 [kg/(m^3 s)],\n"
                 "using gas.density and gas.viscosity of the riser scene (--scene/--set to change).\n"
                 "F0 and F1 are null for phi <= 0.01 (not used there). F jumps at phi = 0.01 by design.",
                 f, kOptJson | kOptScene);
  double phi = NAN, re = NAN, eps_i = NAN, d = NAN, slip = NAN;
  p.options().add_options()("phi", po::value<double>(&phi)->value_name("TOTAL_SOLIDS"), "total solids fraction in [0, 1)")(
      "re", po::value<double>(&re)->value_name("RE"), "radius-based particle Reynolds number >= 0")(
      "eps-i", po::value<double>(&eps_i)->value_name("E"), "solids fraction of this size, <= phi")(
      "d", po::value<double>(&d)->value_name("M"), "particle (agglomerate) diameter [m]")(
      "slip", po::value<double>(&slip)->value_name("M_PER_S"), "|u_g - u_i| [m/s]");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (!vm.count("phi")) throw UsageError("eval drag needs --phi");
  const bool from_slip = vm.count("eps-i") || vm.count("d") || vm.count("slip");
  if (vm.count("re") && from_slip) throw UsageError("eval drag: give either --re or --eps-i/--d/--slip, not both");
  if (!vm.count("re") && !(vm.count("eps-i") && vm.count("d") && vm.count("slip")))
    throw UsageError("eval drag needs --re, or all of --eps-i, --d and --slip");
  // The ranges of kinetic::bso_drag / bso_reynolds / bso_volumetric_coefficient, named by option.
  require_in_range("--phi", phi, Range::closed_open(0.0, 1.0));
  if (vm.count("re")) require_in_range("--re", re, Range::non_negative());
  if (from_slip) {
    require_in_range("--eps-i", eps_i, Range::closed(0.0, phi));
    require_in_range("--d", d, Range::positive(), "m");
    require_in_range("--slip", slip, Range{}, "m/s");  // any finite slip (its magnitude enters Re)
  }
  Json j;
  // The scene is read (and --scene/--set checked) whichever form is used, as every eval model does.
  const scene::Scene sc = load_scene(f, scene::kRiserScene);
  const double rho_g = sc.real("gas.density"), mu_g = sc.real("gas.viscosity");
  if (from_slip) re = kinetic::bso_reynolds(rho_g, mu_g, phi, slip, d);
  const kinetic::BsoDrag r = kinetic::bso_drag(phi, re);
  j["F"] = r.F;
  j["F0"] = r.F0;  // null (NaN) where unused
  j["F1"] = r.F1;
  j["F2"] = r.F2;
  j["F3"] = r.F3;
  j["w"] = r.w;
  j["re_transition"] = r.re_transition;
  j["branch"] = kinetic::to_string(r.branch);
  j["phi"] = phi;
  if (from_slip) {
    j["re"] = re;
    j["K_volumetric"] = kinetic::bso_volumetric_coefficient(mu_g, phi, eps_i, d, r.F);
    j["particle_drag_coefficient_kg_s"] = kinetic::bso_particle_drag_coefficient(mu_g, phi, d, r.F);
    j["gas_density"] = rho_g;
    j["gas_viscosity"] = mu_g;
  } else {
    j["re"] = re;
  }
  require_finite_result(j, "eval drag", {"F0", "F1"});
  emit(j, f);
  return kExitOk;
}

}  // namespace cohbench::cli
