// `cohbench eval ia` — homogeneous Iddir-Arastoopour closures for S sizes (App. B).
#include <cmath>
#include <sstream>

#include "cli/command.h"
#include "core/constants.h"
#include "core/validate.h"
#include "kinetic/closure_options.h"
#include "kinetic/iddir_arastoopour.h"

namespace cohbench::cli {

namespace {
/// A comma-separated list of numbers, each in `range`, named by its option in the message. The
/// ranges are those kinetic::validate(IaSpecies) puts on d, m, n and T; --eps is also kept below 1
/// (a volume fraction).
std::vector<double> parse_list(const std::string& text, const std::string& option, const Range& range,
                               std::string_view unit) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError("--" + option + ": '" + item + "' is not a number (expected a comma-separated list)");
    }
  }
  if (v.empty()) throw UsageError("--" + option + " is empty");
  for (double x : v) require_in_range("--" + option, x, range, unit);
  return v;
}
Json matrix(const std::vector<std::vector<double>>& m) {
  Json a = Json::array();
  for (const auto& row : m) a.push_back(row);
  return a;
}
}  // namespace

COHBENCH_EVAL_MODEL(ia, "ia", "Iddir-Arastoopour homogeneous closures g0, F_D coefficient, N (App. B)") {
  CommonFlags f;
  OptionParser p("cohbench eval ia --d D1,D2,... --rho R1,... --eps E1,... --T T1,... --e-int E [--r-series MODE] [--json]",
                 "Gradient-free Iddir & Arastoopour (2005) closures over the sizes given (Kellogg et al. 2023\n"
                 "App. B): Lebowitz g0 with eps_g = 1 - sum eps, drag_coefficient C_ij [kg/(m^3 s)] with\n"
                 "F_D,ij = C_ij (v_j - v_i), N_ij [W/m^3] (uniform flow), collisional pressure P_c,ij [Pa].\n"
                 "T in joules (energy units). m_i = rho_i pi d_i^3/6, n_i = eps_i/(pi d_i^3/6).\n"
                 "--r-series: printed (default, truncated after B^4 as printed), printed-r1-rule, exact, or terms:N.",
                 f, kOptJson);
  std::string ds, rhos, epss, ts, mode = "printed";
  double e = NAN;
  p.options().add_options()("d", po::value<std::string>(&ds)->value_name("D1,D2,..."), "diameters [m]")(
      "rho", po::value<std::string>(&rhos)->value_name("R1,..."), "material densities [kg/m^3]")(
      "eps", po::value<std::string>(&epss)->value_name("E1,..."), "volume fractions [-]")(
      "T", po::value<std::string>(&ts)->value_name("T1,..."), "granular temperatures [J]")(
      "e-int", po::value<double>(&e)->value_name("E"), "restitution e_ij for every pair, in [0, 1]")(
      "r-series", po::value<std::string>(&mode)->value_name("MODE"), "printed | printed-r1-rule | exact | terms:N");
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  for (const char* k : {"d", "rho", "eps", "T", "e-int"})
    if (!vm.count(k)) throw UsageError(std::string("eval ia needs --") + k);
  const auto d = parse_list(ds, "d", Range::positive(), "m");
  const auto rho = parse_list(rhos, "rho", Range::positive(), "kg/m^3");
  const auto eps = parse_list(epss, "eps", Range::closed_open(0.0, 1.0), "");
  const auto T = parse_list(ts, "T", Range::positive(), "J");
  require_in_range("--e-int", e, Range::closed(0.0, 1.0));
  const std::size_t S = d.size();
  if (rho.size() != S || eps.size() != S || T.size() != S)
    throw UsageError("eval ia: --d, --rho, --eps and --T must list the same number of sizes");
  const kinetic::RSeriesOptions opt = kinetic::parse_r_series(mode, "--r-series");
  std::vector<kinetic::IaSpecies> sizes(S);
  for (std::size_t k = 0; k < S; ++k) {
    const double vol = constants::kPi * d[k] * d[k] * d[k] / 6.0;
    sizes[k] = {d[k], rho[k] * vol, eps[k] / vol, T[k]};
  }
  const std::vector<std::vector<double>> e_ij(S, std::vector<double>(S, e));
  const kinetic::IaHomogeneous h = kinetic::ia_homogeneous(sizes, e_ij, opt);
  Json j{{"g0", matrix(h.g0)},
         {"drag_coefficient", matrix(h.drag_coefficient)},
         {"N", matrix(h.N)},
         {"collisional_pressure", matrix(h.collisional_pressure)},
         {"kinetic_pressure", h.kinetic_pressure},
         {"series_x", matrix(h.truncation_x)},
         {"r_series", mode}};
  require_finite_result(j, "eval ia");
  emit(j, f);
  return kExitOk;
}

}  // namespace cohbench::cli
