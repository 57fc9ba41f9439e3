// Unit tests for src/kinetic: collision frequency, success factors, g0, BSO drag, e_eff, IA.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"
#include "scene/scene.h"
#include "kinetic/closure_options.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/drag_bso.h"
#include "kinetic/effective_restitution.h"
#include "kinetic/iddir_arastoopour.h"
#include "kinetic/maxwellian_exchange.h"
#include "kinetic/radial_distribution.h"
#include "kinetic/success_factors.h"

using namespace cohbench;
using namespace cohbench::kinetic;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTight = 1e-13;  // a few ulps of accumulated rounding
}  // namespace

// ---- collision frequency (Eq. 17) ------------------------------------------
TEST(KineticCollisionFrequency, DofPerSize) {
  EXPECT_EQ(dof_for_size(1), 3);
  EXPECT_EQ(dof_for_size(2), 5);
  EXPECT_EQ(dof_for_size(3), 6);
  EXPECT_EQ(dof_for_size(5), 6);
  EXPECT_THROW(dof_for_size(0), InvalidParameter);
}

TEST(KineticCollisionFrequency, SigmaSquaredIsPerComponentRelativeVariance) {
  // Two singlets (dof 3) at theta: sigma2 = 2 theta, the variance of one component of v_i - v_j.
  EXPECT_DOUBLE_EQ(relative_velocity_variance(1e-4, 3, 1e-4, 3), 2e-4);
  EXPECT_DOUBLE_EQ(relative_velocity_variance(1e-4, 3, 2e-4, 6), 1e-4 + 1e-4);
  EXPECT_THROW(relative_velocity_variance(-1, 3, 1, 3), InvalidParameter);
  EXPECT_THROW(relative_velocity_variance(0, 3, 0, 3), InvalidParameter);
}

TEST(KineticCollisionFrequency, OmegaMatchesEnskogAndLikePairCountsOnce) {
  const double n = 1e12, d = 64e-6, g0 = 1.3, theta = 1e-4;
  const double s2 = relative_velocity_variance(theta, 3, theta, 3);
  // Enskog collision rate per volume for one size: (1/2) n^2 d^2 g0 sqrt(16 pi theta)
  const double enskog = 0.5 * n * n * d * d * g0 * std::sqrt(16.0 * kPi * theta);
  EXPECT_NEAR(collision_frequency(n, n, d, g0, s2, true), enskog, kTight * enskog);
  EXPECT_NEAR(collision_frequency(n, n, d, g0, s2, false), 2.0 * enskog, kTight * enskog);
  EXPECT_NEAR(collision_kernel(d, g0, s2, true) * n * n, enskog, kTight * enskog);
  EXPECT_THROW(collision_frequency(-1, n, d, g0, s2, false), InvalidParameter);
}

TEST(KineticCollisionFrequency, DiameterInversionRoundTrips) {
  const double n_i = 3e11, n_j = 5e10, d = 80e-6, g0 = 1.7, s2 = 3e-4;
  const double w = collision_frequency(n_i, n_j, d, g0, s2, false);
  EXPECT_NEAR(collision_diameter_from_omega(w, n_i, n_j, g0, s2, false), d, 1e-14 * d);
  // g0 depending on d: Carnahan-Starling at phi = n pi d^3/6
  const double n = 4e11;
  const double phi = n * kPi * d * d * d / 6.0;
  const double w11 = collision_frequency(n, n, d, carnahan_starling_g0(phi), s2, true);
  EXPECT_NEAR(collision_diameter_from_omega_cs(w11, n, s2), d, 1e-12 * d);
  // unreachable target -> InvalidParameter
  EXPECT_THROW(collision_diameter_from_omega(1e300, n_i, n_j, s2, false, [](double) { return 1.0; }, 1e-3),
               InvalidParameter);
}

