// Unit tests of src/continuum: population balance, inputs table, riser right-hand side.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "continuum/inputs_table.h"
#include "continuum/population_balance.h"
#include "continuum/riser_solver.h"
#include "core/error.h"

using namespace cohbench;
using namespace cohbench::continuum;

namespace {
const std::string kSample = std::string(COHBENCH_SOURCE_DIR) + "/reference-data/sample-continuum-inputs.csv";
}

TEST(ContinuumPbe, LiteralEqualsEventFormAndConservesMass) {
  const int S = 6;
  Eigen::VectorXd n(S);
  n << 3, 1, 0.5, 0.25, 2, 0.1;
  Eigen::MatrixXd b(S, S), a(S, S);
  for (int i = 0; i < S; ++i)
    for (int j = 0; j < S; ++j) {
      b(i, j) = 1.0 + 0.1 * (i + j);
      a(i, j) = 0.5 + 0.05 * i * j;
    }
  const PbeSources s = pbe_sources(n, b, a);
  const Eigen::VectorXd e = dndt_from_events(pair_event_rates(n, b, a));
  for (int i = 0; i < S; ++i) EXPECT_NEAR(s.dndt(i), e(i), 1e-12 * (1 + std::abs(e(i))));
  EXPECT_NEAR(primary_number_density(s.dndt), 0.0, 1e-12);
}

TEST(ContinuumPbe, Eq10UpperLimitExcludesOversizeProducts) {
  // S = 2: a doublet cannot aggregate (it would make a triplet), singlets can.
  Eigen::VectorXd n(2);
  n << 1.0, 1.0;
  const Eigen::MatrixXd b = Eigen::MatrixXd::Ones(2, 2), a = Eigen::MatrixXd::Zero(2, 2);
  const PbeSources s = pbe_sources(n, b, a);
  EXPECT_DOUBLE_EQ(s.death_aggregation(1), 0.0);
  EXPECT_DOUBLE_EQ(s.death_aggregation(0), 2.0);  // (1 + delta_11) beta_11 n_1 n_1
  EXPECT_DOUBLE_EQ(s.birth_aggregation(1), 1.0);  // 1/2 (1 + 1) beta_11 n_1^2
}

TEST(ContinuumPbe, SmoluchowskiSolutionConservesMassAndMatchesKnownValue) {
  double m = 0;
  for (int k = 1; k < 400; ++k) m += k * smoluchowski_constant_kernel(k, 1.0, 1.0, 2.0);
  EXPECT_NEAR(m, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(smoluchowski_constant_kernel(1, 1.0, 1.0, 2.0), 0.25);  // 1/(1 + 1)^2
}

TEST(ContinuumInputsTable, ReadsSampleAndRejectsBadTables) {
  const ContinuumInputs in = read_continuum_inputs(kSample, 5);
  EXPECT_EQ(in.sizes(), 5);
  EXPECT_DOUBLE_EQ(in.v_a_crit(0, 1), in.v_a_crit(1, 0));
  const std::string head = "i,j,v_a_crit_m_s,v_b_crit_m_s,d_coll_m\n";
  EXPECT_THROW(parse_continuum_inputs(Table::parse(head + "1,1,0.1,0.2,6e-5\n", "t"), 2, "t"), InvalidParameter);  // missing pairs
  EXPECT_THROW(parse_continuum_inputs(Table::parse(head + "2,1,0.1,0.2,6e-5\n", "t"), 2, "t"), InvalidParameter);  // i > j
  EXPECT_THROW(parse_continuum_inputs(Table::parse(head + "1,1,-0.1,0.2,6e-5\n", "t"), 1, "t"), InvalidParameter);
  EXPECT_THROW(parse_continuum_inputs(Table::parse("i,j,v_a_crit_m_s\n1,1,0.1\n", "t"), 1, "t"), InvalidParameter);
  try {
    parse_continuum_inputs(Table::parse(head + "1,1,0.1,0.2,6e-5\n1,1,0.1,0.2,6e-5\n", "t.csv"), 1, "t.csv");
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos);
  }
}

