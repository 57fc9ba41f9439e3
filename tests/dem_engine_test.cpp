// Unit tests of the DEM engine (src/dem/system.h): Lees-Edwards geometry, neighbour-list forces
// against a brute-force image sum, momentum conservation, thread-count independence, restart,
// dt refusal, non-finite force detection, a head-on restitution check.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cohesion/capillary_surrogates.h"
#include "core/error.h"
#include "dem/system.h"
#include "scene/scene.h"

using namespace cohbench;
using namespace cohbench::dem;

namespace {

constexpr double kD = 64e-6;                                   // d_1 [m]
constexpr double kMass = 2500.0 * 3.14159265358979323846 / 6.0 * kD * kD * kD;  // [kg]

DemConfig base_config(double l, double rate) {
  DemConfig c;
  c.box_length_m = l;
  c.protocol = {{rate, 1.0}};
  c.dt_s = 1e-7;
  c.restitution = 0.9;
  return c;
}

/// A synthetic cohesion law F(D) = F0 (1 - D/D_r)^{1/2} (the capillary shape near rupture).
DemConfig with_cohesion(DemConfig c) {
  c.cohesion = true;
  c.min_separation_m = 0.15e-9;
  c.rupture_distance_m = 0.05 * kD;  // exaggerated range so that many pairs are cohesive
  const double dr = c.rupture_distance_m, f0 = 1e-6;
  c.cohesion_force_n = [dr, f0](double g) { return g >= dr ? 0.0 : f0 * std::sqrt(1.0 - std::max(g, 0.15e-9) / dr); };
  return c;
}

/// Random particles with overlaps allowed (but no near-coincident pairs): stresses every branch.
std::vector<Particle> random_overlapping(int n, double l, std::uint64_t seed, double rate, bool poly) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gs(0.0, 0.05);
  std::vector<Particle> ps;
  while (static_cast<int>(ps.size()) < n) {
    Particle p;
    p.id = static_cast<std::int64_t>(ps.size()) + 100;
    const double scale = poly ? 0.7 + 0.6 * u(g) : 1.0;
    p.radius_m = 0.5 * kD * scale;
    p.mass_kg = kMass * scale * scale * scale;
    p.position_m = {u(g) * l, u(g) * l, u(g) * l};
    bool ok = true;
    for (const auto& q : ps) {
      const auto d = minimum_image(p.position_m, q.position_m, l, 0.0);
      ok = ok && std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) > 0.9 * (p.radius_m + q.radius_m);
    }
    if (!ok) continue;
    p.velocity_m_s = {rate * (p.position_m[1] - 0.5 * l) + gs(g), gs(g), gs(g)};
    ps.push_back(p);
  }
  return ps;
}

double max_force_error(const DemSystem& s, double& scale) {
  std::vector<double> bx, by, bz;
  s.brute_force_forces(bx, by, bz);
  double err = 0.0;
  scale = 0.0;
  for (int i = 0; i < s.size(); ++i) {
    err = std::max({err, std::abs(bx[i] - s.fx()[i]), std::abs(by[i] - s.fy()[i]), std::abs(bz[i] - s.fz()[i])});
    scale = std::max({scale, std::abs(bx[i]), std::abs(by[i]), std::abs(bz[i])});
  }
  return err;
}

}  // namespace

TEST(DemEngineGeometry, MinimumImageWithOffset) {
  const double l = 1.0;
  // j near the top, i near the bottom: j's image below is displaced by -offset in x.
  int s = 0;
  auto d = minimum_image({0.5, 0.05, 0.5}, {0.5, 0.95, 0.5}, l, 0.3, s);
  EXPECT_EQ(s, -1);
  EXPECT_NEAR(d[1], 0.1, 1e-15);
  EXPECT_NEAR(d[0], 0.3, 1e-15);  // r_i - (r_j - (offset, L, 0)) = (0 + 0.3, 0.1)
  d = minimum_image({0.5, 0.95, 0.5}, {0.5, 0.05, 0.5}, l, 0.3, s);
  EXPECT_EQ(s, 1);
  EXPECT_NEAR(d[0], -0.3, 1e-15);
  // offset close to L behaves like a small negative offset
  d = minimum_image({0.5, 0.95, 0.5}, {0.5, 0.05, 0.5}, l, 0.999, s);
  EXPECT_NEAR(d[0], 0.001, 1e-12);
  EXPECT_NEAR(streaming_velocity(0.75, 2.0, 1.0), 0.5, 1e-15);
}

