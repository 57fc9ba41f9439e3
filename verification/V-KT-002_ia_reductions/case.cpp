// V-KT-002 — Iddir-Arastoopour closures (Kellogg et al. 2023 App. B): single-size reduction to
// the classic monodisperse kinetic theory of Lun et al. (1984), drag symmetry and energy
// conservation of the exchange on the paper's five-size riser mixture.
//
// Run: cohbench verify --filter V-KT-002
// Expected: P_c and N of one size equal Lun's 2(1+e) rho eps^2 g0 theta and
// -12 (1-e)(1+e) rho eps^2 g0 theta^1.5/(d sqrt(pi)) to rounding (1e-12); C_ij = C_ji; for e = 1,
// N_ij + N_ji = 0 to rounding; for e < 1 the pair sum is negative.
#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/table.h"
#include "core/validate.h"
#include "kinetic/iddir_arastoopour.h"
#include "kinetic/radial_distribution.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::kinetic;

namespace {
constexpr double kRound = 1e-12;  // closed-form identities: a few dozen flops of rounding
constexpr double kD1 = 64e-6;     // Table 1 singlet diameter [m]
constexpr double kRho = 2500;     // illustrative material density [kg/m^3]

std::vector<IaSpecies> riser_mixture(double eps_total, double theta) {
  // sizes 1..5, d_i = d_1 i^(1/3), equal volume fraction per size, equal theta (riser initial condition)
  std::vector<IaSpecies> s;
  for (int k = 1; k <= 5; ++k) {
    const double d = kD1 * std::cbrt(static_cast<double>(k)), vol = constants::kPi * d * d * d / 6;
    s.push_back({d, kRho * vol, eps_total / 5 / vol, kRho * vol * theta});
  }
  return s;
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_KT_002, "V-KT-002", "IA closures: Lun et al. 1984 limit, symmetry, conservation") {
  CaseResult r;
  Table t;
  for (const char* c : {"eps", "e", "pc_ia_Pa", "pc_lun_Pa", "n_ia_W_m3", "gamma_lun_W_m3"}) t.add_column(c, "");
  // 1. Single size, equal temperatures: B = 0, all R-series exact at their leading term.
  double worst_pc = 0, worst_n = 0;
  for (double eps : {0.001, 0.01, 0.1, 0.3}) {
    for (double e : {0.0, 0.5, 0.9, 0.999999}) {
      const double theta = 1e-4, d = kD1, vol = constants::kPi * d * d * d / 6;
      const IaSpecies s{d, kRho * vol, eps / vol, kRho * vol * theta};
      const double g0 = carnahan_starling_g0(eps);
      const double pc_lun = 2 * (1 + e) * kRho * eps * eps * g0 * theta;  // [Lun1984]
      const double gamma = 12 * ((1 - e) * (1 + e)) *  // (1-e)(1+e): no cancellation at e -> 1
                            kRho * eps * eps * g0 * std::pow(theta, 1.5) / (d * std::sqrt(constants::kPi));
      const double pc = ia_collisional_pressure(s, s, g0, e), n = ia_energy_exchange(s, s, g0, e);
      worst_pc = std::max(worst_pc, std::abs(pc - pc_lun) / pc_lun);
      if (gamma > 0) worst_n = std::max(worst_n, std::abs(n + gamma) / gamma);
      t.add_row({eps, e, pc, pc_lun, n, gamma});
    }
  }
  r.add(check_le("max rel. error P_c vs Lun (16 states)", worst_pc, kRound, "identity after B = 0"));
  r.add(check_le("max rel. error N vs -gamma_Lun (16 inelastic states)", worst_n, kRound, "identity after B = 0"));
  // 2. Five-size riser mixture: symmetry and conservation.
  for (double eps_s : {0.0075, 0.02}) {
    const auto mix = riser_mixture(eps_s, 1e-4);
    const std::vector<std::vector<double>> e1(5, std::vector<double>(5, 1.0)), e9(5, std::vector<double>(5, 0.9));
    const IaHomogeneous h1 = ia_homogeneous(mix, e1), h9 = ia_homogeneous(mix, e9);
    double asym = 0, cons = 0, max_pos = -HUGE_VAL;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        asym = std::max(asym, std::abs(h1.drag_coefficient[i][j] - h1.drag_coefficient[j][i]) / h1.drag_coefficient[i][j]);
        const double scale = std::abs(h1.N[i][j]) + std::abs(h1.N[j][i]);
        if (scale > 0) cons = std::max(cons, std::abs(h1.N[i][j] + h1.N[j][i]) / scale);
        max_pos = std::max(max_pos, h9.N[i][j] + h9.N[j][i]);
      }
    const std::string tag = " (5 sizes, eps_s = " + format_number(eps_s) + ")";
    r.add(check_le("max |C_ij - C_ji|/C_ij" + tag, asym, kRound, "F_Dij = -F_Dji: C symmetric in i, j"));
    r.add(check_le("max |N_ij + N_ji|/(|N_ij| + |N_ji|), e = 1" + tag, cons, kRound, "elastic exchange conserves energy"));
    r.add(check_le("max (N_ij + N_ji), e = 0.9 [W/m^3]" + tag, max_pos, 0.0, "inelastic collisions only dissipate"));
  }
  t.stamp_provenance("cohbench verify --filter V-KT-002");
  const auto path = ctx.out_dir / "V-KT-002.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
