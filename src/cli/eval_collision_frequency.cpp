// `cohbench eval collision-frequency` — omega_ij of Eq. 17 (square root restored).
#include <cmath>

#include "cli/command.h"
#include "core/validate.h"
#include "kinetic/collision_frequency.h"

namespace cohbench::cli {

COHBENCH_EVAL_MODEL(collision_frequency, "collision-frequency", "collision frequency omega_ij (Eq. 17, corrected)") {
  CommonFlags f;
  OptionParser p("cohbench eval collision-frequency --n-i N --n-j N --d-ij M --g0 G --theta-i T --theta-j T "
                 "[--dof-i 3 --dof-j 3] [--like-pair] [--json]",
                 "omega_ij = n_i n_j d_ij^2 g0 sqrt(8 pi sigma2)/(1 + delta_ij) [1/(m^3 s)], sigma2 = 3 theta_i/dof_i +\n"
                 "3 theta_j/dof_j (theta = T/m, m^2/s^2). --like-pair (i = j) counts each like collision once\n"
                 "(docs/conventions.md); without it the pair is unlike.",
                 f, kOptJson);
  double ni = NAN, nj = NAN, d = NAN, g0 = NAN, ti = NAN, tj = NAN, dof_i = 3, dof_j = 3;
  bool like = false;
  p.options().add_options()("n-i", po::value<double>(&ni)->value_name("N"), "number density of size i [1/m^3]")(
      "n-j", po::value<double>(&nj)->value_name("N"), "number density of size j [1/m^3]")(
      "d-ij", po::value<double>(&d)->value_name("M"), "collision diameter [m]")(
      "g0", po::value<double>(&g0)->value_name("G"), "radial distribution at contact")(
      "theta-i", po::value<double>(&ti)->value_name("T"), "theta_i [m^2/s^2]")(
      "theta-j", po::value<double>(&tj)->value_name("T"), "theta_j [m^2/s^2]")(
      "dof-i", po::value<double>(&dof_i)->value_name("N"), "degrees of freedom of size i (default 3)")(
      "dof-j", po::value<double>(&dof_j)->value_name("N"), "degrees of freedom of size j (default 3)")(
      "like-pair", po::bool_switch(&like), "i = j: count each collision once");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  for (const char* k : {"n-i", "n-j", "d-ij", "g0", "theta-i", "theta-j"})
    if (!vm.count(k)) throw UsageError(std::string("eval collision-frequency needs --") + k);
  require_in_range("--n-i", ni, Range::non_negative(), "1/m^3");
  require_in_range("--n-j", nj, Range::non_negative(), "1/m^3");
  require_in_range("--d-ij", d, Range::non_negative(), "m");
  require_in_range("--g0", g0, Range::positive());
  require_pair_theta_options(ti, tj, dof_i, dof_j);
  const double s2 = kinetic::relative_velocity_variance(ti, dof_i, tj, dof_j);
  Json j{{"omega", kinetic::collision_frequency(ni, nj, d, g0, s2, like)},
         {"sigma2", s2},
         {"kernel_m3_s", kinetic::collision_kernel(d, g0, s2, like)},
         {"like_pair", like}};
  require_finite_result(j, "eval collision-frequency");
  emit(j, f);
  return kExitOk;
}

}  // namespace cohbench::cli
