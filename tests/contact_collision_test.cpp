// Unit tests: head-on binary collision driver (src/contact/binary_collision.h).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "cohesion/capillary_surrogates.h"
#include "contact/binary_collision.h"
#include "core/error.h"

using namespace cohbench;
using namespace cohbench::contact;

namespace {
Body glass() { return Body{32e-6, 2500.0 * M_PI / 6.0 * std::pow(64e-6, 3), 10e6, 0.3}; }
CollisionSetup setup(double e, DampingForce m, double v) {
  CollisionSetup s;
  s.pair = make_hertz_pair(glass(), glass(), e, m);
  s.impact_speed = v;
  return s;
}
}  // namespace

TEST(BinaryCollision, UndampedAdaptiveConservesEnergyAndMatchesHertzTime) {
  for (double v : {1e-3, 0.1, 3.0}) {
    const auto r = simulate_collision(setup(1.0, DampingForce::Clipped, v));
    EXPECT_NEAR(r.restitution, 1.0, 1e-8);
    EXPECT_NEAR(r.contact_time, r.hertz_contact_time, 1e-7 * r.hertz_contact_time);
    EXPECT_NEAR(r.max_overlap, hertz_max_overlap(setup(1.0, DampingForce::Clipped, v).pair, v), 1e-8 * r.max_overlap);
    EXPECT_FALSE(r.stuck);
  }
}

TEST(BinaryCollision, DampedRestitutionIsSpeedIndependent) {
  for (auto m : {DampingForce::Clipped, DampingForce::Tensile}) {
    const double e_ref = simulate_collision(setup(0.8, m, 0.01)).restitution;
    for (double v : {1e-4, 1e-2, 1.0}) EXPECT_NEAR(simulate_collision(setup(0.8, m, v)).restitution, e_ref, 1e-8);
  }
}

TEST(BinaryCollision, TensileGivesInputRestitutionClippedMore) {
  const double et = simulate_collision(setup(0.8, DampingForce::Tensile, 0.01)).restitution;
  const double ec = simulate_collision(setup(0.8, DampingForce::Clipped, 0.01)).restitution;
  EXPECT_NEAR(et, 0.8, 1e-6);
  EXPECT_GT(ec, et);
}

TEST(BinaryCollision, ForwardEulerGainsEnergy) {
  CollisionSetup s = setup(1.0, DampingForce::Clipped, 0.01);
  s.integrator = Integrator::ForwardEuler;
  s.steps_per_tc = 100;
  EXPECT_GT(simulate_collision(s).restitution, 1.01);
}

TEST(BinaryCollision, CohesionSticksSlowRebouncesFast) {
  auto ex = std::make_shared<const cohesion::CapillaryBridge>(cohesion::CapillaryParams{});
  const auto tab = cohesion::CapillaryForceTable::build(ex, cohesion::SurrogateKind::SqrtChebyshev);
  CollisionSetup s = setup(0.97, DampingForce::Clipped, 1e-4);
  s.cohesion = &tab;
  EXPECT_TRUE(simulate_collision(s).stuck);
  s.impact_speed = 0.1;
  const auto fast = simulate_collision(s);
  EXPECT_FALSE(fast.stuck);
  EXPECT_LT(fast.restitution, 0.9702);
  s.impact_speed = 0.01;
  const auto vc = find_critical_velocity(s, 1e-6);
  EXPECT_GT(vc.critical_velocity, 1e-4);
  EXPECT_LT(vc.critical_velocity, 0.1);
  s.impact_speed = vc.stuck_below;
  EXPECT_TRUE(simulate_collision(s).stuck);
  s.impact_speed = vc.rebound_above;
  EXPECT_FALSE(simulate_collision(s).stuck);
}

TEST(BinaryCollision, SquareWellClosure) {
  const double m = 1e-10, vc = 0.003, e = 0.97;
  const double dw = square_well_depth(m, vc, e);
  for (double v : {0.0031, 0.01, 1.0}) EXPECT_NEAR(square_well_restitution(v, m, dw, vc, e), e * std::sqrt(1 - vc * vc / (v * v)), 1e-12);
  EXPECT_EQ(square_well_restitution(vc, m, dw, vc, e), 0.0);
}

TEST(BinaryCollision, BadInputRejected) {
  EXPECT_THROW(parse_integrator("rk4"), InvalidParameter);
  CollisionSetup s = setup(0.9, DampingForce::Clipped, 0.0);
  EXPECT_THROW(simulate_collision(s), InvalidParameter);
  s.impact_speed = 0.1;
  s.steps_per_tc = 2;
  EXPECT_THROW(simulate_collision(s), InvalidParameter);
}
