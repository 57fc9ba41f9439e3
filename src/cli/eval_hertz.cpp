// `cohbench eval hertz --overlap M --rate M_PER_S` — Hertz contact with delta^1/4 damping (Table 2).
#include <cmath>
#include <limits>

#include "cli/command.h"
#include "contact/hertz.h"
#include "core/validate.h"

namespace cohbench::cli {

COHBENCH_EVAL_MODEL(hertz, "hertz", "Hertz normal contact force with delta^1/4 damping, Table 2 (corrected)") {
  CommonFlags f;
  OptionParser p("cohbench eval hertz --overlap M --rate M_PER_S [--impact-speed M_PER_S] [--set ...] [--json]",
                 "Primary-primary contact of the scene (particle.* keys, contact.damping_force): elastic\n"
                 "force (4/3) E_eff sqrt(R_eff) delta^{3/2}, damping eta(delta) d(delta)/dt with the corrected\n"
                 "eta of ERRATA, their (clipped or tensile) sum, and the pair constants. With --impact-speed\n"
                 "also the undamped analytic contact time and maximum overlap.",
                 f, kOptJson | kOptScene);
  double overlap = std::numeric_limits<double>::quiet_NaN(), rate = 0.0, v = 0.0;
  p.options().add_options()("overlap", po::value<double>(&overlap)->value_name("M"), "normal overlap delta [m] (> 0 in contact)")(
      "rate", po::value<double>(&rate)->value_name("M_PER_S"), "d(delta)/dt [m/s] (> 0 approaching; default 0)")(
      "impact-speed", po::value<double>(&v)->value_name("M_PER_S"), "impact speed for t_c and delta_max [m/s]");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (!vm.count("overlap")) throw UsageError("eval hertz needs --overlap M");
  require(std::isfinite(overlap), "--overlap", format_number(overlap), "must be finite [m]");
  require(std::isfinite(rate), "--rate", format_number(rate), "must be finite [m/s]");
  if (vm.count("impact-speed")) require_in_range("--impact-speed", v, Range::positive(), "m/s");
  const scene::Scene sc = load_scene(f, scene::kShearScene);
  const contact::ContactParams cp = contact::contact_params(sc);
  const contact::HertzPair hp = contact::primary_pair(cp);
  Json j;
  j["elastic_force_N"] = hp.elastic_force(overlap);
  j["damping_force_N"] = overlap > 0 ? hp.damping_force(overlap, rate) : 0.0;
  j["normal_force_N"] = hp.normal_force(overlap, rate);
  j["E_eff_Pa"] = hp.e_eff;
  j["R_eff_m"] = hp.r_eff;
  j["m_eff_kg"] = hp.m_eff;
  j["eta_kg_s"] = hp.damping_coefficient(overlap);
  j["eta_prefactor_kg_s_m_quarter"] = hp.c_damp;
  j["overlap_m"] = overlap;
  j["rate_m_s"] = rate;
  j["damping_force"] = contact::damping_force_name(hp.mode);
  j["restitution_input"] = cp.restitution;
  if (vm.count("impact-speed")) {
    j["contact_time_s"] = contact::hertz_contact_time(hp, v);
    j["max_overlap_m"] = contact::hertz_max_overlap(hp, v);
    j["contact_time_prefactor"] = contact::hertz_contact_time_prefactor();
  }
  require_finite_result(j, "eval hertz");
  emit(j, f);
  return kExitOk;
}

}  // namespace cohbench::cli
