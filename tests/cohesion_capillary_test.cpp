// Unit tests: capillary bridge exact solution and surrogates (src/cohesion).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "cohesion/capillary_bridge.h"
#include "cohesion/capillary_surrogates.h"
#include "core/error.h"

using namespace cohbench;
using namespace cohbench::cohesion;

namespace {
const CapillaryBridge& paper() {
  static const CapillaryBridge b{CapillaryParams{}};
  return b;
}
}  // namespace

TEST(CapillaryBridge, Eq4EqualsEq5AtSolvedGeometry) {
  const auto& b = paper();
  for (int i = 0; i <= 50; ++i) {
    const double d = b.min_separation() + (b.rupture_distance() - b.min_separation()) * i / 50.0;
    const BridgeGeometry g = b.solve(d);
    EXPECT_LT(std::abs(b.eq5_residual(g)), 1e-12) << d;
    EXPECT_GT(g.a1, 0);
    EXPECT_GT(g.a2, 0);
    EXPECT_NEAR(g.separation, d, 1e-9 * d);
  }
}

TEST(CapillaryBridge, PaperValues) {
  const auto& b = paper();
  EXPECT_NEAR(b.asperity_radius(), 369e-9 * 369e-9 / (32 * 1.817 * 2.411e-9), 1e-18);
  EXPECT_NEAR(b.laplace_pressure(), -5.56e4 * 8.314 * 300 * std::log(0.1), 1e-3);
  EXPECT_TRUE(b.cohesive());
  EXPECT_GT(b.rupture_distance(), b.min_separation());
}

TEST(CapillaryBridge, RuptureIsMaximumOfDofBeta) {
  const auto& b = paper();
  const BridgeGeometry r = b.rupture_geometry();
  for (double f : {0.9, 0.99, 0.999, 1.001, 1.01, 1.1}) EXPECT_LE(b.at_angle(r.beta * f).separation, r.separation);
}

TEST(CapillaryBridge, AtAndJustPastRupture) {
  const auto& b = paper();
  const double dr = b.rupture_distance();
  EXPECT_NEAR(b.force(dr), b.rupture_geometry().force, 1e-15);
  EXPECT_GT(b.force(dr), 0);
  EXPECT_EQ(b.force(std::nextafter(dr, 1.0)), 0.0);
  EXPECT_EQ(b.force(2 * dr), 0.0);
  const double just_below = b.force(dr * (1 - 1e-12));
  EXPECT_TRUE(std::isfinite(just_below));
  EXPECT_NEAR(just_below, b.rupture_geometry().force, 1e-3 * b.rupture_geometry().force);
  EXPECT_EQ(b.force(std::numeric_limits<double>::quiet_NaN()), 0.0);
}

TEST(CapillaryBridge, PlateauForOverlapAndBelowMinSeparation) {
  const auto& b = paper();
  const double fmin = b.force(b.min_separation());
  EXPECT_EQ(b.force(0.0), fmin);
  EXPECT_EQ(b.force(-1e-7), fmin);
  EXPECT_EQ(b.force(0.5 * b.min_separation()), fmin);
}

TEST(CapillaryBridge, ForceDecreasesMonotonically) {
  const auto& b = paper();
  double prev = b.force(b.min_separation());
  for (int i = 1; i <= 200; ++i) {
    const double f = b.force(b.min_separation() + (b.rupture_distance() - b.min_separation()) * i / 200.0);
    EXPECT_LT(f, prev);
    prev = f;
  }
}

TEST(CapillaryBridge, CohesiveEnergyMatchesStieltjesSumInBeta) {
  // Independent route: W = sum F_mid (D_k - D_{k+1}) along the large-beta branch (smooth in beta).
  const auto& b = paper();
  const double b0 = b.rupture_geometry().beta, b1 = b.solve(b.min_separation()).beta;
  const int n = 20000;
  double w = 0;
  for (int k = 0; k < n; ++k) {
    const BridgeGeometry g0 = b.at_angle(b0 + (b1 - b0) * k / n), g1 = b.at_angle(b0 + (b1 - b0) * (k + 1) / n);
    const BridgeGeometry gm = b.at_angle(b0 + (b1 - b0) * (k + 0.5) / n);
    w += gm.force * (g0.separation - g1.separation);
  }
  EXPECT_NEAR(b.cohesive_energy(), w, 1e-7 * w);
}