// ---- success factors (Eqs. 18-19) ------------------------------------------
TEST(KineticSuccessFactors, StableForTinyAndHugeExponents) {
  // x = v^2/(2 sigma2) = 5e-21: psi_a = x to full precision (1 - exp would give 0).
  EXPECT_NEAR(psi_agglomeration(1e-10, 1.0), 5e-21, 1e-35);
  EXPECT_DOUBLE_EQ(psi_breakage(1e-10, 1.0), 1.0);
  // theta -> 1e-12 m^2/s^2: psi_b underflows, log stays finite.
  const double s2 = relative_velocity_variance(1e-12, 3, 1e-12, 3);
  EXPECT_EQ(psi_breakage(0.1, s2), 0.0);
  EXPECT_DOUBLE_EQ(log_psi_breakage(0.1, s2), -0.01 / (2.0 * s2));
  EXPECT_DOUBLE_EQ(psi_agglomeration(0.1, s2), 1.0);
  // v_crit -> 0
  EXPECT_EQ(psi_agglomeration(0.0, 1e-4), 0.0);
  EXPECT_EQ(psi_breakage(0.0, 1e-4), 1.0);
}

TEST(KineticSuccessFactors, ComplementAndInversions) {
  const double s2 = 2e-4;
  for (double v : {1e-4, 1e-2, 0.02, 0.05}) {
    EXPECT_NEAR(psi_agglomeration(v, s2) + psi_breakage(v, s2), 1.0, 1e-15);
    EXPECT_NEAR(v_crit_from_psi_agglomeration(psi_agglomeration(v, s2), s2), v, 1e-12 * v);
    EXPECT_NEAR(v_crit_from_psi_breakage(psi_breakage(v, s2), s2), v, 1e-12 * v);
    EXPECT_NEAR(v_crit_from_log_psi_breakage(log_psi_breakage(v, s2), s2), v, 1e-14 * v);
  }
  EXPECT_THROW(v_crit_from_psi_agglomeration(1.0, s2), InvalidParameter);
  EXPECT_THROW(v_crit_from_psi_breakage(0.0, s2), InvalidParameter);
  EXPECT_THROW(psi_agglomeration(0.1, 0.0), InvalidParameter);
}

TEST(KineticSuccessFactors, KernelsArePsiTimesOmegaOverNiNj) {
  const double d = 70e-6, g0 = 1.2, s2 = 1e-4, n_i = 1e11, n_j = 2e11, pa = 0.3, pb = 0.01;
  const double w = collision_frequency(n_i, n_j, d, g0, s2, false);
  EXPECT_NEAR(aggregation_kernel(pa, d, g0, s2, false), pa * w / (n_i * n_j), 1e-14 * pa * w / (n_i * n_j));
  EXPECT_NEAR(breakage_kernel(pb, d, g0, s2, false), pb * w / (n_i * n_j), 1e-14 * pb * w / (n_i * n_j));
}

// ---- radial distribution -----------------------------------------------------
TEST(KineticRadialDistribution, CarnahanStarlingAndLebowitzLimits) {
  EXPECT_DOUBLE_EQ(carnahan_starling_g0(0.0), 1.0);
  EXPECT_NEAR(carnahan_starling_g0(0.3), 0.85 / std::pow(0.7, 3), 1e-15);
  // Lebowitz, one size: (1 + phi/2)/(1 - phi)^2
  const double phi = 0.2;
  EXPECT_NEAR(lebowitz_g0({1e-4}, {phi}, 0, 0), (1 + phi / 2) / ((1 - phi) * (1 - phi)), 1e-14);
  EXPECT_THROW(carnahan_starling_g0(1.0), InvalidParameter);
  EXPECT_THROW(lebowitz_g0({1e-4, 2e-4}, {0.6, 0.5}, 0, 1), InvalidParameter);
}

TEST(KineticRadialDistribution, LebowitzMatchesPrintedFormWithTotalVoidage) {
  const std::vector<double> d = {64e-6, 80.6e-6, 92.3e-6, 101.6e-6, 109.4e-6};
  const std::vector<double> eps = {0.004, 0.002, 0.0015, 0.001, 0.0015};
  double es = 0, xi = 0;
  for (std::size_t k = 0; k < d.size(); ++k) es += eps[k], xi += eps[k] / d[k];
  const double eg = 1 - es;
  auto gii = [&](std::size_t i) { return 1 / eg + 3 * d[i] * xi / (2 * eg * eg); };
  const auto g = lebowitz_g0_matrix(d, eps);
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = 0; j < d.size(); ++j) {
      const double printed = (d[j] * gii(i) + d[i] * gii(j)) / (d[i] + d[j]);  // 2 d_ij = d_i + d_j
      EXPECT_NEAR(g[i][j], printed, 1e-14);
      EXPECT_DOUBLE_EQ(g[i][j], g[j][i]);
    }
}

