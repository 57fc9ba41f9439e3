// V-LE-010 — scripted collisions between agglomerates: the episode logic (src/dem/events.h) run on
// the DEM engine gives the known outcome of two-body launches and flags a three-body meeting.
//
// Run: cohbench verify --filter V-LE-010
// Expected: the singlet sticking speed v* is bracketed in (1e-5, 1) m/s (found by bisection on the
// final state); below 0.5 v* one agglomeration, above 2 v* one rebound, a glancing contact one
// rebound, a doublet struck at 100 v* one breakage whose fragments equal the final partition,
// a singlet captured by a triplet with two contacts one agglomeration, three singlets meeting at
// once one multibody collision per onset (all rebounds), a stuck pair hit by a third singlet after
// its contact one agglomeration plus one (1,2) collision (and hit during it: both counted); the same
// outcomes at tau_settle = 5 and 20 t_c.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cohesion/capillary_surrogates.h"
#include "contact/binary_collision.h"
#include "core/table.h"
#include "dem/events.h"
#include "dem/observe_snapshot.h"
#include "dem/system.h"
#include "scene/scene.h"
#include "verify/registry.h"

using namespace cohbench;
using namespace cohbench::dem;
using namespace cohbench::verify;

namespace {

constexpr double kBoxDiameters = 12.0;     // L / d: cutoff far below L/2
constexpr double kStartGapDiameters = 0.05;  // initial surface gap / d
constexpr double kSettleContactTimes = 10.0;  // tau_settle / t_c (the scene default)
// v* of the engine (velocity Verlet at the scene's 50 steps per contact time, forces from the
// neighbour lists) against the binary-collision v_crit (event-located adaptive integration of the
// same pair law, src/contact): measured 0.68 % apart; the bisection resolves v* to 0.07 %, and
// V-CON-004 measures velocity Verlet's v_crit error as erratic first order in dt (0.2 % at 3200
// steps per t_c, so ~1 % is plausible at 50). A sign or factor error in either code's cohesion,
// damping or contact path moves v_crit by far more.
constexpr double kVstarVsBinaryTol = 0.015;

struct Setup {
  DemConfig cfg;
  double d = 0, m = 0, R = 0, tc = 0;
  std::int64_t K = 1;
};

Setup make_setup() {
  Setup s;
  const auto sc = scene::Scene::embedded(scene::kShearScene);  // cohesion on, Table 1
  s.cfg = dem_config(sc);
  s.d = sc.real("particle.diameter");
  s.R = 0.5 * s.d;
  s.m = sc.real("particle.density") * M_PI / 6.0 * s.d * s.d * s.d;
  s.cfg.box_length_m = kBoxDiameters * s.d;
  s.cfg.protocol = {{0.0, 1.0}};  // no shear
  s.cfg.threads = 1;
  s.tc = hertz_contact_time(s.R, s.m, s.cfg.youngs_modulus_pa, s.cfg.poisson_ratio,
                            sc.real("dem.reference_impact_speed"));
  s.K = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(0.1 * s.tc / s.cfg.dt_s)));
  return s;
}

Particle make(const Setup& s, std::int64_t id, std::array<double, 3> r, std::array<double, 3> v) {
  Particle p;
  p.id = id;
  p.radius_m = s.R;
  p.mass_kg = s.m;
  p.position_m = r;
  p.velocity_m_s = v;
  return p;
}

struct Outcomes {
  std::vector<EpisodeRecord> records;
  std::uint64_t multibody = 0;  // collisions started together with another one of the same body
  std::uint64_t started = 0;    // collisions started (body-pair onsets)
  std::vector<int> final_sizes;  // final partition, sizes descending
  std::uint64_t onsets = 0;
  std::size_t open = 0;
  double max_bonds_of_last = 0;  // most bonds the last particle held at any sample
};