TEST(CapillaryValidity, HumidityNearBothEnds) {
  CapillaryParams p;
  p.relative_humidity = kRelativeHumidityMax;
  const CapillaryBridge hi(p);
  EXPECT_TRUE(hi.cohesive());
  EXPECT_TRUE(std::isfinite(hi.cohesive_energy()));
  EXPECT_LT(std::abs(hi.eq5_residual(hi.solve(p.min_separation))), 1e-12);
  p.relative_humidity = kRelativeHumidityMin;
  const CapillaryBridge lo(p);  // the bridge ruptures below D_min: no cohesion, no error
  EXPECT_FALSE(lo.cohesive());
  EXPECT_EQ(lo.force(0.0), 0.0);
  EXPECT_EQ(lo.cohesive_energy(), 0.0);
  for (double bad : {0.0, 0.995, 1.0, -0.1, 5e-7}) {
    p.relative_humidity = bad;
    try {
      validate(p);
      FAIL() << bad;
    } catch (const InvalidParameter& e) {
      EXPECT_NE(std::string(e.what()).find("relative_humidity"), std::string::npos);
    }
  }
}

TEST(CapillaryValidity, ExtremeRoughness) {
  for (double rms : {1e-7, 1e-12}) {
    CapillaryParams p;
    p.asperity_rms = rms;
    const CapillaryBridge b(p);
    EXPECT_TRUE(std::isfinite(b.force(0.0)));
    EXPECT_TRUE(std::isfinite(b.rupture_distance()));
    if (b.cohesive()) {
      EXPECT_LT(std::abs(b.eq5_residual(b.solve(p.min_separation))), 1e-10);
    }
  }
}

TEST(CapillaryValidity, ParticleRadiusReadingHasNoCohesion) {
  CapillaryParams p;
  p.radius_reading = RadiusReading::Particle;
  const CapillaryBridge b(p);
  EXPECT_FALSE(b.cohesive());
  EXPECT_LT(b.rupture_distance(), p.min_separation);
  EXPECT_EQ(b.force(p.min_separation), 0.0);
  EXPECT_THROW(b.solve(p.min_separation), InvalidParameter);
}

TEST(CapillarySurrogate, SqrtChebyshevIsAccurate) {
  auto ex = std::make_shared<const CapillaryBridge>(CapillaryParams{});
  const auto t = CapillaryForceTable::build(ex, SurrogateKind::SqrtChebyshev, kDefaultChebyshevOrder);
  double worst = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double d = ex->min_separation() + (ex->rupture_distance() - ex->min_separation()) * i / 1000.0;
    worst = std::max(worst, std::abs(t.force(d) / ex->force(d) - 1));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(t.cohesive_energy(), ex->cohesive_energy(), 1e-9 * ex->cohesive_energy());
  EXPECT_EQ(t.force(std::nextafter(ex->rupture_distance(), 1.0)), 0.0);
  EXPECT_EQ(t.force(-1e-8), t.plateau_force());
}

TEST(CapillarySurrogate, PaperPolynomialMissesRupture) {
  // The paper's quintic cannot follow sqrt(D_r - D): documented, measured limitation.
  auto ex = std::make_shared<const CapillaryBridge>(CapillaryParams{});
  const auto t = CapillaryForceTable::build(ex, SurrogateKind::Polynomial5);
  EXPECT_GT(std::abs(t.force(ex->rupture_distance()) / ex->force(ex->rupture_distance()) - 1), 0.05);
  EXPECT_LT(std::abs(t.cohesive_energy() / ex->cohesive_energy() - 1), 1e-2);
  EXPECT_EQ(t.force(2 * ex->rupture_distance()), 0.0);
}

TEST(CapillarySurrogate, BadChoicesRejected) {
  auto ex = std::make_shared<const CapillaryBridge>(CapillaryParams{});
  EXPECT_THROW(CapillaryForceTable::build(ex, SurrogateKind::SqrtChebyshev, 1), InvalidParameter);
  EXPECT_THROW(parse_surrogate_kind("spline"), InvalidParameter);
  EXPECT_EQ(CapillaryForceTable().force(0.0), 0.0);
}