// ---- BSO drag (App. A) ---------------------------------------------------------
TEST(KineticDragBso, StokesLimitAndOseen) {
  EXPECT_DOUBLE_EQ(bso_drag(0.0, 0.0).F, 1.0);
  // phi = 0.005: Re_t1 ~ 0.5, so Re = 0.1 is on the Oseen branch 1 + 3Re/8
  EXPECT_NEAR(bso_drag(0.005, 0.1).F, 1.0 + 0.0375, 1e-15);
  EXPECT_EQ(bso_drag(0.005, 0.1).branch, BsoBranch::DiluteLow);
  // phi = 0: Re_t1 = (F2 - 1)/(3/8 - F3) = 0, every Re > 0 is on F2 + F3 Re = 1 + 0.03667 Re (as in MFiX)
  EXPECT_NEAR(bso_drag(0.0, 0.1).F, 1.0 + 0.003667, 1e-15);
  EXPECT_NEAR(bso_drag(1e-9, 1e-9).F, 1.0, 1e-8);
}

TEST(KineticDragBso, ContinuousInReAtTransitions) {
  for (double phi : {0.001, 0.005, 0.01, 0.0101, 0.05, 0.1, 0.2, 0.39, 0.45, 0.6}) {
    const BsoDrag t = bso_drag(phi, 0.0);
    const double re_t = t.re_transition;
    ASSERT_GT(re_t, 0.0) << phi;
    const double below = bso_drag(phi, re_t * (1 - 1e-12)).F, above = bso_drag(phi, re_t * (1 + 1e-12)).F;
    EXPECT_NEAR(below, above, 1e-9 * above) << "phi = " << phi;
  }
}

TEST(KineticDragBso, TransitionReynoldsRealOverRiserAndDenseRange) {
  // Over the dense formulas' whole range: Re_t2 is a real positive root of F0 + F1 Re^2 = F2 + F3 Re
  // (the two branches meet there), F at Re = 1 is the branch that Re_t2 selects, and F grows with
  // phi (more solids, more drag: the independent App. A code in docs/examples/drag_bso.py gives
  // F(phi, 1) rising from 1.33 at phi = 0.0101 to 137 at 0.639 on this grid, never falling).
  double previous = 0.0;
  for (double phi = 0.0101; phi < 0.64; phi += 0.001) {
    BsoDrag t;
    ASSERT_NO_THROW(t = bso_drag(phi, 1.0)) << phi;
    ASSERT_TRUE(t.has_f0_f1) << phi;
    const double ret = t.re_transition;
    ASSERT_TRUE(std::isfinite(ret) && ret > 0.0) << "phi = " << phi << ", Re_t2 = " << ret;
    const double low = t.F0 + t.F1 * ret * ret, high = t.F2 + t.F3 * ret;
    EXPECT_NEAR(low, high, 1e-9 * high) << "branches do not meet at Re_t2, phi = " << phi;
    if (1.0 <= ret) {
      EXPECT_EQ(t.branch, BsoBranch::DenseLow) << phi;
      EXPECT_DOUBLE_EQ(t.F, t.F0 + t.F1) << phi;
    } else {
      EXPECT_EQ(t.branch, BsoBranch::DenseHigh) << phi;
      EXPECT_DOUBLE_EQ(t.F, t.F2 + t.F3) << phi;
    }
    EXPECT_TRUE(std::isfinite(t.F) && t.F > 1.0) << "phi = " << phi << ", F = " << t.F;
    EXPECT_GT(t.F, previous) << "F(phi, Re = 1) fell at phi = " << phi;
    previous = t.F;
  }
}

