// Unit tests of the riser coupling room (src/coupling) and of the engine's box policy and
// external-force hook (src/dem/system.h) that it relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <numeric>
#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "coupling/filter.h"
#include "coupling/riser_dem.h"
#include "coupling/self_response.h"
#include "dem/system.h"
#include "kinetic/drag_bso.h"
#include "scene/scene.h"

using namespace cohbench;
using namespace cohbench::coupling;

namespace {

gas::PeriodicGrid small_grid() { return gas::PeriodicGrid(gas::GridSpec{{1.0e-3, 2.0e-3, 0.8e-3}, {8, 16, 6}}); }

struct Cloud {
  std::vector<double> x, y, z, q;
};
Cloud cloud(std::size_t n, const gas::PeriodicGrid& g, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.x.push_back(u(rng) * g.length(0));
    c.y.push_back(u(rng) * g.length(1));
    c.z.push_back(u(rng) * g.length(2));
    c.q.push_back(u(rng) - 0.3);
  }
  return c;
}

// The riser scene in a box of 8 x 16 x 8 cells of 2 d_1 at eps_s = 0.02, cohesion off.
scene::Scene small_noncohesive_riser() {
  scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  sc.set("riser.width", 8 * 128e-6);
  sc.set("riser.height", 16 * 128e-6);
  sc.set("riser.solids_fraction", 0.02);
  sc.set("cohesion.enabled", false);
  return sc;
}

}  // namespace

TEST(GridFilter, RowsAndColumnsSumToOneAndItIsSymmetric) {
  const auto g = small_grid();
  const GridFilter f(g, 1.7e-4);  // wraps the 6-cell axis
  std::vector<double> field(g.size(), 0.0);
  field[g.index(3, 5, 2)] = 1.0;
  f.apply(field);
  const double sum = std::accumulate(field.begin(), field.end(), 0.0);
  EXPECT_NEAR(sum, 1.0, 1e-14);
  // symmetry: <G e_a, e_b> = <e_a, G e_b>
  std::vector<double> other(g.size(), 0.0);
  other[g.index(7, 0, 5)] = 1.0;
  f.apply(other);
  EXPECT_NEAR(field[g.index(7, 0, 5)], other[g.index(3, 5, 2)], 1e-17);
}

TEST(GridFilter, ApplyIsTheSeparableCirculantSum) {
  // G f = sum_{p,q,r} G_x(p) G_y(q) G_z(r) f(i+p, j+q, k+r), periodic, on a grid whose kernel wraps
  // one axis (6 cells) and not the others: the fast layout must give the textbook triple sum.
  const auto g = small_grid();
  for (const double sigma : {1.7e-4, 0.6e-4}) {
    const GridFilter flt(g, sigma);
    std::vector<double> f(g.size());
    for (std::size_t k = 0; k < f.size(); ++k) f[k] = std::sin(0.37 * static_cast<double>(k)) + 0.2 * std::cos(1.3 * k);
    std::vector<double> fast = f;
    flt.apply(fast);
    const int nx = g.n(0), ny = g.n(1), nz = g.n(2);
    double worst = 0.0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          double s = 0.0;
          for (int r = 0; r < nz; ++r)
            for (int q = 0; q < ny; ++q)
              for (int p = 0; p < nx; ++p)
                s += flt.entry(0, p - i) * flt.entry(1, q - j) * flt.entry(2, r - k) * f[g.index(p, q, r)];
          worst = std::max(worst, std::abs(s - fast[g.index(i, j, k)]));
        }
    EXPECT_LT(worst, 1e-14) << "sigma = " << sigma;
  }
}

TEST(GridFilter, RefusesNegativeWidth) { EXPECT_THROW(GridFilter(small_grid(), -1.0), InvalidParameter); }

TEST(Transfer, DepositConservesAndGatherIsItsTranspose) {
  const auto g = small_grid();
  Transfer t(g, 1.3e-4);
  const auto c = cloud(37, g, 5);
  t.set_positions(c.x.data(), c.y.data(), c.z.data(), c.q.size());
  std::vector<double> field;
  t.deposit(c.q, field);
  const double total = std::accumulate(field.begin(), field.end(), 0.0) * g.cell_volume();
  EXPECT_NEAR(total, std::accumulate(c.q.begin(), c.q.end(), 0.0), 1e-13);
  // <T G f, q> = <f, G T^T q> V_cell for any cell field f
  std::vector<double> f(g.size());
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = std::sin(0.37 * static_cast<double>(k)) + 0.1;
  std::vector<double> at;
  t.gather(f, at);
  double lhs = 0.0, rhs = 0.0;
  for (std::size_t i = 0; i < at.size(); ++i) lhs += at[i] * c.q[i];
  for (std::size_t k = 0; k < f.size(); ++k) rhs += f[k] * field[k] * g.cell_volume();
  EXPECT_NEAR(lhs, rhs, 1e-12 * std::abs(lhs));
  // faces: sum of the deposited source x V_cell = sum of the forces; transposition again
  for (int a = 0; a < 3; ++a) {
    std::vector<double> s(g.size(), 0.0);
    t.deposit_face(c.q, a, s);
    EXPECT_NEAR(std::accumulate(s.begin(), s.end(), 0.0) * g.cell_volume(), std::accumulate(c.q.begin(), c.q.end(), 0.0),
                1e-13);
    t.gather_face(f, a, at);
    double l2 = 0.0, r2 = 0.0;
    for (std::size_t i = 0; i < at.size(); ++i) l2 += at[i] * c.q[i];
    for (std::size_t k = 0; k < f.size(); ++k) r2 += f[k] * s[k] * g.cell_volume();
    EXPECT_NEAR(l2, r2, 1e-12 * std::abs(l2)) << "axis " << a;
  }
}