TEST(DemEngineGeometry, ListForcesEqualBruteForceAtRandomOffsets) {
  for (bool poly : {false, true}) {
    const double l = 6.0 * kD;  // small box: cells fewer than 5 per side, images close by
    // 54 and 657 particles: the serial half list (Newton's third law); 1063: the full list that
    // the threaded engine uses from kParallelMinParticles on (here on 2 threads where OpenMP is;
    // monodisperse and three offsets only: the O(N^2) reference dominates the test's cost).
    for (double l_mult : {1.0, 2.3, 2.7}) {
      const bool full = l_mult > 2.5;
      if (full && poly) continue;
      const double box = l * l_mult;
      const int n = static_cast<int>(0.25 * box * box * box / (kD * kD * kD));
      DemConfig cfg = with_cohesion(base_config(box, 150.0));
      cfg.threads = 2;
      DemSystem sys(cfg, random_overlapping(n, box, 7 + n, 150.0, poly));
      EXPECT_EQ(sys.half_list(), n < 1024) << n;
      std::mt19937_64 g(42);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const std::vector<double> offs = full ? std::vector<double>{0.5 * box, u(g) * box, box - 0.3 * kD}
                                            : std::vector<double>{0.0, 0.25 * box, 0.5 * box, u(g) * box, u(g) * box,
                                                                  box * (1 - 1e-12), box - 0.3 * kD};
      for (double off : offs) {
        DemState st = sys.state();
        st.offset_m = off;
        st.fx.clear(), st.fy.clear(), st.fz.clear();  // recompute forces at the new offset
        sys.set_state(st);
        double scale = 0.0;
        const double err = max_force_error(sys, scale);
        EXPECT_GT(scale, 0.0);
        EXPECT_LE(err, 1e-9 * scale) << "offset " << off << " poly " << poly << " L " << box;
        EXPECT_GT(sys.bonded_pairs().size(), 0u);
      }
    }
  }
}

TEST(DemEngineDynamics, MomentumConservedAndListCorrectUnderShear) {
  const double l = 8.0 * kD;
  DemConfig c = with_cohesion(base_config(l, 200.0));
  c.dt_s = 2e-8;
  DemSystem sys(c, random_overlapping(120, l, 3, 200.0, false));
  const auto p0 = sys.momentum();
  double pscale = 0.0;
  for (int i = 0; i < sys.size(); ++i) pscale += sys.masses()[i] * 0.05;
  for (int k = 0; k < 40; ++k) {
    sys.run(250);
    double scale = 0.0;
    const double err = max_force_error(sys, scale);
    ASSERT_LE(err, 1e-9 * std::max(scale, 1e-30)) << "after " << sys.steps() << " steps";
  }
  const auto p1 = sys.momentum();
  // LE crossing changes v_x by -+gamma_dot L: x momentum changes by m gamma_dot L per crossing;
  // y and z momenta are conserved to rounding.
  EXPECT_NEAR(p1[1], p0[1], 1e-12 * pscale);
  EXPECT_NEAR(p1[2], p0[2], 1e-12 * pscale);
  EXPECT_GT(sys.cost().list_builds, 1);
  EXPECT_GT(sys.offset(), 0.0);
}

TEST(DemEngineDynamics, BitwiseIdenticalAcrossThreadCounts) {
  // N above kParallelMinParticles (1024), so that the loops really run on several threads.
  const double l = 16.0 * kD;
  const auto ps = random_overlapping(1100, l, 11, 200.0, true);
  std::vector<DemState> states;
  for (int t : {1, 2, 3}) {
    DemConfig c = with_cohesion(base_config(l, 200.0));
    c.threads = t;
    DemSystem sys(c, ps);
    sys.run(400);
    states.push_back(sys.state());
  }
  for (std::size_t k = 1; k < states.size(); ++k) {
    EXPECT_EQ(states[k].x, states[0].x);
    EXPECT_EQ(states[k].vx, states[0].vx);
    EXPECT_EQ(states[k].vz, states[0].vz);
    EXPECT_EQ(states[k].contact_onsets, states[0].contact_onsets);
  }
}