TEST(KineticDragBso, IndependentPointValue) {
  // phi = 0.2, Re = 2: re-derived by hand from App. A with the ERRATA.
  const double p = 0.2, re = 2.0;
  const double w = std::exp(-10 * (0.4 - p) / p);
  const double num0 = 1 + 3 * std::sqrt(p / 2) + 135.0 / 64 * p * std::log(p);
  const double f0 = (1 - w) * (num0 + 17.14 * p) / (1 + 0.681 * p - 8.48 * p * p + 8.16 * p * p * p) +
                    w * 10 * p / std::pow(1 - p, 3);
  const double f1 = 0.11 + 0.00051 * std::exp(11.6 * p);
  const double f2 = (1 - w) * (num0 + 17.89 * p) / (1 + 0.681 * p - 11.03 * p * p + 15.41 * p * p * p) +
                    w * 10 * p / std::pow(1 - p, 3);
  const double f3 = 0.0673 + 0.212 * p + 0.0232 / std::pow(1 - p, 5);
  const double ret = (f3 + std::sqrt(f3 * f3 - 4 * f1 * (f0 - f2))) / (2 * f1);
  const BsoDrag r = bso_drag(p, re);
  EXPECT_NEAR(r.F0, f0, 1e-14);
  EXPECT_NEAR(r.F1, f1, 1e-14);
  EXPECT_NEAR(r.F2, f2, 1e-14);
  EXPECT_NEAR(r.F3, f3, 1e-14);
  EXPECT_NEAR(r.re_transition, ret, 1e-12);
  EXPECT_NEAR(r.F, re <= ret ? f0 + f1 * re * re : f2 + f3 * re, 1e-13);
}

TEST(KineticDragBso, VolumetricAndParticleCoefficientsAgree) {
  const double mu = 1.8335e-5, phi = 0.0125, eps_i = 0.004, d = 80e-6, F = 2.3;
  const double n_i = eps_i / (kPi * d * d * d / 6);
  EXPECT_NEAR(bso_volumetric_coefficient(mu, phi, eps_i, d, F) / n_i, bso_particle_drag_coefficient(mu, phi, d, F),
              1e-13 * bso_particle_drag_coefficient(mu, phi, d, F));
  // Stokes: F = 1, phi -> 0: 3 pi mu d
  EXPECT_NEAR(bso_particle_drag_coefficient(mu, 0.0, d, 1.0), 3 * kPi * mu * d, 1e-20);
  EXPECT_NEAR(bso_reynolds(0.97, mu, 0.01, 0.5, 64e-6), 0.97 * 0.99 * 0.5 * 64e-6 / (2 * mu), 1e-14);
  EXPECT_THROW(bso_volumetric_coefficient(mu, 0.01, 0.02, d, F), InvalidParameter);
}

// ---- effective restitution (Eqs. 22-26) -----------------------------------------
TEST(KineticEffectiveRestitution, SquareWellFormEqualsReducedForm) {
  const double m_eff = 1e-10, vc = 0.02, e = 0.9;
  const double dw = well_depth(m_eff, vc, e);
  for (double v : {0.0, 0.01, 0.02, 0.021, 0.05, 1.0})
    EXPECT_NEAR(e_eff_square_well(v, vc, e, dw, m_eff), e_eff(v, vc, e), 1e-14);
  EXPECT_THROW(well_depth(m_eff, vc, 1.0), InvalidParameter);
  EXPECT_NEAR(e_eff(1.0, 0.02, 1.0), std::sqrt(1 - 4e-4), 1e-15);  // finite at e_int = 1
}

TEST(KineticEffectiveRestitution, ClosedFormMatchesQuadratureOverTenDecades) {
  for (double lz = -5; lz <= 5.0001; lz += 0.25) {
    const double z = std::pow(10.0, lz), s2 = 1e-4, vc = std::sqrt(4 * z * s2);
    const double c = mean_e_eff(vc, s2, 0.9), q = mean_e_eff_quadrature(vc, s2, 0.9, vc);
    EXPECT_NEAR(c, q, 1e-11 * q) << "z = " << z;
  }
}

