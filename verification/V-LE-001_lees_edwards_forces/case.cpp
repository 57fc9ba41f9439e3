// V-LE-001 — Lees-Edwards boundaries: the engine's neighbour-list forces equal a brute-force
// O(N^2) sum over explicit periodic images at random offsets (including offsets within 1e-12 L of
// L), and total momentum is conserved (y, z exactly; x up to the known m gamma_dot L remap of each
// crossing, which is accounted for).
//
// Run: cohbench verify --filter V-LE-001
#include <algorithm>
#include <cmath>
#include <random>

#include "core/table.h"
#include "dem/system.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::verify;

namespace {

constexpr double kD = 64e-6;
constexpr double kMass = 2500.0 * 3.14159265358979323846 / 6.0 * kD * kD * kD;
constexpr double kForceRelTol = 1e-9;  // only summation order differs between the two sums

std::vector<dem::Particle> dense_random(int n, double l, std::uint64_t seed, double rate) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gs(0.0, 0.05);
  std::vector<dem::Particle> ps;
  while (static_cast<int>(ps.size()) < n) {
    dem::Particle p;
    p.id = static_cast<std::int64_t>(ps.size());
    const double scale = 0.7 + 0.6 * u(g);  // polydisperse: per-particle radius and mass
    p.radius_m = 0.5 * kD * scale;
    p.mass_kg = kMass * scale * scale * scale;
    p.position_m = {u(g) * l, u(g) * l, u(g) * l};
    bool ok = true;
    for (const auto& q : ps) {
      const auto d = dem::minimum_image(p.position_m, q.position_m, l, 0.0);
      ok = ok && std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) > 0.9 * (p.radius_m + q.radius_m);
    }
    if (!ok) continue;
    p.velocity_m_s = {rate * (p.position_m[1] - 0.5 * l) + gs(g), gs(g), gs(g)};
    ps.push_back(p);
  }
  return ps;
}

dem::DemConfig config(double l, double rate) {
  dem::DemConfig c;
  c.box_length_m = l;
  c.protocol = {{rate, 1.0}};
  c.dt_s = 2e-8;
  c.restitution = 0.9;
  c.cohesion = true;  // synthetic bridge with a long range, so that cohesion crosses the faces too
  c.min_separation_m = 0.15e-9;
  c.rupture_distance_m = 0.05 * kD;
  const double dr = c.rupture_distance_m;
  c.cohesion_force_n = [dr](double g) { return g >= dr ? 0.0 : 1e-6 * std::sqrt(1.0 - std::max(g, 0.15e-9) / dr); };
  return c;
}

}  // namespace