// The riser filters its gas fields once per gas step and interpolates them at every coupling
// interval. Each half against its definition, computed here from the filter and the stencils
// (G f; G A_cf u with A_cf the mean of a cell's two faces; T g = sum of the 27 stencil weights
// times g), and the gather as the two halves, bit for bit, at two sets of positions.
TEST(Transfer, FilterOnceThenInterpolateIsTheGatherBitForBit) {
  const auto g = small_grid();
  Transfer t(g, 1.3e-4);
  std::vector<double> f(g.size());
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = std::cos(0.21 * static_cast<double>(k)) + 0.3;
  std::vector<double> gc, gf, at, at2;
  t.filter_cells(f, gc);
  t.filter_faces(f, 1, gf);
  std::vector<double> gc_ref = f, gf_ref(g.size());
  t.filter().apply(gc_ref);
  for (std::size_t c = 0; c < g.size(); ++c) gf_ref[c] = 0.5 * (f[c] + f[g.plus(c, 1)]);
  t.filter().apply(gf_ref);
  EXPECT_EQ(gc, gc_ref);
  EXPECT_EQ(gf, gf_ref);
  for (unsigned seed : {5u, 11u}) {
    const auto c = cloud(29, g, seed);
    t.set_positions(c.x.data(), c.y.data(), c.z.data(), c.q.size());
    t.interpolate(gc, at2);
    ASSERT_EQ(at2.size(), c.q.size());
    for (std::size_t i = 0; i < at2.size(); ++i) {
      const auto st = t.stencil(c.x[i], c.y[i], c.z[i]);
      double ref = 0.0;
      for (std::size_t k = 0; k < 27; ++k) ref += st.weight[k] * gc[st.index[k]];
      EXPECT_NEAR(at2[i], ref, 1e-14 * std::abs(ref));
    }
    t.gather(f, at);
    EXPECT_EQ(at, at2);
    t.gather_face(f, 1, at);
    t.interpolate(gf, at2);
    EXPECT_EQ(at, at2);
  }
}

TEST(Transfer, SelfWeightIsTheOwnContributionToTheGatheredDeposit) {
  const auto g = small_grid();
  Transfer t(g, 1.3e-4);
  const auto c = cloud(3, g, 9);
  for (std::size_t i = 0; i < 3; ++i) {
    t.set_positions(&c.x[i], &c.y[i], &c.z[i], 1);
    std::vector<double> field, at, self;
    t.deposit(std::vector<double>{1.0}, field);
    t.gather(field, at);
    t.self_weight(self);
    EXPECT_NEAR(self[0], at[0], 1e-10 * at[0]);
  }
}

TEST(Transfer, GatheredDepositIsNearlyIndependentOfThePositionInTheCell) {
  // sigma = 1.5 h, quadratic B-spline: moments up to the second are position independent; the
  // fourth-moment remainder measured 0.46 % (cloud-in-cell: 20 %). The bound, 1 %, keeps the
  // self-response correction (about 15 % of the slip at sigma = 3 d) within 0.15 % of the slip.
  const gas::PeriodicGrid g(gas::GridSpec{{16 * 1e-4, 16 * 1e-4, 16 * 1e-4}, {16, 16, 16}});
  Transfer t(g, 1.5e-4);
  std::vector<double> self;
  double first = 0.0;
  for (double f : {0.0, 0.25, 0.5, 0.77}) {
    const double x = (5 + f) * 1e-4, y = (7 + 0.3 * f) * 1e-4, z = (2 + 0.9 * f) * 1e-4;
    t.set_positions(&x, &y, &z, 1);
    t.self_weight(self);
    if (first == 0.0) first = self[0];
    EXPECT_NEAR(self[0], first, 1e-2 * first) << "fraction " << f;
  }
}

TEST(SelfResponse, StokesLimitMatchesTheContinuousGaussianBlob) {
  // Large periodic box, fine grid relative to sigma: the mode sum tends to the force-coupling
  // value u = F / (6 pi mu a), a = sqrt(pi) s, for a Gaussian envelope of standard deviation
  // s^2 = sigma^2 + h^2/4 (filter + quadratic B-spline), reduced by the periodic images
  // (Hasimoto 1959, simple cubic lattice: 1 - 2.837 a/L); check to 2 %.
  const double h = 1e-4, L = 64 * h, sigma = 2.0 * h;
  const gas::PeriodicGrid g(gas::GridSpec{{L, L, L}, {64, 64, 64}});
  const GridFilter f(g, sigma);
  SelfResponseParams p;
  p.points = 2;
  const SelfResponse s(f, p);
  const auto m = s.exact(0.0);
  const double a = std::sqrt(3.14159265358979) * std::sqrt(sigma * sigma + 0.25 * h * h);
  const double blob = (1.0 - 2.837 * a / L) / (6.0 * 3.14159265358979 * p.viscosity_pa_s * a);
  EXPECT_NEAR(m[0], blob, 0.02 * blob);
  EXPECT_NEAR(m[1], m[0], 1e-12 * m[0]);  // cubic box: isotropic at U = 0
  // Oseen: advection screens the disturbance
  const auto mo = s.exact(0.5);
  EXPECT_LT(mo[1], m[1]);
  EXPECT_LT(mo[0], m[0]);
}