TEST(DemEngineDynamics, RestartReproducesUninterruptedRun) {
  const double l = 10.0 * kD;
  for (Integrator integ : {Integrator::SemiImplicitEuler, Integrator::VelocityVerlet}) {
    DemConfig c = with_cohesion(base_config(l, 75.0));
    c.integrator = integ;
    c.protocol = {{75.0, 2e-5}, {200.0, 3e-5}};
    const auto ps = random_overlapping(200, l, 5, 75.0, false);
    DemSystem a(c, ps);
    a.run(1500);
    const DemState mid = a.state();
    a.run(1500);
    DemSystem b(c, ps);
    b.set_state(mid);
    b.run(1500);
    EXPECT_EQ(a.state().x, b.state().x);
    EXPECT_EQ(a.state().vy, b.state().vy);
    EXPECT_EQ(a.offset(), b.offset());
    EXPECT_EQ(a.contact_onsets(), b.contact_onsets());
  }
}

TEST(DemEngineDynamics, LeesEdwardsCrossingRemapsVelocity) {
  const double l = 10.0 * kD, rate = 100.0;
  DemConfig c = base_config(l, rate);
  Particle p;
  p.radius_m = 0.5 * kD;
  p.mass_kg = kMass;
  p.position_m = {0.5 * l, l - 1e-9, 0.5 * l};
  p.velocity_m_s = {0.0, 0.1, 0.0};
  DemSystem sys(c, {p});
  sys.step();
  EXPECT_LT(sys.y()[0], 1e-6);
  EXPECT_NEAR(sys.vx()[0], -rate * l, 1e-12);
  // peculiar velocity unchanged by the crossing: c_x = v_x - gamma_dot (y - L/2)
  // (evaluated at the particle's new height before the wrap: y_old + v_y dt)
  const double cx_before = 0.0 - rate * (l - 1e-9 + 0.1 * c.dt_s - 0.5 * l);
  EXPECT_NEAR(sys.vx()[0] - sys.streaming(sys.y()[0]), cx_before, 1e-9);
  EXPECT_NEAR(sys.offset(), rate * l * c.dt_s, 1e-18);
}

TEST(DemEngineDynamics, ProtocolIsCyclicAndOffsetContinuous) {
  DemConfig c = base_config(10.0 * kD, 0.0);
  c.protocol = {{75.0, 1.0}, {200.0, 1.0}};
  Particle p;
  p.radius_m = 0.5 * kD;
  p.mass_kg = kMass;
  DemSystem sys(c, {p});
  EXPECT_EQ(sys.rate_at(0.5), 75.0);
  EXPECT_EQ(sys.rate_at(1.5), 200.0);
  EXPECT_EQ(sys.rate_at(2.25), 75.0);
  EXPECT_EQ(sys.rate_at(3.999), 200.0);
}

TEST(DemEngineDynamics, HeadOnRestitution) {
  // Two primaries at 0.5 m/s in a large box, e = 0.97: measured restitution within 1%
  // (clipped damping; the V-CON cases of src/contact measure it to high accuracy).
  DemConfig c = base_config(20.0 * kD, 0.0);
  c.restitution = 0.97;
  c.dt_s = hertz_contact_time(0.5 * kD, kMass, c.youngs_modulus_pa, c.poisson_ratio, 1.0) / 200.0;
  Particle a, b;
  a.radius_m = b.radius_m = 0.5 * kD;
  a.mass_kg = b.mass_kg = kMass;
  a.position_m = {10.0 * kD - 0.52 * kD, 10 * kD, 10 * kD};
  b.position_m = {10.0 * kD + 0.52 * kD, 10 * kD, 10 * kD};
  a.velocity_m_s = {0.25, 0, 0};
  b.velocity_m_s = {-0.25, 0, 0};
  DemSystem sys(c, {a, b});
  for (int k = 0; k < 20000 && sys.contact_onsets() == 0; ++k) sys.step();
  ASSERT_EQ(sys.contact_onsets(), 1u);
  for (int k = 0; k < 20000 && !sys.contact_pairs().empty(); ++k) sys.step();
  const double e = (sys.vx()[1] - sys.vx()[0]) / 0.5;
  EXPECT_NEAR(e, 0.97, 0.01);
  EXPECT_NEAR(sys.momentum()[0], 0.0, 1e-22);
}