TEST(KineticEffectiveRestitution, AsymptoticsAndHardCases) {
  EXPECT_DOUBLE_EQ(eeff_shape(0.0), 1.0);
  EXPECT_DOUBLE_EQ(mean_e_eff(0.0, 1e-4, 0.8), 0.8);  // v_crit -> 0: <e> = e_int
  // switch point of the series is seamless
  EXPECT_NEAR(eeff_shape(kEeffAsymptoticZ * (1 - 1e-12)), eeff_shape(kEeffAsymptoticZ), 1e-13);
  // large z: G ~ sqrt(pi/(8z)) (1 - 3/(8 z)...)  — leading behaviour
  const double z = 1e12;
  EXPECT_NEAR(eeff_shape(z), std::sqrt(kPi / (8 * z)), 1e-11 * std::sqrt(kPi / (8 * z)));
  // theta -> 1e-12: finite, tiny
  const double s2 = relative_velocity_variance(1e-12, 3, 1e-12, 3);
  const double m = mean_e_eff(0.05, s2, 0.9);
  EXPECT_TRUE(std::isfinite(m));
  EXPECT_GT(m, 0.0);
  EXPECT_NEAR(m, 0.9 * std::sqrt(kPi / (8 * eeff_z(0.05, s2))), 1e-6 * m);
  // e_int = 0.999999 and 1: finite, proportional to e_int
  EXPECT_NEAR(mean_e_eff(0.01, 1e-4, 0.999999) / mean_e_eff(0.01, 1e-4, 1.0), 0.999999, 1e-15);
  EXPECT_THROW(mean_e_eff(0.01, 1e-4, 1.000001), InvalidParameter);
}

TEST(KineticEffectiveRestitution, SingletLowerLimitReadings) {
  const double vc = 0.02, s2 = 2e-4, e = 0.85;
  EXPECT_DOUBLE_EQ(mean_e_eff(vc, s2, e, vc), mean_e_eff(vc, s2, e));
  for (double L : {0.0, 0.01, 0.03, 0.05}) {
    const double a = mean_e_eff(vc, s2, e, L), q = mean_e_eff_quadrature(vc, s2, e, L);
    EXPECT_NEAR(a, q, 1e-11 * q) << L;
  }
  // a lower limit below v_c includes impacts that stick (e = 0): the mean drops
  EXPECT_LT(mean_e_eff(vc, s2, e, 0.0), mean_e_eff(vc, s2, e));
  EXPECT_EQ(parse_eeff_lower_limit("singlet"), EeffLowerLimit::Singlet);
  EXPECT_THROW(parse_eeff_lower_limit("x"), InvalidParameter);
}

// ---- Iddir-Arastoopour (App. B) ------------------------------------------------
namespace {
IaSpecies size_k(int k, double theta, double n) {
  const double d1 = 64e-6, rho = 2500;  // illustrative
  const double m1 = rho * kPi * d1 * d1 * d1 / 6;
  return {d1 * std::cbrt(static_cast<double>(k)), k * m1, n, k * m1 * theta};
}
}  // namespace

TEST(KineticIddirArastoopour, PrintedCoefficientsFollowTheRuleExceptR1) {
  // Unequal temperatures so that x > 0; Printed equals the 3-term rule except R1's B^4 term.
  const IaSpecies a = size_k(1, 1e-4, 1e10), b = size_k(3, 3e-4, 1e10);
  const IaPairParams p = ia_pair_params(a, b);
  ASSERT_GT(p.x, 1e-3);
  const auto pr = r_series(p.A, p.B, p.D, {RSeriesMode::Printed, 3});
  const auto ru = r_series(p.A, p.B, p.D, {RSeriesMode::Terms, 3});
  const auto r1 = r_series(p.A, p.B, p.D, {RSeriesMode::PrintedR1Rule, 3});
  for (int k = 0; k < 11; ++k) {
    EXPECT_NEAR(r1[k], ru[k], 1e-14 * ru[k]) << "R" << k;
    if (k != 1) {
      EXPECT_NEAR(pr[k], ru[k], 1e-14 * ru[k]) << "R" << k;
    }
  }
  EXPECT_LT(pr[1], ru[1]);
}