TEST(DemBoxPolicy, RectangularPeriodicBoxMatchesBruteForce) {
  dem::DemConfig c;
  c.box_lengths_m = {1.1e-3, 2.3e-3, 0.9e-3};
  c.dt_s = 1e-8;
  std::vector<dem::Particle> ps;
  const double r = 32e-6, m = 2500 * 4.18879 * r * r * r;
  // pairs across each periodic face, overlapping
  const double xs[6][3] = {{5e-6, 1e-3, 4e-4},  {1.1e-3 - 5e-5, 1e-3, 4e-4},   {5e-4, 3e-6, 4e-4},
                           {5e-4, 2.3e-3 - 6e-5, 4.1e-4}, {2e-4, 1.5e-3, 1e-6}, {2e-4, 1.5e-3, 0.9e-3 - 6e-5}};
  for (int i = 0; i < 6; ++i) {
    dem::Particle p;
    p.id = i;
    p.radius_m = r;
    p.mass_kg = m;
    p.position_m = {xs[i][0], xs[i][1], xs[i][2]};
    p.velocity_m_s = {0.01 * i, -0.02 * i, 0.0};
    ps.push_back(p);
  }
  dem::DemSystem s(c, ps);
  std::vector<double> fx, fy, fz;
  s.brute_force_forces(fx, fy, fz);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NE(s.fx()[i] * s.fx()[i] + s.fy()[i] * s.fy()[i] + s.fz()[i] * s.fz()[i], 0.0) << i;
    EXPECT_NEAR(s.fx()[i], fx[i], 1e-12 * std::abs(fx[i]) + 1e-20);
    EXPECT_NEAR(s.fy()[i], fy[i], 1e-12 * std::abs(fy[i]) + 1e-20);
    EXPECT_NEAR(s.fz()[i], fz[i], 1e-12 * std::abs(fz[i]) + 1e-20);
  }
  const auto b = s.box_lengths();
  EXPECT_EQ(b[1], 2.3e-3);
}

TEST(DemBoxPolicy, RejectsANonPositiveEdge) {
  dem::DemConfig c;
  c.box_lengths_m = {1e-3, 0.0, 1e-3};
  c.dt_s = 1e-8;
  EXPECT_THROW(dem::validate(c), InvalidParameter);
}

TEST(DemExternalForce, ConstantForceGivesUniformAcceleration) {
  dem::DemConfig c;
  c.box_lengths_m = {1e-3, 4e-3, 1e-3};
  c.dt_s = 1e-6;
  dem::Particle p;
  p.radius_m = 32e-6;
  p.mass_kg = 1e-9;
  p.position_m = {5e-4, 2e-3, 5e-4};
  dem::DemSystem s(c, {p});
  s.set_external_force([](const dem::DemSystem&, double*, double* fy, double*) { fy[0] += -9.81e-9; });
  s.refresh_forces();
  for (int k = 0; k < 1000; ++k) s.step();
  EXPECT_NEAR(s.vy()[0], -9.81 * 1e-3, 1e-15);  // semi-implicit Euler: exact for a constant force
  // wrapped through the bottom face: y = 2e-3 - g t^2/2 (+ O(dt)) stays in [0, L_y)
  EXPECT_GE(s.y()[0], 0.0);
  EXPECT_LT(s.y()[0], 4e-3);
}

TEST(RiserDem, SpecFromTheSceneBalancesTheWeightAndRefusesBadValues) {
  scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  const auto spec = riser_dem_spec(sc, 0);
  EXPECT_EQ(spec.grid.cells[0], 25);
  EXPECT_EQ(spec.grid.cells[1], 112);
  const double vol = spec.box_m[0] * spec.box_m[1] * spec.box_m[2];
  const double vs = spec.particles * 3.14159265358979 / 6 * std::pow(spec.diameter_m, 3);
  EXPECT_NEAR(spec.gas.mean_pressure_gradient[1] * vol,
              -(spec.gas.density * (vol - vs) + spec.density_kg_m3 * vs) * spec.gravity_m_s2, 1e-12);
  EXPECT_NEAR(spec.solids_fraction, 0.01, 1e-4);
  EXPECT_THROW(riser_dem_spec(sc, -3), InvalidParameter);
  sc.set("riser.averaging_start", 2.0);
  EXPECT_THROW(riser_dem_spec(sc, 0), InvalidParameter);
}

