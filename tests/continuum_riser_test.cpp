// Unit tests of src/continuum: population balance, inputs table, riser right-hand side.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "continuum/inputs_table.h"
#include "continuum/population_balance.h"
#include "continuum/riser_solver.h"
#include "core/error.h"
#include "kinetic/drag_bso.h"

using namespace cohbench;
using namespace cohbench::continuum;

namespace {
const std::string kSample = std::string(COHBENCH_SOURCE_DIR) + "/reference-data/sample-continuum-inputs.csv";

/// A five-size state away from equilibrium (n [1/m^3] summing to N0 in mass, u [m/s], theta [m^2/s^2]).
struct MixedState {
  Eigen::VectorXd n = Eigen::VectorXd(5), u = Eigen::VectorXd(5), th = Eigen::VectorXd(5);
  explicit MixedState(double N0) {
    n << 0.4, 0.1, 0.05, 0.03, 0.02;
    n *= N0 / (0.4 + 0.2 + 0.15 + 0.12 + 0.1);
    u << 0.2, 0.1, 0.0, -0.1, -0.3;
    th << 2e-3, 1e-3, 8e-4, 5e-4, 4e-4;
  }
};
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
  const MixedState m(N0);
  const Eigen::VectorXd& u = m.u;
  const std::vector<double> z = rhs.state_from_primitives(m.n, m.u, m.th, 0.6);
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

// ---- Direct steady solve (--solver steady|auto) -----------------------------------------------

namespace {
const std::vector<double> kRiserSweep = {0.0075, 0.01, 0.0125, 0.015, 0.0175, 0.02};

/// Every shipped continuum-inputs table in reference-data/ (the hand-made fixture and the
/// DEM ensemble's table).
std::vector<std::string> shipped_inputs_tables() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(COHBENCH_SOURCE_DIR) + "/reference-data")) {
    const std::string name = e.path().filename().string();
    if (name.size() > 4 && name.ends_with("continuum-inputs.csv")) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(ContinuumRiserSteady, AgreesWithTheTransientOnTheSweepForEveryShippedTable) {
  // The transient stops at residual R_t < steady_tol = 1e-6; the direct root is converged to
  // 1e-10. Same root: the measured |dphi_i|/phi_i must equal the linearised prediction
  // J^-1 G(x_transient) within the cross-check's bound (2 x prediction + 1e-9), and be at most
  // 10 R_t. The factor: the transient's end state lies ||J^-1|| R_t from the root; measured
  // max_i |dphi_i|/phi_i / R_t is 0.03-0.11 with the sample table and 0.8-4.8 with the
  // full-ensemble table (slowest decay rate 2.9 1/s at eps_s = 0.0075), docs/theory-riser.md
  // "Direct steady solve".
  const auto tables = shipped_inputs_tables();
  ASSERT_GE(tables.size(), 2u);
  for (const auto& table : tables) {
    const ContinuumInputs in = read_continuum_inputs(table, 5);
    for (double eps : kRiserSweep) {
      RiserParams p;
      p.eps_s = eps;
      const RiserRhs rhs(p, in);
      SteadyOptions o;
      o.solver = SteadySolver::Steady;
      o.cross_check = true;
      const RiserResult r = solve_steady(rhs, o);
      SCOPED_TRACE(table + " eps_s = " + std::to_string(eps));
      EXPECT_EQ(r.solver_used, "steady");
      EXPECT_LT(r.steady_residual, o.residual_tol);
      EXPECT_LT(r.mass_conservation_error, 1e-13);
      EXPECT_LT(r.max_growth_rate, 0.0);
      EXPECT_TRUE(r.cross_check_same_root);
      EXPECT_LE(r.cross_check_max_rel_diff_phi, 2.0 * r.cross_check_predicted_rel_diff_phi + 1e-9);
      EXPECT_LE(r.cross_check_max_rel_diff_phi, 10.0 * r.transient_residual);
      EXPECT_LE(r.cross_check_rel_diff_total_entrainment, 10.0 * r.transient_residual);
      EXPECT_TRUE(std::isnan(r.time_to_steady));
      EXPECT_DOUBLE_EQ(r.u_gas, p.target_gas_velocity);
      EXPECT_NEAR(r.phi.sum(), 1.0, 1e-13);
      for (int k = 0; k < 5; ++k) {
        EXPECT_GT(r.phi(k), 0.0);
        EXPECT_GT(r.theta(k), 0.0);
      }
    }
  }
}

TEST(ContinuumRiserSteady, ResidualFallsBelowEveryRequestedTolerance) {
  RiserParams p;
  p.eps_s = 0.0125;
  const RiserRhs rhs(p, read_continuum_inputs(kSample, 5));
  double prev_iter = 0;
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    SteadyOptions o;
    o.solver = SteadySolver::Steady;
    o.residual_tol = tol;
    const RiserResult r = solve_direct(rhs, o);
    EXPECT_LT(r.steady_residual, tol);
    EXPECT_GE(r.newton_iterations, prev_iter);
    prev_iter = r.newton_iterations;
    // the residual is the model's own: recompute it from the returned state
    std::vector<double> dz(r.state.size());
    rhs(r.state.data(), dz.data(), 0.0);
    EXPECT_DOUBLE_EQ(rhs.steady_residual(r.state.data(), dz.data()), r.steady_residual);
    // the momentum invariant (mass-weighted mean velocity = 0) holds to the same tolerance [m/s]
    const double mean_u = rhs.total_momentum(r.state.data()) / (p.rho_s * p.eps_s + p.rho_g * (1.0 - p.eps_s));
    EXPECT_LT(std::abs(mean_u), tol);
    EXPECT_LT(r.mass_conservation_error, 1e-14);
  }
}

