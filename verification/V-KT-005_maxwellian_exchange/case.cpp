// V-KT-005 — exact two-Maxwellian drag and energy exchange (src/kinetic/maxwellian_exchange.h)
// against a Monte Carlo collision integral, and how far the Iddir-Arastoopour forms are from it.
//
// Run: cohbench verify --filter V-KT-005
// Expected: Monte Carlo = closed form within 5 standard errors; IA/exact drag = 3/4 at equal T
// (ERRATA) to rounding; both reduce to Lun's dissipation for one size; ratios on the riser
// mixture are reported.
#include <cmath>
#include <random>
#include <string>

#include "core/constants.h"
#include "core/rng.h"
#include "core/table.h"
#include "core/validate.h"
#include "kinetic/iddir_arastoopour.h"
#include "kinetic/maxwellian_exchange.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;
using namespace cohbench::kinetic;

namespace {
constexpr double kSigmas = 5.0;   // Monte Carlo: |MC - exact| <= 5 standard errors
constexpr double kRound = 1e-12;  // identities

struct McResult {
  double C, C_se, N, N_se;
};
/// Collision integral by Monte Carlo: velocities from the two Maxwellians, k uniform on the
/// sphere, weight 4 pi max(g.k, 0). Drag by common random numbers at slips +-U.
McResult monte_carlo(const IaSpecies& a, const IaSpecies& b, double g0, double e, long samples, Rng& rng) {
  std::normal_distribution<double> nd(0.0, 1.0);
  const double m0 = a.m + b.m, ta = std::sqrt(a.T / a.m), tb = std::sqrt(b.T / b.m);
  const double U = 0.01 * std::sqrt(a.T / a.m + b.T / b.m);
  const double pref = a.n * b.n * 0.25 * (a.d + b.d) * (a.d + b.d) * g0 * 4.0 * constants::kPi;
  double sc = 0, sc2 = 0, sn = 0, sn2 = 0;
  for (long s = 0; s < samples; ++s) {
    double ci[3], cj[3], k[3], kn = 0;
    for (int q = 0; q < 3; ++q) ci[q] = ta * nd(rng), cj[q] = tb * nd(rng), k[q] = nd(rng), kn += k[q] * k[q];
    kn = std::sqrt(kn);
    for (double& x : k) x /= kn;
    // momentum to i along y for slips +U and -U (u_i - u_j = +-U along y)
    double dp[2];
    for (int sgn = 0; sgn < 2; ++sgn) {
      const double u = sgn == 0 ? U : -U;
      const double gk = (ci[0] - cj[0]) * k[0] + (ci[1] - cj[1] + u) * k[1] + (ci[2] - cj[2]) * k[2];
      dp[sgn] = gk > 0 ? gk * (-(1 + e) * (a.m * b.m / m0) * gk * k[1]) : 0.0;
    }
    const double cs = -(dp[0] - dp[1]) / (2 * U) * pref;  // C = -dF_i/d(u_i - u_j)
    sc += cs, sc2 += cs * cs;
    // energy change of i at zero slip
    const double g[3] = {ci[0] - cj[0], ci[1] - cj[1], ci[2] - cj[2]};
    const double gk = g[0] * k[0] + g[1] * k[1] + g[2] * k[2];
    double de = 0;
    if (gk > 0) {
      double vk = 0, dv2 = 0;
      const double f = -(1 + e) * (b.m / m0) * gk;
      for (int q = 0; q < 3; ++q) vk += ci[q] * k[q] * f, dv2 += f * k[q] * f * k[q];
      de = gk * (a.m * vk + 0.5 * a.m * dv2) * pref;
    }
    sn += de, sn2 += de * de;
  }
  const double n = static_cast<double>(samples);
  return {sc / n, std::sqrt((sc2 / n - (sc / n) * (sc / n)) / n), sn / n, std::sqrt((sn2 / n - (sn / n) * (sn / n)) / n)};
}

IaSpecies size_k(int k, double theta, double eps) {
  const double d = 64e-6 * std::cbrt(static_cast<double>(k)), vol = constants::kPi * d * d * d / 6, m = 2500 * vol;
  return {d, m, eps / vol, m * theta};
}
}  // namespace