/// Runs the launch for `duration` and then until no episode is open (bounded), sampling every K steps.
Outcomes run(const Setup& s, std::vector<Particle> ps, double duration, double settle_tc) {
  DemSystem sys(s.cfg, std::move(ps));
  EventTracker tr(EventParams{settle_tc * s.tc});
  Outcomes o;
  const auto n = static_cast<std::size_t>(sys.size());
  const std::int64_t steps = static_cast<std::int64_t>(duration / s.cfg.dt_s);
  const std::int64_t max_steps = steps + static_cast<std::int64_t>(50 * settle_tc * s.tc / s.cfg.dt_s);
  auto observe = [&]() {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> b;
    int last_bonds = 0;
    for (const auto& [i, j] : sys.bonded_pairs()) {
      b.emplace_back(i, j);
      if (static_cast<std::size_t>(j) == n - 1 || static_cast<std::size_t>(i) == n - 1) ++last_bonds;
    }
    o.max_bonds_of_last = std::max(o.max_bonds_of_last, static_cast<double>(last_bonds));
    const auto agg = find_agglomerates(n, b);
    tr.observe(sys.time(), agg, b);  // (bonded_pairs is sorted by (i, j))
    for (auto& r : tr.take_closed()) o.records.push_back(r);
    tr.take_restructurings();
    return agg;
  };
  Agglomerates agg = observe();
  while (sys.steps() < steps || (tr.open_episodes() > 0 && sys.steps() < max_steps)) {
    sys.run(s.K);
    agg = observe();
  }
  o.multibody = tr.counts().multibody_collisions;
  o.started = tr.counts().collisions_started;
  o.open = tr.open_episodes();
  o.onsets = sys.contact_onsets();
  for (const auto& m : agg.members) o.final_sizes.push_back(static_cast<int>(m.size()));
  std::sort(o.final_sizes.rbegin(), o.final_sizes.rend());
  return o;
}

/// Two singlets head-on along x at relative speed v [m/s], or with impact parameter b [m].
Outcomes head_on(const Setup& s, double v, double b, double settle_tc) {
  const double L = s.cfg.box_length_m, c = 0.5 * L;
  // x separation at which the surfaces are kStartGapDiameters d apart along the path to contact.
  const double sep = std::sqrt(std::max(0.0, 4 * s.R * s.R - b * b)) + kStartGapDiameters * s.d;
  std::vector<Particle> ps = {make(s, 0, {c - 0.5 * sep, c, c}, {0.5 * v, 0, 0}),
                              make(s, 1, {c + 0.5 * sep, c + b, c}, {-0.5 * v, 0, 0})};
  const double approach = kStartGapDiameters * s.d / v;
  return run(s, ps, approach + 40 * s.tc, settle_tc);
}

bool one(const Outcomes& o, Outcome want, int i, int j) {
  return o.records.size() == 1 && o.records[0].outcome == want && o.records[0].size_i == i && o.records[0].size_j == j;
}

}  // namespace