TEST(ContinuumRiserSteady, PoorGuessFailsDirectlyAndAutoFallsBackToTheTransientWarmStart) {
  // A guess next to the T -> 0 absorbing state (ERRATA): all singlets at rest with
  // theta = 1e-14 m^2/s^2. Every rate scales with sqrt(T); plain Newton from there (no pseudo
  // time) stalls (its residual rises from 26 to ~7e3 and never returns below the start's).
  // auto must fall back to the transient warm start and find the transient's root (same bound
  // as the sweep test).
  RiserParams p;
  p.eps_s = 0.01;
  const RiserRhs rhs(p, read_continuum_inputs(kSample, 5));
  Eigen::VectorXd n = Eigen::VectorXd::Zero(5), u = Eigen::VectorXd::Zero(5), th = Eigen::VectorXd::Constant(5, 1e-14);
  n(0) = rhs.primaries_per_volume();
  SteadyOptions o;
  o.initial_guess = rhs.state_from_primitives(n, u, th, 0.0);
  o.initial_pseudo_dt = std::numeric_limits<double>::infinity();  // plain Newton
  o.max_iterations = 60;
  o.solver = SteadySolver::Steady;
  try {
    solve_direct(rhs, o);
    FAIL() << "Newton from the absorbing-state guess was expected to fail";
  } catch (const NumericalFailure& e) {
    EXPECT_NE(std::string(e.what()).find("direct steady solve failed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("eps_s = 0.01"), std::string::npos) << e.what();
  }
  EXPECT_THROW(solve_steady(rhs, o), NumericalFailure);
  o.solver = SteadySolver::Auto;
  const RiserResult a = solve_steady(rhs, o);
  EXPECT_EQ(a.solver_used, "steady_after_warm_start");
  EXPECT_FALSE(a.fallback_reason.empty());
  EXPECT_GT(a.warm_start_time, 0.0);
  EXPECT_LT(a.steady_residual, o.residual_tol);
  const RiserResult t = solve_transient(rhs);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(a.phi(k), t.phi(k), 10.0 * t.steady_residual * t.phi(k));
}

TEST(ContinuumRiserSteady, AutoOnOneSizeWithoutEnergyDynamicsStillReturnsTheSteadyState) {
  // One size with the collisional energy off: theta has no equation (a zero row of the
  // Jacobian), the slip balance is still a root. Whatever path auto takes, it must return the
  // transient's slip.
  RiserParams p;
  p.sizes = 1;
  p.aggregation = p.breakage = false;
  p.collisional_energy = false;
  p.eps_s = 0.01;
  const RiserRhs rhs(p, cohesionless_inputs(1, p.d1));
  const RiserResult a = solve_steady(rhs);
  const RiserResult t = solve_transient(rhs);
  EXPECT_NEAR(a.u(0), t.u(0), 1e-6) << a.solver_used << ": " << a.fallback_reason;
  EXPECT_LT(a.steady_residual, p.steady_tol);
}

TEST(ContinuumRiserSteady, BadOptionsAreRejectedNamingTheParameter) {
  RiserParams p;
  const RiserRhs rhs(p, read_continuum_inputs(kSample, 5));
  auto expect_named = [&](SteadyOptions o, const std::string& name) {
    try {
      solve_steady(rhs, o);
      ADD_FAILURE() << name << " accepted";
    } catch (const InvalidParameter& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  SteadyOptions o;
  o.residual_tol = 0;
  expect_named(o, "SteadyOptions.residual_tol");
  o = {};
  o.max_iterations = 0;
  expect_named(o, "SteadyOptions.max_iterations");
  o = {};
  o.stall_iterations = 0;
  expect_named(o, "SteadyOptions.stall_iterations");
  o = {};
  o.initial_pseudo_dt = -1;
  expect_named(o, "SteadyOptions.initial_pseudo_dt");
  o = {};
  o.empty_seed = 0.5;
  expect_named(o, "SteadyOptions.empty_seed");
  o = {};
  o.initial_guess = {1.0, 2.0};
  expect_named(o, "SteadyOptions.initial_guess");
  o = {};
  o.initial_guess = rhs.initial_state();
  o.initial_guess[3] = std::numeric_limits<double>::quiet_NaN();
  expect_named(o, "SteadyOptions.initial_guess[3]");
  try {
    parse_steady_solver("newton", "--solver");
    ADD_FAILURE();
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("--solver = 'newton'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_steady_solver("auto"), SteadySolver::Auto);
  EXPECT_STREQ(to_string(SteadySolver::Transient), "transient");
}

TEST(ContinuumRiserSteady, AbsorbingTZeroStateIsRejected) {
  // One cohesionless size without births and deaths: nothing generates granular energy, theta
  // cools for ever (Haff) and every relative rate scales with sqrt(theta), so the residual of
  // item 8 falls below a loose tolerance as theta -> 0. The direct solve must not return that
  // state as a steady state (ERRATA: "T = 0 ... is an absorbing state").
  RiserParams p;
  p.sizes = 1;
  p.aggregation = p.breakage = false;
  p.eps_s = 0.01;
  const RiserRhs rhs(p, cohesionless_inputs(1, p.d1));
  SteadyOptions o;
  o.solver = SteadySolver::Steady;
  o.residual_tol = 1e-4;
  o.max_iterations = 2000;
  o.stall_iterations = 2000;
  try {
    solve_direct(rhs, o);
    FAIL() << "the T -> 0 state was returned as a steady state";
  } catch (const NumericalFailure& e) {
    EXPECT_NE(std::string(e.what()).find("absorbing"), std::string::npos) << e.what();
  }
}

// The open choices figure4's explanation study runs: each does what its key says,
// and each keeps mass and momentum conserved.
TEST(ContinuumRiser, OpenChoicesDoWhatTheirKeysSay) {
  RiserParams p;
  p.eps_s = 0.01;  // on App. A's branch switch
  const auto in = read_continuum_inputs(kSample, 5);
  const RiserRhs base(p, in);
  const MixedState m(base.primaries_per_volume());
  const Eigen::VectorXd& u = m.u;
  const std::vector<double> z = base.state_from_primitives(m.n, m.u, m.th, 0.6);
  auto terms_of = [&](const RiserParams& q) {
    const RiserRhs rhs(q, in);
    std::vector<double> dz(z.size());
    RiserTerms t;
    rhs(z.data(), dz.data(), 0.0, &t);
    double dm = 0;
    for (int k = 0; k < 5; ++k) dm += (k + 1) * dz[static_cast<std::size_t>(k)];
    EXPECT_NEAR(dm, 0.0, 1e-13);
    return t;
  };
  const RiserTerms t0 = terms_of(p);
  // like pairs as printed: every i-i kernel doubled, the unlike ones unchanged
  RiserParams q = p;
  q.like_pairs_distinct = false;
  const RiserTerms t1 = terms_of(q);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double f = i == j ? 2.0 : 1.0;
      EXPECT_NEAR(t1.beta(i, j), f * t0.beta(i, j), 1e-12 * std::abs(t0.beta(i, j))) << i << "," << j;
      EXPECT_NEAR(t1.alpha(i, j), f * t0.alpha(i, j), 1e-12 * std::abs(t0.alpha(i, j))) << i << "," << j;
    }
  // no birth/death energy: that term is zero, the momentum it moves is not
  q = p;
  q.birth_death_energy = false;
  const RiserTerms t2 = terms_of(q);
  EXPECT_GT(t0.birth_energy.cwiseAbs().sum(), 0.0);
  EXPECT_EQ(t2.birth_energy.cwiseAbs().sum(), 0.0);
  EXPECT_EQ(t2.birth_momentum, t0.birth_momentum);
  // dense branch at eps_s = 0.01: App. A's F just above the switch, at each size's own Re
  q = p;
  q.drag_dense_at_switch = true;
  const RiserTerms t3 = terms_of(q);
  const double up = std::nextafter(kinetic::kBsoDiluteLimit, 1.0);
  // F jumps at the switch on the low-Re branches; both branches share F2 + F3 Re above their
  // transition, so the larger bodies (higher Re here) may see no jump
  EXPECT_GT(t3.k_gas(0), 1.05 * t0.k_gas(0));
  for (int i = 0; i < 5; ++i) {
    const double slip = 0.6 - u(i), di = p.d1 * std::cbrt(i + 1.0);
    const double f_dense = kinetic::bso_drag(up, kinetic::bso_reynolds(p.rho_g, p.mu_g, up, slip, di)).F;
    const double f_dilute = kinetic::bso_drag(0.01, kinetic::bso_reynolds(p.rho_g, p.mu_g, 0.01, slip, di)).F;
    EXPECT_GE(f_dense, f_dilute) << i;
    EXPECT_NEAR(t3.k_gas(i) / t0.k_gas(i), f_dense / f_dilute, 1e-9) << i;
  }
  // and nowhere else
  p.eps_s = 0.0125;
  q = p;
  q.drag_dense_at_switch = true;
  EXPECT_EQ(terms_of(q).k_gas, terms_of(p).k_gas);
}