TEST(RiserDem, HomogeneousSlipSolvesItsForceBalanceAtAnyFraction) {
  const auto spec = riser_dem_spec(scene::Scene::embedded(scene::kRiserScene), 0);
  const double vp = 3.14159265358979 / 6 * std::pow(spec.diameter_m, 3);
  const double net = vp * (spec.density_kg_m3 - spec.gas.density) * spec.gravity_m_s2 * (1 - spec.solids_fraction);
  for (double phi : {0.0, 0.01, 0.02, 0.3, 0.55}) {  // 0.3, 0.55: the Stokes slip is no upper bound there
    const double s = homogeneous_slip(spec, phi);
    const double F = kinetic::bso_drag(phi, kinetic::bso_reynolds(spec.gas.density, spec.gas.viscosity, phi, s, spec.diameter_m)).F;
    EXPECT_NEAR(kinetic::bso_particle_drag_coefficient(spec.gas.viscosity, phi, spec.diameter_m, F) * s, net, 1e-9 * net) << phi;
  }
  EXPECT_THROW(homogeneous_slip(spec, 0.7), InvalidParameter);
}

TEST(RiserDem, MomentumAndGasMassAreConservedToRoundOff) {
  // both Heun forms, and several coupling intervals per gas step (the drag impulses of M intervals
  // deposited with their own stencils, the pressure impulse spread over the M intervals)
  const std::pair<const char*, long> cases[] = {{"heun", 1}, {"heun_incremental", 1}, {"heun_incremental", 2}, {"heun", 3}};
  for (const auto& [scheme, intervals] : cases) {
  SCOPED_TRACE(std::string(scheme) + ", intervals per gas step " + std::to_string(intervals));
  scene::Scene sc = small_noncohesive_riser();
  sc.set("riser.gas_scheme", std::string(scheme));
  sc.set("riser.intervals_per_gas_step", intervals);
  const auto spec = riser_dem_spec(sc, 0);
  EXPECT_EQ(spec.intervals_per_gas_step, intervals);
  dem::InitialState init;
  init.particles = spec.particles;
  init.random_velocity_m_s = 0.0;
  RiserDem r(spec, dem::random_particles(spec.dem, init, 7));
  for (int k = 0; k < 20; ++k) r.advance();
  const auto s = r.sample();
  EXPECT_LT(s.momentum_balance, 1e-12);
  EXPECT_LT(s.gas_mass_error, 1e-13);
  EXPECT_GT(s.slip[0], 0.0);  // the gas flows up past the falling particles
  // checkpoint round trip continues bit for bit
  const Json state = r.state();
  RiserDem q(spec, dem::random_particles(spec.dem, init, 7));
  q.restore(state);
  r.advance();
  q.advance();
  EXPECT_EQ(r.system().vy(), q.system().vy());
  EXPECT_EQ(r.gas().velocity(1), q.gas().velocity(1));
  }
}