TEST(KineticIddirArastoopour, ExactSeriesIsTheLimitOfTheRule) {
  const IaSpecies a = size_k(1, 1e-4, 1e10), b = size_k(5, 4e-4, 1e10);
  const IaPairParams p = ia_pair_params(a, b);
  const auto ex = r_series(p.A, p.B, p.D, {RSeriesMode::Exact, 0});
  const auto many = r_series(p.A, p.B, p.D, {RSeriesMode::Terms, 150});
  for (int k = 0; k < 11; ++k) EXPECT_NEAR(ex[k], many[k], 1e-10 * ex[k]) << "R" << k;
  // next-term estimate equals the 4-term minus 3-term rule sums
  const auto t3 = r_series(p.A, p.B, p.D, {RSeriesMode::Terms, 3});
  const auto t4 = r_series(p.A, p.B, p.D, {RSeriesMode::Terms, 4});
  const auto nt = r_series_next_term(p.A, p.B, p.D);
  for (int k = 0; k < 11; ++k) EXPECT_NEAR(t4[k] - t3[k], nt[k], 1e-10 * nt[k]) << "R" << k;
}

TEST(KineticIddirArastoopour, SingleSizeReducesToLunEtAl1984) {
  // One size, T_i = T_j: P_c = 2 (1 + e) rho_s eps^2 g0 theta, N = -12 (1 - e^2) rho_s eps^2 g0 theta^1.5/(d sqrt(pi))
  const double theta = 2e-4, n = 5e10, e = 0.8, g0 = 1.15;
  const IaSpecies s = size_k(1, theta, n);
  const double rho = s.m / (kPi * s.d * s.d * s.d / 6), eps = n * kPi * s.d * s.d * s.d / 6;
  const double pc = 2 * (1 + e) * rho * eps * eps * g0 * theta;
  const double gamma = 12 * (1 - e * e) * rho * eps * eps * g0 * std::pow(theta, 1.5) / (s.d * std::sqrt(kPi));
  EXPECT_NEAR(ia_collisional_pressure(s, s, g0, e), pc, 1e-13 * pc);
  EXPECT_NEAR(ia_energy_exchange(s, s, g0, e), -gamma, 1e-13 * gamma);
  EXPECT_NEAR(ia_kinetic_pressure(s), rho * eps * theta, 1e-13 * rho * eps * theta);
}

TEST(KineticIddirArastoopour, DragSymmetricAndElasticExchangeConserves) {
  const std::vector<IaSpecies> sz = {size_k(1, 1e-4, 3e10), size_k(2, 2e-4, 1e10), size_k(4, 5e-4, 4e9)};
  const std::vector<std::vector<double>> e1(3, std::vector<double>(3, 1.0)), e8(3, std::vector<double>(3, 0.8));
  const IaHomogeneous h1 = ia_homogeneous(sz, e1), h8 = ia_homogeneous(sz, e8);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(h1.drag_coefficient[i][j], h1.drag_coefficient[j][i], 1e-14 * h1.drag_coefficient[i][j]);
      EXPECT_NEAR(h1.N[i][j] + h1.N[j][i], 0.0, 1e-13 * std::abs(h1.N[i][j]) + 1e-300);
      EXPECT_LT(h8.N[i][j] + h8.N[j][i], 0.0);  // inelastic: net dissipation
    }
  // energy flows from hot to cold: size 3 is hottest in theta but compare T (J): T_3 > T_1
  EXPECT_GT(h1.N[0][2], 0.0);
}