COHBENCH_VERIFICATION_CASE(V_LE_010, "V-LE-010", "scripted collisions: episode outcomes on the engine") {
  CaseResult r;
  const Setup s = make_setup();
  // 1. Sticking speed of two singlets by bisection (log space) on the final state (one body = stuck).
  double lo = 1e-5, hi = 1.0;
  const bool lo_sticks = head_on(s, lo, 0, kSettleContactTimes).final_sizes.size() == 1;
  const bool hi_sticks = head_on(s, hi, 0, kSettleContactTimes).final_sizes.size() == 1;
  r.add(check_true("sticking speed bracketed in (1e-5, 1) m/s", lo_sticks && !hi_sticks,
                   "cohesive singlets stick when slow and rebound when fast"));
  for (int it = 0; it < 14 && lo_sticks && !hi_sticks; ++it) {
    const double mid = std::sqrt(lo * hi);
    (head_on(s, mid, 0, kSettleContactTimes).final_sizes.size() == 1 ? lo : hi) = mid;
  }
  const double vstar = std::sqrt(lo * hi);
  r.notes.push_back("singlet-singlet sticking speed v* = " + std::to_string(vstar) +
                    " m/s (relative normal speed; bisection to " + std::to_string(hi / lo) + "x)");
  {
    // The same pair in the binary-collision code (src/contact), independent of the engine's
    // integrator, neighbour lists and bond bookkeeping.
    const auto sc = scene::Scene::embedded(scene::kShearScene);
    const auto table = cohesion::CapillaryForceTable::from_scene(sc);
    contact::CollisionSetup b;
    b.pair = contact::primary_pair(contact::contact_params(sc));
    b.cohesion = &table;
    b.impact_speed = vstar;
    const double vcrit = contact::find_critical_velocity(b, 1e-6).critical_velocity;
    r.add(check_rel("engine sticking speed v* vs binary-collision v_crit", vstar, vcrit, kVstarVsBinaryTol, 0,
                    "engine VV at 50 steps/t_c vs event-located adaptive reference; measured 0.7 %"));
  }
  Table t;
  t.add_column("scenario", "-");
  t.add_column("settle_contact_times", "-");
  t.add_column("episodes", "-");
  t.add_column("outcome", "-");
  t.add_column("size_i", "-");
  t.add_column("size_j", "-");
  t.add_column("fragments", "-");
  t.add_column("multibody_collisions", "-");
  t.add_column("final_partition", "-");
  auto join = [](const std::vector<int>& v) {
    std::string out;
    for (int x : v) out += (out.empty() ? "" : "+") + std::to_string(x);
    return out.empty() ? std::string("-") : out;
  };
  auto log_row = [&](const std::string& name, double settle, const Outcomes& o) {
    // one row per decided collision (scenario, tau_settle repeated)
    if (o.records.empty())
      t.add_text_row({name, std::to_string(settle), "0", "-", "-", "-", "-", std::to_string(o.multibody),
                      join(o.final_sizes)});
    for (const auto& e : o.records)
      t.add_text_row({name, std::to_string(settle), std::to_string(o.records.size()), outcome_name(e.outcome),
                      std::to_string(e.size_i), std::to_string(e.size_j), join(e.fragments),
                      std::to_string(o.multibody), join(o.final_sizes)});
  };

  for (double settle : {kSettleContactTimes, 5.0, 20.0}) {
    const std::string tag = " (tau_settle = " + std::to_string(static_cast<int>(settle)) + " t_c)";
    // 2. Head-on below and above the sticking speed.
    const auto slow = head_on(s, 0.5 * vstar, 0, settle);
    log_row("head-on 0.5 v*", settle, slow);
    r.add(check_true("head-on at 0.5 v*: one (1,1) agglomeration" + tag,
                     one(slow, Outcome::Agglomeration, 1, 1) && slow.final_sizes.size() == 1, "sticks (ground truth)"));
    const auto fast = head_on(s, 2.0 * vstar, 0, settle);
    log_row("head-on 2 v*", settle, fast);
    r.add(check_true("head-on at 2 v*: one (1,1) rebound" + tag,
                     one(fast, Outcome::Rebound, 1, 1) && fast.final_sizes.size() == 2, "rebounds (ground truth)"));
    // 3. Glancing contact: impact parameter 0.9 (R_i + R_j) at 4 v*.
    const auto glance = head_on(s, 4.0 * vstar, 0.9 * 2 * s.R, settle);
    log_row("glancing b = 0.9 d at 4 v*", settle, glance);
    r.add(check_true("glancing contact: one (1,1) rebound, contact made" + tag,
                     one(glance, Outcome::Rebound, 1, 1) && glance.onsets >= 1, "brief contact, bodies part"));
    // 4. Doublet struck along its axis at 100 v*: loses a particle.
    {
      const double L = s.cfg.box_length_m, c = 0.5 * L;
      const double bond_gap = 0.5 * s.cfg.rupture_distance_m;
      const double v = 100.0 * vstar;
      std::vector<Particle> ps = {make(s, 0, {c - s.R - 0.5 * bond_gap, c, c}, {0, 0, 0}),
                                  make(s, 1, {c + s.R + 0.5 * bond_gap, c, c}, {0, 0, 0}),
                                  make(s, 2, {c + 3 * s.R + bond_gap + kStartGapDiameters * s.d, c, c}, {-v, 0, 0})};
      const auto o = run(s, ps, kStartGapDiameters * s.d / v + 40 * s.tc, settle);
      log_row("doublet struck at 100 v*", settle, o);
      const bool ok = one(o, Outcome::Breakage, 1, 2) && o.records[0].fragments == o.final_sizes &&
                      std::find(o.final_sizes.begin(), o.final_sizes.end(), 1) != o.final_sizes.end();
      r.add(check_true("doublet struck at 100 v*: one (1,2) breakage, fragments = final partition" + tag, ok,
                       "a particle leaves the doublet"));
    }
    // 5. Triplet (a straight chain) captures a slow singlet aimed between two of its members.
    {
      const double L = s.cfg.box_length_m, c = 0.5 * L;
      const double g = 0.5 * s.cfg.rupture_distance_m, pitch = 2 * s.R + g;
      const double v = 0.3 * vstar;
      // The singlet sits above the midpoint of members 1 and 2, at the height where it touches both.
      const double h = std::sqrt(std::pow(2 * s.R + g, 2) - 0.25 * pitch * pitch);
      std::vector<Particle> ps = {make(s, 0, {c - pitch, c, c}, {0, 0, 0}), make(s, 1, {c, c, c}, {0, 0, 0}),
                                  make(s, 2, {c + pitch, c, c}, {0, 0, 0}),
                                  make(s, 3, {c + 0.5 * pitch + 0.02 * s.R, c + h + kStartGapDiameters * s.d, c},
                                       {0, -v, 0})};
      const auto o = run(s, ps, kStartGapDiameters * s.d / v + 200 * s.tc, settle);
      log_row("triplet captures singlet", settle, o);
      r.add(check_true("triplet captures singlet with 2 contacts: one (1,3) agglomeration" + tag,
                       one(o, Outcome::Agglomeration, 1, 3) && o.max_bonds_of_last >= 2 && o.final_sizes.size() == 1,
                       "new bonds inside one agglomerate start no episode"));
    }
    // 6. Three singlets meeting at one point at once (120 degrees apart in the xy plane): every
    //    onset is a collision (flagged multibody), and at 4 v* each pair rebounds.
    {
      const double L = s.cfg.box_length_m, c = 0.5 * L;
      const double v = 4.0 * vstar;
      const double rc = (2 * s.R) / std::sqrt(3.0) + kStartGapDiameters * s.d;  // touching at rc0 = 2R/sqrt(3)
      std::vector<Particle> ps;
      for (int k = 0; k < 3; ++k) {
        const double a = 2 * M_PI * k / 3.0;
        ps.push_back(make(s, k, {c + rc * std::cos(a), c + rc * std::sin(a), c},
                          {-v * std::cos(a), -v * std::sin(a), 0}));
      }
      const auto o = run(s, ps, kStartGapDiameters * s.d / v + 40 * s.tc, settle);
      log_row("three singlets at once", settle, o);
      bool all_rebound = o.records.size() >= 2;
      for (const auto& e : o.records)
        all_rebound = all_rebound && e.outcome == Outcome::Rebound && e.multibody && e.size_i == 1 && e.size_j == 1;
      r.add(check_true("three bodies at once: every onset one multibody (1,1) collision, all rebound" + tag,
                       all_rebound && o.records.size() == o.started && o.open == 0 && o.final_sizes.size() == 3,
                       "docs/theory-events.md: every onset is a collision (final state: three singlets)"));
    }
    // 7. A pair that sticks is hit across its axis by a third singlet 12 t_c after its contact:
    //    after its contact (tau_decide = tau_settle / 2 <= 10 t_c), before it settled for tau_settle
    //    = 20 t_c (the case the earlier definition discarded as "interrupted"). Both collisions are
    //    counted: the first as the agglomeration it was, the second as the final state says.
    //    8. The same with the third singlet arriving 3 t_c after the contact, during it: every onset
    //    is still one collision with one outcome (checked), but the first is then judged on its own
    //    bonds (flagged overlapped) and its outcome may include what the third body did (logged).
    for (double arrive_tc : {12.0, 3.0}) {
      const double L = s.cfg.box_length_m, c = 0.5 * L;
      const double v = 0.5 * vstar, v3 = 0.1 * vstar;
      const double gap = kStartGapDiameters * s.d;
      const double t3 = gap / v + arrive_tc * s.tc;  // 0 and 1 touch at gap / v
      std::vector<Particle> ps = {make(s, 0, {c - s.R - 0.5 * gap, c, c}, {0.5 * v, 0, 0}),
                                  make(s, 1, {c + s.R + 0.5 * gap, c, c}, {-0.5 * v, 0, 0}),
                                  // 2 drops onto 1 across the pair's axis and touches it at t3
                                  make(s, 2, {c + s.R, c + 2 * s.R + v3 * t3, c}, {0, -v3, 0})};
      const auto o = run(s, ps, t3 + 200 * s.tc, settle);
      const std::string name = "stuck pair hit at " + std::to_string(static_cast<int>(arrive_tc)) + " t_c";
      log_row(name, settle, o);
      const EpisodeRecord* first = nullptr;
      const EpisodeRecord* second = nullptr;
      for (const auto& e : o.records) {
        if (e.size_i == 1 && e.size_j == 1) first = &e;
        if (e.size_i == 1 && e.size_j == 2) second = &e;
      }
      const bool counted = o.records.size() == 2 && first != nullptr && second != nullptr && o.open == 0;
      if (arrive_tc > 10.0) {
        const bool ok = counted && first->outcome == Outcome::Agglomeration &&
                        (second->outcome == Outcome::Agglomeration) == (o.final_sizes.size() == 1);
        r.add(check_true("stuck pair hit after its contact: (1,1) agglomeration, then a (1,2) collision matching "
                         "the final state" + tag,
                         ok, "no collision is discarded"));
      } else {
        r.add(check_true("stuck pair hit during its contact: both collisions counted, one outcome each" + tag,
                         counted, "every onset is one collision; the first is flagged overlapped"));
      }
    }
  }
  t.stamp_provenance("cohbench verify --filter V-LE-010");
  t.set_meta("sticking_speed_m_s", std::to_string(vstar));
  t.write(ctx.out_dir / "V-LE-010.csv");
  r.csv_files.push_back(ctx.out_dir / "V-LE-010.csv");
  return r;
}