TEST(DemEngineErrors, NonFiniteForceNamesParticlesAndTime) {
  DemConfig c = base_config(10.0 * kD, 0.0);
  Particle a, b;
  a.id = 7;
  b.id = 9;
  a.radius_m = b.radius_m = 0.5 * kD;
  a.mass_kg = b.mass_kg = kMass;
  a.position_m = b.position_m = {5 * kD, 5 * kD, 5 * kD};
  try {
    DemSystem sys(c, {a, b});
    FAIL() << "coincident particles must fail";
  } catch (const NumericalFailure& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("7"), std::string::npos);
    EXPECT_NE(m.find("9"), std::string::npos);
    EXPECT_NE(m.find("t = 0"), std::string::npos);
  }
}

TEST(DemEngineErrors, UnderresolvedDtRefused) {
  auto s = scene::Scene::embedded(scene::kShearScene);
  s.set("dem.steps_per_contact_time", 5.0);
  try {
    (void)dem_config(s);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("dem.steps_per_contact_time"), std::string::npos);
  }
  s.set("dem.allow_underresolved_dt", true);
  EXPECT_NO_THROW((void)dem_config(s));
  DemConfig bad = base_config(1e-3, 0.0);
  bad.dt_s = -1.0;
  EXPECT_THROW(validate(bad), InvalidParameter);
}

TEST(DemEngineScene, PaperSceneBuilds) {
  auto s = scene::Scene::embedded(scene::kShearScene);
  const DemConfig c = dem_config(s);
  EXPECT_NEAR(c.box_length_m / 64e-6, 13.51, 0.01);
  EXPECT_TRUE(c.cohesion);
  EXPECT_GT(c.rupture_distance_m, c.min_separation_m);
  DemSystem sys = DemSystem::from_scene(s, 1);
  EXPECT_EQ(sys.size(), 471);
  EXPECT_TRUE(sys.contact_pairs().empty());  // non-overlapping placement
  sys.run(50);
  EXPECT_TRUE(std::isfinite(sys.kinetic_energy()));
}

