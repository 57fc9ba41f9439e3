// Unit tests: Hertz contact with delta^1/4 damping (src/contact/hertz.h).
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "contact/hertz.h"
#include "core/error.h"

using namespace cohbench;
using namespace cohbench::contact;

namespace {
Body glass() { return Body{32e-6, 2500.0 * M_PI / 6.0 * std::pow(64e-6, 3), 10e6, 0.3}; }
}  // namespace

TEST(HertzEffective, ModulusUsesOneMinusNuSquaredPerBody) {
  const Body a = glass();
  Body b = a;
  b.youngs_modulus = 70e9;
  b.poisson_ratio = 0.2;
  EXPECT_NEAR(effective_modulus(a, a), 10e6 / (2.0 * (1 - 0.09)), 1e-9 * 10e6);
  const double expect = 1.0 / ((1 - 0.09) / 10e6 + (1 - 0.04) / 70e9);
  EXPECT_NEAR(effective_modulus(a, b), expect, 1e-12 * expect);
  EXPECT_DOUBLE_EQ(effective_modulus(a, b), effective_modulus(b, a));
}

TEST(HertzEffective, RadiusAndMassOfUnlikeBodies) {
  Body a = glass(), b = glass();
  b.radius = 3 * a.radius;
  b.mass = 27 * a.mass;
  EXPECT_NEAR(effective_radius(a, b), 0.75 * a.radius, 1e-18);
  EXPECT_NEAR(effective_mass(a, b), 27.0 / 28.0 * a.mass, 1e-25);
}

TEST(HertzDamping, EqualsLiggghtsForm) {
  // LIGGGHTS: eta = -2 sqrt(5/6) beta sqrt(S_n m), S_n = 2 E sqrt(R delta), beta = ln e / sqrt(ln^2 e + pi^2).
  const HertzPair p = make_hertz_pair(glass(), glass(), 0.97, DampingForce::Clipped);
  for (double delta : {1e-9, 5e-8, 1e-6}) {
    const double ln_e = std::log(0.97);
    const double beta = ln_e / std::sqrt(ln_e * ln_e + M_PI * M_PI);
    const double sn = 2.0 * p.e_eff * std::sqrt(p.r_eff * delta);
    const double eta = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * p.m_eff);
    EXPECT_NEAR(p.damping_coefficient(delta), eta, 1e-12 * eta);
  }
  EXPECT_EQ(make_hertz_pair(glass(), glass(), 1.0, DampingForce::Clipped).c_damp, 0.0);
}

TEST(HertzForce, ScalesWithOverlapToThreeHalves) {
  const HertzPair p = make_hertz_pair(glass(), glass(), 0.97, DampingForce::Clipped);
  for (double d : {1e-9, 1e-8, 1e-7}) EXPECT_NEAR(p.normal_force(2 * d, 0) / p.normal_force(d, 0), std::pow(2.0, 1.5), 1e-12);
  EXPECT_NEAR(p.elastic_force(1e-7), 4.0 / 3.0 * p.e_eff * std::sqrt(p.r_eff) * std::pow(1e-7, 1.5), 1e-20);
}

TEST(HertzForce, ZeroOutOfContact) {
  const HertzPair p = make_hertz_pair(glass(), glass(), 0.5, DampingForce::Tensile);
  EXPECT_EQ(p.normal_force(0.0, 1.0), 0.0);
  EXPECT_EQ(p.normal_force(-1e-9, -1.0), 0.0);
}

TEST(HertzForce, ClippedNeverAttractiveTensileMay) {
  const HertzPair c = make_hertz_pair(glass(), glass(), 0.5, DampingForce::Clipped);
  HertzPair t = c;
  t.mode = DampingForce::Tensile;
  const double delta = 1e-10, rate = -1.0;  // separating fast at tiny overlap: damping dominates
  EXPECT_LT(t.normal_force(delta, rate), 0.0);
  EXPECT_EQ(c.normal_force(delta, rate), 0.0);
  EXPECT_EQ(c.normal_force(1e-7, 0.01), t.normal_force(1e-7, 0.01));
}

TEST(HertzImpact, ContactTimePrefactorMatchesQuadrature) {
  // I = int_0^1 (1 - x^{5/2})^{-1/2} dx by GSL QAWS with the (1 - x)^{-1/2} end weight.
  gsl_integration_qaws_table* tab = gsl_integration_qaws_table_alloc(0.0, -0.5, 0, 0);
  gsl_integration_workspace* ws = gsl_integration_workspace_alloc(200);
  gsl_function f;
  f.function = [](double x, void*) { return x < 1 ? std::pow((1 - std::pow(x, 2.5)) / (1 - x), -0.5) : std::sqrt(0.4); };
  f.params = nullptr;
  double res = 0, err = 0;
  gsl_integration_qaws(&f, 0.0, 1.0, tab, 0.0, 1e-12, 200, ws, &res, &err);
  gsl_integration_workspace_free(ws);
  gsl_integration_qaws_table_free(tab);
  EXPECT_NEAR(hertz_contact_time_prefactor(), 2.0 * res, 1e-10);
  EXPECT_NEAR(hertz_contact_time_prefactor(), 2.9432, 1e-4);
}

TEST(HertzImpact, MaxOverlapFromEnergyBalance) {
  const HertzPair p = make_hertz_pair(glass(), glass(), 0.97, DampingForce::Clipped);
  const double v = 0.1, d = hertz_max_overlap(p, v);
  EXPECT_NEAR(p.elastic_energy(d), 0.5 * p.m_eff * v * v, 1e-12 * 0.5 * p.m_eff * v * v);
  EXPECT_THROW(hertz_max_overlap(p, 0.0), InvalidParameter);
}

TEST(HertzValidate, RejectsBadBodyNamingField) {
  Body b = glass();
  b.poisson_ratio = 0.5;
  try {
    validate(b);
    FAIL() << "no throw";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("poisson_ratio"), std::string::npos);
  }
  EXPECT_THROW(make_hertz_pair(glass(), glass(), 0.0, DampingForce::Clipped), InvalidParameter);
  EXPECT_THROW(make_hertz_pair(glass(), glass(), 1.1, DampingForce::Clipped), InvalidParameter);
  EXPECT_THROW(parse_damping_force("sticky"), InvalidParameter);
}