COHBENCH_VERIFICATION_CASE(V_KT_005, "V-KT-005", "exact two-Maxwellian F_D and N vs Monte Carlo; IA vs exact") {
  CaseResult r;
  Rng rng = make_rng(ctx.seed, 0x4b54303035ULL);
  const long samples = ctx.depth == Depth::Quick ? 200000 : 4000000;
  const double g0 = 1.1, e = 0.8;
  // 1. Monte Carlo vs closed form: two unequal pairs
  struct P {
    IaSpecies a, b;
    std::string tag;
  };
  const P pairs[] = {{size_k(1, 1e-4, 0.004), size_k(3, 1e-4, 0.004), "sizes 1,3 equal theta"},
                     {size_k(1, 3e-4, 0.004), size_k(5, 0.5e-4, 0.004), "sizes 1,5 unequal theta"}};
  for (const auto& p : pairs) {
    const McResult mc = monte_carlo(p.a, p.b, g0, e, samples, rng);
    const double C = maxwellian_drag_coefficient(p.a, p.b, g0, e), N = maxwellian_energy_exchange(p.a, p.b, g0, e);
    r.add(check_abs("C exact vs Monte Carlo [" + p.tag + "] (measured = MC)", mc.C, C, kSigmas * mc.C_se + 1e-3 * C,
                    "5 standard errors + O((U^2/s)) linearisation"));
    r.add(check_abs("N exact vs Monte Carlo [" + p.tag + "] (measured = MC)", mc.N, N, kSigmas * mc.N_se,
                    "5 standard errors"));
  }
  // 2. IA vs exact at equal T: drag ratio 3/4 (ERRATA)
  IaSpecies a = size_k(1, 1e-4, 0.004), b = size_k(4, 1e-4, 0.004);
  b.T = a.T;
  r.add(check_rel("IA/exact drag at equal T (sizes 1,4)", ia_drag_coefficient(a, b, g0, e) / maxwellian_drag_coefficient(a, b, g0, e),
                  0.75, kRound, 0.0, "identity (docs/theory-kinetic.md §7)"));
  r.add(check_rel("IA/exact N at equal T (sizes 1,4)", ia_energy_exchange(a, b, g0, e) / maxwellian_energy_exchange(a, b, g0, e),
                  1.0, kRound, 0.0, "equal T: both reduce to the dissipation term"));
  // 3. Riser mixture at equal theta: report the IA/exact ratios
  Table t;
  for (const char* c : {"i", "j", "ia_over_exact_drag", "N_ia_minus_exact_over_max", "N_elastic_ia_minus_exact_over_max"}) t.add_column(c, "-");
  double worst_c = 0, worst_n = 0;
  for (int i = 1; i <= 5; ++i)
    for (int j = 1; j <= 5; ++j) {
      const IaSpecies si = size_k(i, 1e-4, 0.002), sj = size_k(j, 1e-4, 0.002);
      const double rc = ia_drag_coefficient(si, sj, g0, e) / maxwellian_drag_coefficient(si, sj, g0, e);
      // N can pass through 0 (exchange and dissipation cancel): difference over the larger magnitude
      const double ni = ia_energy_exchange(si, sj, g0, e), nx = maxwellian_energy_exchange(si, sj, g0, e);
      const double rn = (ni - nx) / std::max(std::abs(ni), std::abs(nx));
      const double nie = ia_energy_exchange(si, sj, g0, 1.0), nxe = maxwellian_energy_exchange(si, sj, g0, 1.0);
      const double rne = std::max(std::abs(nie), std::abs(nxe)) > 0 ? (nie - nxe) / std::max(std::abs(nie), std::abs(nxe)) : 0.0;
      worst_c = std::max(worst_c, std::abs(rc - 1)), worst_n = std::max(worst_n, std::abs(rn));
      t.add_row({double(i), double(j), rc, rn, rne});
    }
  r.notes.push_back("riser mixture (sizes 1..5, theta = 1e-4 m^2/s^2, e = 0.8): max |IA/exact - 1| drag = " +
                    format_number(worst_c) + ", max |N_IA - N_exact|/max(|N_IA|, |N_exact|) = " + format_number(worst_n) + " (table V-KT-005.csv)");
  t.stamp_provenance("cohbench verify --filter V-KT-005");
  const auto path = ctx.out_dir / "V-KT-005.csv";
  t.write(path);
  r.csv_files.push_back(path);
  return r;
}