// riser.intervals_per_gas_step = M (riser_dem.h, docs/theory-riser-dem.md "The gas step"): one
// advance() is one gas step of M intervals of K DEM steps, M K dt <= the fraction of the stable
// step; the drag the gas receives is the mean over the gas step; a lone particle still settles at
// the isolated terminal slip with the gas step twice the interval.
TEST(RiserDem, SeveralIntervalsPerGasStepMakeOneGasStepOfTheirSum) {
  scene::Scene sc = small_noncohesive_riser();
  sc.set("riser.intervals_per_gas_step", 2L);
  const auto spec = riser_dem_spec(sc, 0);
  dem::InitialState init;
  init.particles = spec.particles;
  init.random_velocity_m_s = 0.0;
  RiserDem r(spec, dem::random_particles(spec.dem, init, 7));
  const double dt = r.system().dt();
  for (int k = 0; k < 3; ++k) {
    const double stable = r.gas().stable_dt();
    const auto steps0 = r.dem_steps();
    const auto gas0 = r.gas_steps();
    r.advance();
    const int k2 = static_cast<int>(std::floor(spec.gas_step_fraction * stable / (2 * dt)));
    EXPECT_EQ(r.gas_steps() - gas0, 1);
    EXPECT_EQ(r.dem_steps() - steps0, 2 * k2);
    EXPECT_EQ(r.sample().dem_steps_per_gas_step, 2 * k2);
    EXPECT_EQ(r.sample().gas_dt_s, 2 * k2 * dt);
  }
  EXPECT_THROW(sc.set("riser.intervals_per_gas_step", 0L), InvalidParameter);
  EXPECT_THROW(sc.set("riser.intervals_per_gas_step", 17L), InvalidParameter);

  // frozen lone particle in a uniform upflow: the mean drag over the gas step is beta U whatever M
  scene::Scene fz = small_noncohesive_riser();
  fz.set("riser.frozen_particles", true);
  dem::Particle p;
  const auto one = riser_dem_spec(fz, 1);
  p.radius_m = 0.5 * one.diameter_m;
  p.mass_kg = one.density_kg_m3 * std::numbers::pi / 6 * std::pow(one.diameter_m, 3);
  p.position_m = {3.3 * 128e-6, 7.6 * 128e-6, 4.1 * 128e-6};
  std::array<double, 2> drag{};
  for (long m : {1L, 3L}) {
    fz.set("riser.intervals_per_gas_step", m);
    RiserDem q(riser_dem_spec(fz, 1), {p});
    q.set_uniform_gas_velocity({0.0, 0.2, 0.0});
    q.advance();
    drag[m == 1 ? 0 : 1] = q.mean_drag_y()[0];
  }
  EXPECT_GT(drag[0], 0.0);
  EXPECT_NEAR(drag[1], drag[0], 1e-12 * drag[0]);

  // a lone free particle starting at the isolated terminal velocity (V-RDEM-001's set-up, quick box)
  // keeps it within 1 % with M = 2 and the longer gas step (cfl, viscous safety 1, set here so that
  // the case stays what it says whatever the defaults)
  scene::Scene st = scene::Scene::embedded(scene::kRiserScene);
  st.set("riser.width", 8 * 128e-6);
  st.set("riser.height", 32 * 128e-6);
  st.set("cohesion.enabled", false);
  st.set("riser.intervals_per_gas_step", 2L);
  st.set("riser.gas_cfl", 1.0);
  st.set("riser.gas_viscous_safety", 1.0);
  st.set("riser.gas_scheme", std::string("heun_incremental"));
  const auto ls = riser_dem_spec(st, 1);
  const double slip_t = homogeneous_slip(ls, 0.0);
  p.position_m = {3.5 * 128e-6, 10.5 * 128e-6, 5.5 * 128e-6};
  p.velocity_m_s = {0.0, -slip_t, 0.0};
  RiserDem lone(ls, {p});
  lone.set_uniform_gas_velocity({0.0, p.mass_kg * slip_t / lone.gas().total_mass(), 0.0});
  double sum = 0;
  int n = 0;
  const double duration = 0.1;  // V-RDEM-001 --quick: the disturbance builds up over the first ~0.05 s
  while (lone.time() < duration) {
    lone.advance();
    if (lone.time() >= 0.6 * duration) {
      sum += lone.mean_gas_velocity()[1] - lone.system().vy()[0];
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(sum / n, slip_t, 0.01 * slip_t);
  EXPECT_LT(lone.sample().momentum_balance, 1e-10);
}

// The structure observers and the entrainment bookkeeping of RiserDem::sample() (the path every
// riser run and figure4 use) on a configuration with known answers: two particles per bin of
// 4 x 4 x 4 cells, moving with their bin's velocity plus or minus w in x.
TEST(RiserDem, SampleStructureAndFluxesHaveTheirKnownValues) {
  scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  const double h = 128e-6, w = 0.002;
  sc.set("riser.width", 8 * h);
  sc.set("riser.height", 16 * h);
  sc.set("cohesion.enabled", false);
  const auto spec = riser_dem_spec(sc, 32);  // bins: 2 x 4 x 2
  std::vector<dem::Particle> ps;
  const double bin = 4 * h;
  for (int bz = 0; bz < 2; ++bz)
    for (int by = 0; by < 4; ++by)
      for (int bx = 0; bx < 2; ++bx)
        for (int side : {-1, 1}) {
          dem::Particle p;
          p.radius_m = 0.5 * spec.diameter_m;
          p.mass_kg = spec.density_kg_m3 * std::numbers::pi / 6 * std::pow(spec.diameter_m, 3);
          p.position_m = {(bx + 0.5) * bin + side * 120e-6, (by + 0.5) * bin, (bz + 0.5) * bin};
          p.velocity_m_s = {side * w, 0.01 * by, 0.0};
          ps.push_back(p);
        }
  RiserDem r(spec, ps);
  const auto s = r.sample();
  EXPECT_NEAR(s.dispersion_index, 0.0, 1e-15);        // every bin holds two
  EXPECT_NEAR(s.axial_rms_over_poisson, 0.0, 1e-15);  // every slab holds eight
  EXPECT_NEAR(s.theta_local, 2.0 * w * w / 3.0, 1e-15);  // 16 bins x 2 w^2 over 3 x 16 dof
  double vm[3] = {0, 0, 0}, ss = 0;
  for (const auto& p : ps)
    for (int a = 0; a < 3; ++a) vm[a] += p.velocity_m_s[static_cast<std::size_t>(a)] / 32.0;
  for (const auto& p : ps)
    for (int a = 0; a < 3; ++a) ss += std::pow(p.velocity_m_s[static_cast<std::size_t>(a)] - vm[a], 2);
  EXPECT_NEAR(s.theta_global, ss / (3.0 * 31.0), 1e-15);
  // all singlets: phi_1 = 1, J_1 = J_all = rho_s eps_s (<v_y> + shift), nothing above S
  const double shift = spec.target_gas_velocity_m_s - r.mean_gas_velocity()[1];
  const double j_all = spec.density_kg_m3 * spec.solids_fraction * (vm[1] + shift);
  EXPECT_DOUBLE_EQ(s.phi[0], 1.0);
  EXPECT_EQ(s.phi_above, 0.0);
  EXPECT_EQ(s.flux_above, 0.0);
  EXPECT_NEAR(s.flux_all, j_all, 1e-14 * std::abs(j_all));
  EXPECT_NEAR(s.flux[0], j_all, 1e-14 * std::abs(j_all));
}

// The gas step of the riser (riser_dem.h, docs/theory-riser-dem.md "The gas step"): K follows
// the limits the previous sample reports, riser.gas_viscous_safety scales the viscous limit, and
// the sampled drag rate of a lone frozen particle is its App. A coefficient deposited on the grid.
TEST(RiserDem, GasStepFollowsItsLimitsAndKeysAndTheDragRateIsTheDepositedCoefficient) {
  scene::Scene sc = small_noncohesive_riser();
  {
    // the defaults (docs/theory-riser-dem.md "The gas step"); the rest of the test sets what it
    // needs, so that it holds whatever they are
    const auto d = riser_dem_spec(sc, 0);
    EXPECT_EQ(d.gas.cfl, 1.0);
    EXPECT_EQ(d.gas.viscous_safety, 1.0);
    EXPECT_EQ(d.gas_drag_courant, 1.0);
    EXPECT_EQ(d.gas.scheme, gas::TimeScheme::HeunIncremental);
  }
  sc.set("riser.gas_cfl", 0.5);
  sc.set("riser.gas_viscous_safety", 0.5);
  sc.set("riser.gas_drag_courant", 0.0);  // the step below follows the stable step alone
  const auto spec = riser_dem_spec(sc, 0);
  EXPECT_EQ(spec.gas.cfl, 0.5);
  EXPECT_EQ(spec.gas.viscous_safety, 0.5);
  dem::InitialState init;
  init.particles = spec.particles;
  init.random_velocity_m_s = 0.0;
  RiserDem r(spec, dem::random_particles(spec.dem, init, 7));
  const double dt = r.system().dt();
  const auto s0 = r.sample();
  EXPECT_TRUE(std::isnan(s0.gas_dt_s));  // no gas step yet
  EXPECT_TRUE(std::isinf(s0.gas_dt_advective_s));  // gas at rest: the viscous limit alone
  for (int k = 0; k < 5; ++k) r.advance();
  const auto s1 = r.sample();
  EXPECT_EQ(s1.gas_dt_s, s1.dem_steps_per_gas_step * dt);
  const double next = std::min({s1.gas_dt_advective_s, s1.gas_dt_viscous_s, s1.gas_dt_central_s});
  EXPECT_EQ(next, r.gas().stable_dt());
  r.advance();
  EXPECT_EQ(r.sample().dem_steps_per_gas_step, static_cast<int>(std::floor(spec.gas_step_fraction * next / dt)));
  EXPECT_GT(s1.gas_drag_rate_max_1_s, 0.0);
  // twice the viscous safety: twice the viscous limit (the one that binds at rest)
  sc.set("riser.gas_viscous_safety", 1.0);
  sc.set("riser.gas_cfl", 1.0);
  const auto fast = riser_dem_spec(sc, 0);
  EXPECT_EQ(fast.gas.cfl, 1.0);
  RiserDem q(fast, dem::random_particles(fast.dem, init, 7));
  EXPECT_NEAR(q.sample().gas_dt_viscous_s, 2.0 * s0.gas_dt_viscous_s, 1e-15 * s0.gas_dt_viscous_s);
  EXPECT_THROW(sc.set("riser.gas_viscous_safety", 0.0), InvalidParameter);
  EXPECT_THROW(sc.set("riser.gas_cfl", 1.5), InvalidParameter);
  sc.set("riser.gas_viscous_safety", 0.5);

  // a lone frozen particle in a uniform upflow U: beta = 3 pi mu d F(0, Re(U)) (App. A, phi = 0:
  // its own volume is removed), deposited with the transfer kernel, over rho_g eps_g, at its peak
  sc.set("riser.gas_cfl", 0.5);
  sc.set("riser.frozen_particles", true);
  const auto lone = riser_dem_spec(sc, 1);
  dem::Particle p;
  p.radius_m = 0.5 * lone.diameter_m;
  p.mass_kg = lone.density_kg_m3 * std::numbers::pi / 6 * std::pow(lone.diameter_m, 3);
  p.position_m = {3.3 * 128e-6, 7.6 * 128e-6, 4.1 * 128e-6};
  RiserDem one(lone, {p});
  const double U = 0.2;
  one.set_uniform_gas_velocity({0.0, U, 0.0});
  one.advance();
  const double mu = lone.gas.viscosity, rho = lone.gas.density, d = lone.diameter_m;
  const double F = kinetic::bso_drag(0.0, kinetic::bso_reynolds(rho, mu, 0.0, U, d)).F;
  const double beta = kinetic::bso_particle_drag_coefficient(mu, 0.0, d, F);
  EXPECT_NEAR(beta, 3 * std::numbers::pi * mu * d * F, 1e-12 * beta);
  Transfer t(one.gas().grid(), lone.filter_width_m);
  t.set_positions(&p.position_m[0], &p.position_m[1], &p.position_m[2], 1);
  std::vector<double> b;
  t.deposit({beta}, b);
  double lam = 0.0;
  for (std::size_t c = 0; c < b.size(); ++c) lam = std::max(lam, b[c] / (rho * one.gas().eps()[c]));
  const auto s = one.sample();
  // 1e-6: removing the particle's own volume leaves phi ~ 1e-16 of round-off, which App. A's dilute
  // F feels through its sqrt(phi) term at the 1e-8 level
  EXPECT_NEAR(s.gas_drag_rate_max_1_s, lam, 1e-6 * lam);
  // riser.gas_drag_courant = c: K dt <= c / lambda_max, lambda_max from the coefficients gathered
  // at the interval's start (the particle is frozen: the same lambda as sampled above)
  EXPECT_THROW(sc.set("riser.gas_drag_courant", 1.5), InvalidParameter);
  sc.set("riser.gas_drag_courant", 0.001);
  const auto limited = riser_dem_spec(sc, 1);
  EXPECT_EQ(limited.gas_drag_courant, 0.001);
  RiserDem two(limited, {p});
  two.set_uniform_gas_velocity({0.0, U, 0.0});
  const double stable = two.gas().stable_dt(), dt1 = two.system().dt();
  ASSERT_LT(0.001 / lam, limited.gas_step_fraction * stable);  // the drag limit binds
  two.advance();
  EXPECT_EQ(two.sample().dem_steps_per_gas_step, static_cast<int>(std::floor(0.001 / lam / dt1)));
  EXPECT_LE(two.sample().gas_drag_rate_max_1_s * two.sample().gas_dt_s, 0.001 * (1 + 1e-6));
  // by hand: beta over the gas mass of the kernel's volume (2 pi s^2)^(3/2), s^2 = sigma^2 + h^2/4.
  // The largest cell value of the discrete kernel lies within [0.95, 1.002] of the continuous peak
  // per axis for any position in the cell (lowest with the particle on a cell face), so the rate
  // is within [0.85, 1.01] of this for any position.
  const double sig2 = lone.filter_width_m * lone.filter_width_m + 128e-6 * 128e-6 / 4;
  const double ratio = s.gas_drag_rate_max_1_s / (beta / (rho * std::pow(2 * std::numbers::pi * sig2, 1.5)));
  EXPECT_GT(ratio, 0.85);
  EXPECT_LT(ratio, 1.01);
}

// ---- the riser's collision observer (riser_collisions.h) -----------------------------------

namespace {
scene::Scene small_riser(bool cohesion) {
  scene::Scene sc = scene::Scene::embedded(scene::kRiserScene);
  sc.set("riser.width", 8 * 128e-6);
  sc.set("riser.height", 16 * 128e-6);
  sc.set("cohesion.enabled", cohesion);
  sc.set("riser.collision_tracking", true);
  sc.set("riser.averaging_start", 0.0);
  return sc;
}
}  // namespace

// The definition is decided once: the riser's defaults are the shear DEM's.
TEST(RiserCollisions, DefaultsAreTheShearDefinitions) {
  const scene::Scene r = scene::Scene::embedded(scene::kRiserScene);
  const scene::Scene s = scene::Scene::embedded(scene::kShearScene);
  EXPECT_EQ(r.real("riser.collision_sample_contact_times"), s.real("shear.sample_contact_times"));
  EXPECT_EQ(r.real("riser.collision_settle_contact_times"), s.real("shear.settle_contact_times"));
  EXPECT_EQ(r.real("riser.collision_decide_contact_times"), s.real("shear.decide_contact_times"));
  EXPECT_EQ(r.real("riser.collision_max_contact_times"), s.real("shear.max_collision_contact_times"));
  EXPECT_FALSE(r.boolean("riser.collision_tracking"));
  const auto spec = riser_dem_spec(r, 0);
  EXPECT_LE(spec.collisions.sample_interval_s, 0.1 * spec.collisions.contact_time_s * (1 + 1e-12));
  EXPECT_GT(spec.collisions.sample_interval_s, 0.05 * spec.collisions.contact_time_s);
  scene::Scene bad = r;
  bad.set("riser.collision_decide_contact_times", 20.0);
  EXPECT_THROW(bad.validate(), InvalidParameter);
}

// A head-on non-cohesive collision across the periodic x faces at a known relative speed: one
// (1,1) collision, a rebound, its normal impact speed within 1 % of the approach speed.
TEST(RiserCollisions, HeadOnCollisionAcrossThePeriodicFaceHasItsImpactSpeed) {
  scene::Scene sc = small_riser(false);
  const auto spec = riser_dem_spec(sc, 2);
  const double d = spec.diameter_m, v = 0.1, gap = 0.5e-6;
  std::vector<dem::Particle> ps(2);
  for (int k = 0; k < 2; ++k) {
    ps[k].radius_m = 0.5 * d;
    ps[k].mass_kg = spec.density_kg_m3 * std::numbers::pi / 6 * std::pow(d, 3);
    const double x = k == 0 ? 0.5 * (d + gap) : spec.box_m[0] - 0.5 * (d + gap);
    ps[k].position_m = {x, 0.5 * spec.box_m[1], 0.5 * spec.box_m[2]};
    ps[k].velocity_m_s = {k == 0 ? -0.5 * v : 0.5 * v, 0.0, 0.0};
  }
  RiserDem r(spec, ps);
  RiserCollisions c(spec.collisions, 2);
  c.observe(r.system());
  r.set_step_observer([&c](const dem::DemSystem& s) { c.observe(s); }, spec.collisions.sample_steps);
  while (r.time() < 40 * spec.collisions.events.settle_time_s) r.advance();
  const Json j = c.summary();
  ASSERT_EQ(j.at("pairs").size(), 1u);
  const Json& p = j.at("pairs").at(0);
  EXPECT_EQ(p.at("i").get<int>(), 1);
  EXPECT_EQ(p.at("j").get<int>(), 1);
  EXPECT_EQ(p.at("collisions").get<int>(), 1);
  EXPECT_EQ(p.at("rebounds").get<int>(), 1);
  EXPECT_EQ(p.at("impacts").get<int>(), 1);
  EXPECT_NEAR(p.at("impact_speed_mean_m_s").get<double>(), v, 0.01 * v);
  const auto& h = c.impact_histogram_11();
  EXPECT_EQ(std::accumulate(h.begin(), h.end(), std::uint64_t{0}), 1u);
  EXPECT_EQ(j.at("run").at("contact_onsets_engine").get<int>(), 1);
}

// A non-cohesive gas of singlets: bonds are contacts, so every contact onset the engine counts
// is a bond onset the tracker sees (between bodies or within one), nothing agglomerates or
// breaks, and the observer leaves the state bit for bit as it was.
TEST(RiserCollisions, NonCohesiveRiserCountsEveryContactOnsetAndOnlyRebounds) {
  scene::Scene sc = small_riser(false);
  sc.set("riser.solids_fraction", 0.05);
  const auto spec = riser_dem_spec(sc, 0);
  dem::InitialState init;
  init.particles = spec.particles;
  init.random_velocity_m_s = 0.05;
  RiserDem r(spec, dem::random_particles(spec.dem, init, 11));
  RiserDem plain(spec, dem::random_particles(spec.dem, init, 11));
  RiserCollisions c(spec.collisions, static_cast<std::size_t>(spec.particles));
  c.observe(r.system());
  r.set_step_observer([&c](const dem::DemSystem& s) { c.observe(s); }, spec.collisions.sample_steps);
  while (r.time() < 1e-3) r.advance(), plain.advance();
  EXPECT_EQ(r.system().vx(), plain.system().vx());
  EXPECT_EQ(r.gas().velocity(1), plain.gas().velocity(1));
  const Json j = c.summary();
  const Json& run = j.at("run");
  EXPECT_GT(run.at("collisions_started").get<int>(), 50);
  EXPECT_EQ(run.at("bond_onsets_between_bodies").get<int>() + run.at("bond_onsets_within_bodies").get<int>(),
            run.at("contact_onsets_engine").get<int>());
  EXPECT_EQ(run.at("collisions_started").get<std::uint64_t>(),
            run.at("collisions_decided").get<std::uint64_t>() + j.at("pending_at_end").get<std::uint64_t>());
  std::uint64_t rebounds = 0, total = 0;
  for (const auto& p : j.at("pairs")) {
    EXPECT_EQ(p.at("agglomerations").get<int>(), 0);
    rebounds += p.at("rebounds").get<std::uint64_t>();
    total += p.at("collisions").get<std::uint64_t>();
  }
  EXPECT_EQ(rebounds, total);
  EXPECT_EQ(j.at("daughters").at("breakages").get<int>(), 0);
}

// Checkpoint and resume of a tracked run: the collision summary is the same bit for bit, and the
// cost split adds the segments.
TEST(RiserCollisions, ResumedRunGivesTheSameCollisionStatistics) {
  namespace fs = std::filesystem;
  scene::Scene sc = small_riser(true);
  sc.set("riser.solids_fraction", 0.05);  // from rest: about 10 collisions by 12 ms
  sc.set("riser.duration", 12e-3);
  sc.set("riser.averaging_start", 3e-3);
  sc.set("riser.output_interval", 1e-3);
  sc.set("riser.checkpoint_interval", 3e-3);
  sc.validate();
  const fs::path a = fs::temp_directory_path() / "cohbench_riser_coll_a", b = fs::temp_directory_path() / "cohbench_riser_coll_b";
  fs::remove_all(a), fs::remove_all(b);
  RiserDemOptions o;
  o.out_dir = a;
  const auto whole = run_riser_dem(sc, o);
  o.out_dir = b;
  o.stop_after_s = 9e-3;
  EXPECT_FALSE(run_riser_dem(sc, o).finished);
  const double gas_before = Json::parse(read_file(b / "checkpoint.json")).at("cost_s").at(4).get<double>();
  o.stop_after_s = -1;
  const auto resumed = resume_riser_dem(b, o);
  // the cost split covers the whole run (9 ms before the stop, 3 ms after), not the last segment
  EXPECT_GT(resumed.summary.at("cost_s").at("gas").get<double>(), gas_before);
  ASSERT_TRUE(whole.summary.contains("collisions"));
  Json x = whole.summary.at("collisions"), y = resumed.summary.at("collisions");
  x.erase("observer_wall_s"), y.erase("observer_wall_s");
  EXPECT_EQ(x, y);
  EXPECT_GT(x.at("run").at("collisions_started").get<int>(), 0);
  fs::remove_all(a), fs::remove_all(b);
}