// The pair loop's table of F_coh (uniform in s = sqrt(D_r - D)) against the surrogate it
// tabulates: exact at the nodes, within the linear-interpolation bound h^2/8 max|g''| everywhere
// (g(s) = F(D_r - s^2), g'' by central differences of the surrogate), second order in h, and the
// cohesive energy (Eq. 2 integrated from D_min to D_r) kept. A table uniform in D gave 1.9 %
// near rupture at the default 4097 points (benchmarks/results/particle_capillary_surrogates.md).
TEST(DemEngineCohesionTable, TableMatchesTheSurrogateToSecondOrder) {
  auto s = scene::Scene::embedded(scene::kShearScene);
  const auto surrogate = cohesion::CapillaryForceTable::from_scene(s);
  const double w_exact = surrogate.cohesive_energy();
  double prev_err = 0;
  for (int np : {1025, 4097}) {
    DemConfig c = dem_config(s);
    c.cohesion_table_points = np;
    const double l = c.box_length_m;
    std::vector<Particle> two = {{0, 32e-6, 3.4e-10, {0.25 * l, 0.5 * l, 0.5 * l}, {}},
                                 {1, 32e-6, 3.4e-10, {0.75 * l, 0.5 * l, 0.5 * l}, {}}};
    const DemSystem sys(c, two);
    const double d0 = c.min_separation_m, dr = c.rupture_distance_m, smax = std::sqrt(dr - d0);
    const double h = smax / (np - 1);
    auto g = [&](double x) { return surrogate.force(dr - x * x); };
    // Nodes: exact. Plateau and rupture: Eq. (3) below D_min, nothing at or beyond D_r.
    // (up to the rounding of s = sqrt(D_r - D) at the node: u = k + O(eps D_r / s^2))
    for (int k = 1; k < np - 1; k += 97)
      EXPECT_NEAR(sys.tabulated_cohesion_force(dr - (k * h) * (k * h)), g(k * h), 1e-12 * g(k * h)) << k;
    EXPECT_EQ(sys.tabulated_cohesion_force(0.5 * d0), surrogate.force(d0));
    EXPECT_EQ(sys.tabulated_cohesion_force(-1e-9), surrogate.force(d0));
    EXPECT_EQ(sys.tabulated_cohesion_force(dr), 0.0);
    EXPECT_GT(sys.tabulated_cohesion_force(dr * (1 - 1e-9)), 0.0);
    // max |g''| on [0, smax] by central differences at step smax/4000.
    const double ds = smax / 4000;
    double g2 = 0;
    for (int k = 1; k < 4000; ++k) g2 = std::max(g2, std::abs(g((k + 1) * ds) - 2 * g(k * ds) + g((k - 1) * ds)) / (ds * ds));
    const double bound = h * h / 8 * g2;
    double err = 0, w = 0;
    const int M = 100000;
    for (int k = 0; k < M; ++k) {  // midpoints in s: the worst case of linear interpolation
      const double x = (k + 0.5) * smax / M;
      err = std::max(err, std::abs(sys.tabulated_cohesion_force(dr - x * x) - g(x)));
      w += sys.tabulated_cohesion_force(dr - x * x) * 2 * x * smax / M;  // dD = 2 s ds
    }
    EXPECT_LE(err, bound) << np;
    EXPECT_LE(err / surrogate.force(dr * (1 - 1e-12)), 1e-5) << "relative to the smallest force, np = " << np;
    EXPECT_NEAR(w / w_exact, 1.0, 1e-6) << np;
    if (prev_err > 0) {
      EXPECT_GT(prev_err / err, 12.0);  // 4x the points: 16x smaller for a second-order table
      EXPECT_LT(prev_err / err, 20.0);
    }
    prev_err = err;
  }
}

// The initial random part carries no net momentum (src/dem/system.cpp random_particles): under
// Lees-Edwards a net y-momentum is conserved and drives an x-drift that never decays, which a
// hot start once showed as theta growing to 10x its steady value (docs/theory-dem.md section 5).
TEST(DemEngineScene, InitialRandomPartHasZeroNetMomentumAndPyStaysZero) {
  for (double fraction : {0.01, 4.6}) {
    auto s = scene::Scene::embedded(scene::kShearScene);
    s.set("shear.initial_random_fraction", fraction);
    DemSystem sys = DemSystem::from_scene(s, 3);
    const double l = sys.box_length(), rate = s.reals("shear.rates").front();
    const double sd = fraction * rate * s.real("particle.diameter");
    auto mean_peculiar = [&](int a) {
      double m = 0, p = 0;
      for (int i = 0; i < sys.size(); ++i) {
        const double v = a == 0 ? sys.vx()[i] - streaming_velocity(sys.y()[i], rate, l) : (a == 1 ? sys.vy()[i] : sys.vz()[i]);
        p += sys.masses()[i] * v;
        m += sys.masses()[i];
      }
      return p / m;
    };
    double rms = 0;
    for (int i = 0; i < sys.size(); ++i) rms += sys.vy()[i] * sys.vy()[i];
    rms = std::sqrt(rms / sys.size());
    EXPECT_NEAR(rms / sd, 1.0, 0.1) << "the random part keeps its spread";
    for (int a = 0; a < 3; ++a) EXPECT_LE(std::abs(mean_peculiar(a)), 1e-13 * sd) << "component " << a;
    sys.run(2000);  // pair forces and face crossings conserve P_y
    EXPECT_LE(std::abs(mean_peculiar(1)), 1e-12 * sd) << fraction;
  }
}
