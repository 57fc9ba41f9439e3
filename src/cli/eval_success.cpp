// `cohbench eval success` — success factors of agglomeration and breakage (Eqs. 18-19).
#include <cmath>

#include "cli/command.h"
#include "core/validate.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/success_factors.h"

namespace cohbench::cli {

COHBENCH_EVAL_MODEL(success, "success", "success factors psi_a, psi_b of Eqs. 18-19 (log space)") {
  CommonFlags f;
  OptionParser p("cohbench eval success --v-crit M_PER_S --theta-i M2_PER_S2 --theta-j M2_PER_S2 [--dof-i 3 --dof-j 3] [--json]",
                 "sigma2 = 3 theta_i/dof_i + 3 theta_j/dof_j (theta = T/m). psi_a = 1 - exp(-v^2/(2 sigma2)) with\n"
                 "v-crit as the agglomeration threshold (Eq. 18); psi_b = exp(-v^2/(2 sigma2)) with v-crit as the\n"
                 "breakage threshold (Eq. 19); log_psi_b never underflows.",
                 f, kOptJson);
  double v = NAN, ti = NAN, tj = NAN, dof_i = 3, dof_j = 3;
  p.options().add_options()("v-crit", po::value<double>(&v)->value_name("M_PER_S"), "critical impact speed [m/s]")(
      "theta-i", po::value<double>(&ti)->value_name("M2_PER_S2"), "theta_i = T_i/m_i [m^2/s^2]")(
      "theta-j", po::value<double>(&tj)->value_name("M2_PER_S2"), "theta_j = T_j/m_j [m^2/s^2]")(
      "dof-i", po::value<double>(&dof_i)->value_name("N"), "degrees of freedom of size i (default 3)")(
      "dof-j", po::value<double>(&dof_j)->value_name("N"), "degrees of freedom of size j (default 3)");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (!vm.count("v-crit") || !vm.count("theta-i") || !vm.count("theta-j"))
    throw UsageError("eval success needs --v-crit, --theta-i and --theta-j");
  require_in_range("--v-crit", v, Range::non_negative(), "m/s");
  require_pair_theta_options(ti, tj, dof_i, dof_j);
  const double s2 = kinetic::relative_velocity_variance(ti, dof_i, tj, dof_j);
  Json j{{"sigma2", s2},
         {"psi_a", kinetic::psi_agglomeration(v, s2)},
         {"psi_b", kinetic::psi_breakage(v, s2)},
         {"log_psi_b", kinetic::log_psi_breakage(v, s2)},
         {"v_crit", v}};
  require_finite_result(j, "eval success");
  emit(j, f);
  return kExitOk;
}

}  // namespace cohbench::cli