COHBENCH_VERIFICATION_CASE(V_LE_001, "V-LE-001", "Lees-Edwards: list forces = brute-force image sum; momentum") {
  CaseResult r;
  const bool quick = ctx.depth == Depth::Quick;
  Table t;
  t.add_column("box_over_d", "-");
  t.add_column("offset_over_L", "-");
  t.add_column("max_force_error_rel", "-");
  t.add_column("bonded_pairs", "-");
  double worst = 0.0;
  int configs = 0;
  std::mt19937_64 g(ctx.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double box_d : {6.0, quick ? 9.0 : 14.0}) {
    const double l = box_d * kD;
    const int n = static_cast<int>(0.25 * box_d * box_d * box_d);
    dem::DemSystem sys(config(l, 150.0), dense_random(n, l, ctx.seed + n, 150.0));
    std::vector<double> offs = {0.0, 0.25, 0.5, u(g), u(g), u(g), 1.0 - 1e-12, 1.0 - 0.3 / box_d};
    for (double o : offs) {
      auto st = sys.state();
      st.offset_m = o * l;
      st.fx.clear(), st.fy.clear(), st.fz.clear();  // recompute forces at the new offset
      sys.set_state(st);
      std::vector<double> bx, by, bz;
      sys.brute_force_forces(bx, by, bz);
      double err = 0.0, scale = 0.0;
      for (int i = 0; i < sys.size(); ++i) {
        err = std::max({err, std::abs(bx[i] - sys.fx()[i]), std::abs(by[i] - sys.fy()[i]), std::abs(bz[i] - sys.fz()[i])});
        scale = std::max({scale, std::abs(bx[i]), std::abs(by[i]), std::abs(bz[i])});
      }
      const double rel = err / scale;
      worst = std::max(worst, rel);
      ++configs;
      t.add_row({box_d, o, rel, static_cast<double>(sys.bonded_pairs().size())});
    }
  }
  r.add(check_le("max |F_list - F_brute| / max|F| over " + std::to_string(configs) + " offsets", worst, kForceRelTol,
                 "same pair forces, different summation order: rounding only"));

  // Dynamics under shear: forces stay equal to brute force after many list rebuilds, and the
  // total momentum is conserved once the LE velocity remaps are added back.
  const double l = 8.0 * kD, rate = 200.0;
  dem::DemSystem sys(config(l, rate), dense_random(120, l, ctx.seed + 3, rate));
  const auto p0 = sys.momentum();
  double mv = 0.0;
  for (int i = 0; i < sys.size(); ++i) mv += sys.masses()[i] * 0.05;
  // x momentum bookkeeping: every crossing of y = L changes v_x by -gamma_dot L, of y = 0 by +.
  double remap = 0.0;
  double dyn_worst = 0.0;
  const int chunks = quick ? 10 : 40;
  std::vector<double> yprev = sys.y();
  for (int c = 0; c < chunks; ++c) {
    for (int k = 0; k < 250; ++k) {
      sys.step();
      for (int i = 0; i < sys.size(); ++i) {
        const double dy = sys.y()[i] - yprev[i];
        if (dy < -0.5 * l) remap -= sys.masses()[i] * rate * l;  // crossed y = L upwards
        if (dy > 0.5 * l) remap += sys.masses()[i] * rate * l;
      }
      yprev = sys.y();
    }
    std::vector<double> bx, by, bz;
    sys.brute_force_forces(bx, by, bz);
    double err = 0.0, scale = 1e-300;
    for (int i = 0; i < sys.size(); ++i) {
      err = std::max({err, std::abs(bx[i] - sys.fx()[i]), std::abs(by[i] - sys.fy()[i]), std::abs(bz[i] - sys.fz()[i])});
      scale = std::max({scale, std::abs(bx[i]), std::abs(by[i]), std::abs(bz[i])});
    }
    dyn_worst = std::max(dyn_worst, err / scale);
  }
  const auto p1 = sys.momentum();
  // The image boxes move at the boundary speed gamma_dot L: after time t the offset is
  // gamma_dot L t mod L (compared on the circle of length L).
  double doff = sys.offset() - std::fmod(rate * l * sys.time(), l);
  doff -= l * std::round(doff / l);
  r.add(check_le("|LE offset - gamma_dot L t mod L| / L after the sheared run", std::abs(doff) / l, 1e-9,
                 "d offset/dt = gamma_dot L exactly; rounding accumulated over the steps"));
  r.notes.push_back("sheared run: gamma_dot t = " + std::to_string(rate * sys.time()) + ", offset / L = " +
                    std::to_string(sys.offset() / l));
  r.add(check_le("force error after " + std::to_string(sys.steps()) + " sheared steps, " +
                     std::to_string(sys.cost().list_builds) + " list builds",
                 dyn_worst, kForceRelTol, "the rebuild criterion must keep every interacting pair in the list"));
  r.add(check_le("|Delta P_y| / sum m |c|", std::abs(p1[1] - p0[1]) / mv, 1e-12, "pairwise equal and opposite forces"));
  r.add(check_le("|Delta P_z| / sum m |c|", std::abs(p1[2] - p0[2]) / mv, 1e-12, "pairwise equal and opposite forces"));
  r.add(check_le("|Delta P_x - LE remaps| / sum m |c|", std::abs(p1[0] - p0[0] - remap) / mv, 1e-10,
                 "x momentum changes only by the m gamma_dot L velocity remaps at the sheared faces"));
  t.stamp_provenance("cohbench verify --filter V-LE-001");
  const auto path = ctx.out_dir / "V-LE-001.csv";
  t.write(path);
  r.csv_files.push_back(path);
  r.notes.push_back("list builds during the sheared run: " + std::to_string(sys.cost().list_builds) + " in " +
                    std::to_string(sys.steps()) + " steps");
  return r;
}