TEST(ContinuumRiser, ParamsValidationNamesTheField) {
  RiserParams p;
  p.eps_s = 0.7;
  try {
    validate(p);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("RiserParams.eps_s"), std::string::npos);
  }
}

TEST(ContinuumRiser, ForcesBalanceAndBirthsConserveMomentumAndMass) {
  RiserParams p;
  p.eps_s = 0.012;
  const RiserRhs rhs(p, read_continuum_inputs(kSample, 5));
  const double N0 = rhs.primaries_per_volume();
  Eigen::VectorXd n(5), u(5), th(5);
  n << 0.4, 0.1, 0.05, 0.03, 0.02;
  n *= N0 / (0.4 + 0.2 + 0.15 + 0.12 + 0.1);
  u << 0.2, 0.1, 0.0, -0.1, -0.3;
  th << 2e-3, 1e-3, 8e-4, 5e-4, 4e-4;
  const std::vector<double> z = rhs.state_from_primitives(n, u, th, 0.6);
  std::vector<double> dz(z.size());
  RiserTerms terms;
  rhs(z.data(), dz.data(), 0.0, &terms);
  // d/dt sum_i i n_i = 0 and d/dt (total momentum) = 0
  double dm = 0, dp = 0;
  for (int k = 0; k < 5; ++k) {
    dm += (k + 1) * dz[k];
    dp += dz[5 + k];
  }
  dp = dp * N0 * rhs.mass(0) + (1 - p.eps_s) * p.rho_g * dz[15];
  EXPECT_NEAR(dm, 0.0, 1e-13);
  EXPECT_NEAR(dp / (p.rho_s * p.eps_s * p.gravity), 0.0, 1e-12);
  // births/deaths and solid drag exchange momentum in pairs
  EXPECT_NEAR(terms.birth_momentum.sum() / terms.birth_momentum.cwiseAbs().sum(), 0.0, 1e-12);
  EXPECT_NEAR(terms.solid_drag.sum() / terms.solid_drag.cwiseAbs().sum(), 0.0, 1e-12);
  // drag generation equals the mean kinetic energy the solid drag removes (identity in the
  // model's own primitives, which differ from u by the O(w/phi) empty-size regularisation)
  const Eigen::VectorXd uq = rhs.primitives(z.data()).u;
  EXPECT_NEAR((uq - u).cwiseAbs().maxCoeff(), 0.0, 1e-10);
  double mean_loss = 0;
  for (int k = 0; k < 5; ++k) mean_loss -= uq(k) * terms.solid_drag(k);
  EXPECT_NEAR(terms.generation.sum(), mean_loss, 1e-12 * std::abs(mean_loss));
  EXPECT_GT(terms.generation.sum(), 0.0);
}

TEST(ContinuumRiser, EmptySizesStartConsistently) {
  RiserParams p;
  const RiserRhs rhs(p, read_continuum_inputs(kSample, 5));
  const std::vector<double> z = rhs.initial_state();
  const RiserPrimitives q = rhs.primitives(z.data());
  for (int k = 1; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(q.theta(k), p.initial_theta);  // mixture value for an empty size
    EXPECT_DOUBLE_EQ(q.u(k), 0.0);
  }
  std::vector<double> dz(z.size());
  rhs(z.data(), dz.data(), 0.0);
  EXPECT_GT(dz[1], 0.0);  // doublets are born
  EXPECT_GT(dz[11], 0.0); // and carry fluctuation energy
}

TEST(ContinuumRiser, GalileanShiftAndFluxes) {
  RiserParams p;
  p.sizes = 1;
  p.aggregation = p.breakage = false;
  p.collisional_energy = false;  // one size cools for ever otherwise (no generation)
  p.eps_s = 0.01;
  const RiserRhs rhs(p, cohesionless_inputs(1, p.d1));
  const RiserResult r = solve_steady(rhs);
  EXPECT_DOUBLE_EQ(r.u_gas, p.target_gas_velocity);
  EXPECT_NEAR(r.phi(0), 1.0, 1e-14);
  EXPECT_NEAR(r.entrainment(0), p.rho_s * p.eps_s * r.u(0), 1e-12);
  EXPECT_LT(r.steady_residual, p.steady_tol);
}
