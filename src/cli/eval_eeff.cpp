// `cohbench eval eeff` — impact-averaged effective restitution <e_eff> (Eqs. 22-26).
#include <cmath>

#include "cli/command.h"
#include "core/validate.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/effective_restitution.h"

namespace cohbench::cli {

COHBENCH_EVAL_MODEL(eeff, "eeff", "mean effective restitution <e_eff> (Eqs. 22-26; closed form + quadrature)") {
  CommonFlags f;
  OptionParser p("cohbench eval eeff --v-crit V --theta-i T --theta-j T --e-int E [--dof-i 3 --dof-j 3] [--v-crit-11 V] [--json]",
                 "<e_eff> = e_int z e^z [K1(z) - K0(z)], z = v_c^2/(4 sigma2) (pair reading of Eq. 22's lower\n"
                 "limit), checked against GSL adaptive quadrature. With the scene key\n"
                 "closures.eeff_lower_limit=singlet, Eq. 22 integrates from --v-crit-11 (v_a,crit,1,1) instead.\n"
                 "theta = T/m in m^2/s^2, speeds in m/s.",
                 f, kOptJson | kOptScene);
  double v = NAN, ti = NAN, tj = NAN, e = NAN, dof_i = 3, dof_j = 3, v11 = NAN;
  p.options().add_options()("v-crit", po::value<double>(&v)->value_name("V"), "v_a,crit,i,j [m/s]")(
      "theta-i", po::value<double>(&ti)->value_name("T"), "theta_i [m^2/s^2]")(
      "theta-j", po::value<double>(&tj)->value_name("T"), "theta_j [m^2/s^2]")(
      "e-int", po::value<double>(&e)->value_name("E"), "intrinsic restitution in [0, 1]")(
      "dof-i", po::value<double>(&dof_i)->value_name("N"), "degrees of freedom of size i (default 3)")(
      "dof-j", po::value<double>(&dof_j)->value_name("N"), "degrees of freedom of size j (default 3)")(
      "v-crit-11", po::value<double>(&v11)->value_name("V"), "v_a,crit,1,1 [m/s] for the singlet reading");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (!vm.count("v-crit") || !vm.count("theta-i") || !vm.count("theta-j") || !vm.count("e-int"))
    throw UsageError("eval eeff needs --v-crit, --theta-i, --theta-j and --e-int");
  require_in_range("--v-crit", v, Range::non_negative(), "m/s");
  require_pair_theta_options(ti, tj, dof_i, dof_j);
  require_in_range("--e-int", e, Range::closed(0.0, 1.0));
  if (vm.count("v-crit-11")) require_in_range("--v-crit-11", v11, Range::non_negative(), "m/s");
  const scene::Scene sc = load_scene(f, scene::kRiserScene);
  const auto reading = kinetic::parse_eeff_lower_limit(sc.choice("closures.eeff_lower_limit"));
  double lower = v;
  if (reading == kinetic::EeffLowerLimit::Singlet) {
    if (!vm.count("v-crit-11"))
      throw UsageError("closures.eeff_lower_limit=singlet needs --v-crit-11 (v_a,crit,1,1 in m/s)");
    lower = v11;
  }
  const double s2 = kinetic::relative_velocity_variance(ti, dof_i, tj, dof_j);
  double err = 0;
  const double quad = kinetic::mean_e_eff_quadrature(v, s2, e, lower, &err);
  Json j{{"e_eff_mean", kinetic::mean_e_eff(v, s2, e, lower)},
         {"z", kinetic::eeff_z(v, s2)},
         {"sigma2", s2},
         {"lower_limit", reading == kinetic::EeffLowerLimit::Pair ? "pair" : "singlet"},
         {"lower_limit_m_s", lower},
         {"e_eff_mean_quadrature", quad},
         {"quadrature_abs_err", err}};
  require_finite_result(j, "eval eeff");
  emit(j, f);
  return kExitOk;
}

}  // namespace cohbench::cli