TEST(KineticIddirArastoopour, FullFormsReduceToHomogeneousWithoutGradients) {
  const IaSpecies a = size_k(1, 1e-4, 3e10), b = size_k(3, 3e-4, 1e10);
  const double g = 1.05, e = 0.9;
  IaGradients gr;
  gr.v_i = Eigen::Vector3d(0, 0.1, 0);
  gr.v_j = Eigen::Vector3d(0, 0.3, 0);
  const Eigen::Vector3d f = ia_drag_force(a, b, g, e, gr);
  EXPECT_NEAR(f.y(), ia_drag_coefficient(a, b, g, e) * 0.2, 1e-13 * std::abs(f.y()));
  EXPECT_EQ(f.x(), 0.0);
  EXPECT_NEAR(ia_energy_exchange_full(a, b, g, e, gr), ia_energy_exchange(a, b, g, e),
              1e-13 * std::abs(ia_energy_exchange(a, b, g, e)));
  const Eigen::Matrix3d P = ia_collisional_pressure_tensor(a, b, g, e, gr);
  EXPECT_NEAR(P(1, 1), ia_collisional_pressure(a, b, g, e), 1e-13 * P(1, 1));
  EXPECT_EQ(P(0, 1), 0.0);
  // q_c homogeneous part: (3 pi/10)(v_i - v_j) R0 term only, antisymmetric in the slip
  const Eigen::Vector3d q = ia_collisional_heat_flux(a, b, g, e, gr);
  EXPECT_LT(q.y(), 0.0);
  // shear gradient produces a symmetric, traceless deviatoric correction
  gr.grad_v_i(0, 1) = 10.0;
  const Eigen::Matrix3d Ps = ia_collisional_pressure_tensor(a, b, g, e, gr);
  EXPECT_NEAR(Ps(0, 1), Ps(1, 0), 1e-14 * std::abs(Ps(0, 1)));
  EXPECT_LT(Ps(0, 1), 0.0);
  EXPECT_NEAR(Ps.trace(), 3 * ia_collisional_pressure(a, b, g, e), 1e-12 * Ps.trace());
}

TEST(KineticIddirArastoopour, RejectsBadInput) {
  IaSpecies bad = size_k(1, 1e-4, 1e10);
  bad.T = 0;
  EXPECT_THROW(ia_pair_params(bad, bad), InvalidParameter);
  const IaSpecies s = size_k(1, 1e-4, 1e10);
  EXPECT_THROW(ia_drag_coefficient(s, s, 1.0, 1.2), InvalidParameter);
}

// ---- closure options ---------------------------------------------------------------
TEST(KineticClosureOptions, SceneKeysAndParsing) {
  auto sc = scene::Scene::embedded(scene::kRiserScene);
  const ClosureOptions d = closure_options(sc);
  EXPECT_EQ(d.sizes, 5);
  EXPECT_EQ(d.eeff_lower_limit, EeffLowerLimit::Pair);
  EXPECT_EQ(d.r_series.mode, RSeriesMode::Printed);
  sc.set_from_assignment("closures.r_series=exact");
  sc.set_from_assignment("closures.eeff_lower_limit=singlet");
  const ClosureOptions o = closure_options(sc);
  EXPECT_EQ(o.r_series.mode, RSeriesMode::Exact);
  EXPECT_EQ(o.eeff_lower_limit, EeffLowerLimit::Singlet);
  EXPECT_EQ(parse_r_series("terms:7").terms, 7);
  EXPECT_THROW(parse_r_series("terms:0"), InvalidParameter);
  EXPECT_THROW(parse_r_series("terms:3x"), InvalidParameter);
  EXPECT_THROW(parse_r_series("full"), InvalidParameter);
  EXPECT_THROW(sc.set_from_assignment("closures.r_series=full"), InvalidParameter);
}

TEST(KineticMaxwellianExchange, OneSizeLunAndThreeQuartersOfIaDrag) {
  const double theta = 2e-4, n = 5e10, e = 0.7, g0 = 1.2;
  const IaSpecies s = size_k(1, theta, n);
  EXPECT_NEAR(maxwellian_energy_exchange(s, s, g0, e), ia_energy_exchange(s, s, g0, e),
              1e-13 * std::abs(ia_energy_exchange(s, s, g0, e)));
  IaSpecies b = size_k(3, theta, n);
  b.T = s.T;
  EXPECT_NEAR(ia_drag_coefficient(s, b, g0, e) / maxwellian_drag_coefficient(s, b, g0, e), 0.75, 1e-13);
  // elastic, unequal T: conservative and hot -> cold
  const IaSpecies c = size_k(3, theta, n);
  EXPECT_NEAR(maxwellian_energy_exchange(s, c, g0, 1.0) + maxwellian_energy_exchange(c, s, g0, 1.0), 0.0,
              1e-13 * std::abs(maxwellian_energy_exchange(s, c, g0, 1.0)));
  EXPECT_GT(maxwellian_energy_exchange(s, c, g0, 1.0), 0.0);  // T_c = 3 T_s
}
