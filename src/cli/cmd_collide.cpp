// `cohbench collide` — head-on binary collision of two primary particles (Hertz + damping +
// capillary bridge): restitution, contact time, maximum overlap, sticking; critical velocity;
// e_eff(v) sweep beside the square-well closure (Eqs. 23, 25).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/process.h"
#include "cli/run_folder.h"
#include "cohesion/capillary_surrogates.h"
#include "contact/binary_collision.h"
#include "core/atomic_file.h"
#include "core/gnuplot_style.h"
#include "core/table.h"
#include "core/validate.h"

namespace cohbench::cli {

namespace {

constexpr double kDefaultSpeed = 0.01;        ///< m/s, above the default v_crit (~3.3 mm/s)
constexpr int kDefaultSweepPoints = 40;
constexpr double kSweepMaxRatio = 30.0;       ///< sweep v from v_c (1 + 1e-4) to 30 v_c
constexpr double kSweepMinExcess = 1e-4;

Json result_json(const contact::CollisionResult& r, const contact::CollisionSetup& s) {
  Json j;
  j["restitution"] = r.restitution;
  j["contact_time_s"] = r.contact_time;
  j["max_overlap_m"] = r.max_overlap;
  j["stuck"] = r.stuck;
  j["impact_speed_m_s"] = s.impact_speed;
  j["outgoing_speed_m_s"] = r.outgoing_speed;
  j["hertz_contact_time_s"] = r.hertz_contact_time;
  j["hertz_max_overlap_m"] = contact::hertz_max_overlap(s.pair, s.impact_speed);
  j["integrator"] = contact::integrator_name(s.integrator);
  j["steps_per_tc"] = s.steps_per_tc;
  j["dt_s"] = r.dt;
  j["steps"] = r.steps;
  j["force_evaluations"] = r.force_evaluations;
  j["energy_in_J"] = r.energy_in;
  j["energy_out_J"] = r.energy_out;
  j["duration_s"] = r.duration;
  return j;
}

std::string sweep_gnuplot() {
  return "# e_eff(v): head-on DEM collision vs the square-well closure (Eqs. 23, 25)\n" + gnuplot_style() +
         "set terminal @cb_term size 900,600\n"
         "set output 'collide_sweep.png'\n"
         "set key bottom right\n"
         "set logscale x\nset format x '%g'\nset xtics (0.5, 1, 2, 5, 10, 20, 50, 100)\n"
         "set xlabel 'impact speed over critical sticking speed v / v_{crit}'\n"
         "set ylabel 'effective restitution e_{eff}'\n"
         "set title 'head-on collision of two primaries: e_{eff}(v) against the square-well closure'\n"
         "plot 'collide_sweep.csv' using 2:3 skip 0 with points lt 1 title 'simulation (adaptive integrator)', \\\n"
         "     '' using 2:4 with lines lt 2 lw 2 title 'Eq. 23, D_{well} from Eq. 25, e_{int} (scene)', \\\n"
         "     '' using 2:5 with lines lt 3 dt 2 lw 2 title 'Eq. 23 with e_{int} = e_0 (no-cohesion restitution)'\n";
}

}  // namespace

COHBENCH_COMMAND(collide, "collide", "head-on binary collision: restitution, contact time, v_crit, e_eff(v) sweep") {
  CommonFlags f;
  OptionParser p("cohbench collide [--v SPEED] [--cohesion on|off] [--integrator NAME] [--steps-per-tc N]\n"
                 "                [--find-vcrit | --sweep [--points N] [--out DIR]] [--set key=value ...] [--json]",
                 "Two primary particles of the scene (particle.*, contact.*, cohesion.* keys) collide head on\n"
                 "at relative speed --v. Integrators: forward-euler, semi-implicit-euler, velocity-verlet\n"
                 "(dt = t_c(v)/N with the undamped Hertz contact time t_c), adaptive (Boost.Odeint\n"
                 "Dormand-Prince 5(4) with event location; the reference). --find-vcrit bisects the\n"
                 "sticking velocity; --sweep tabulates e_eff(v) for v > v_crit beside Eq. 23 with D_well\n"
                 "from Eq. 25 and writes DIR/collide_sweep.csv, .gp and .png (gnuplot).",
                 f, kOptJson | kOptScene | kOptOut | kOptQuick);
  double v = kDefaultSpeed, rel_tol = 1e-10, vcrit_tol = 1e-6;
  std::string cohesion_on = "on", integrator = "adaptive";
  int steps = 200, points = kDefaultSweepPoints;
  bool find_vcrit = false, sweep = false, overwrite = false;
  p.options().add_options()("v", po::value<double>(&v)->value_name("SPEED"), "impact (relative normal) speed [m/s] (default 0.01)")(
      "cohesion", po::value<std::string>(&cohesion_on)->value_name("on|off"), "capillary cohesion (default on)")(
      "integrator", po::value<std::string>(&integrator)->value_name("NAME"),
      "forward-euler | semi-implicit-euler | velocity-verlet | adaptive (default)")(
      "steps-per-tc", po::value<int>(&steps)->value_name("N"), "fixed-step schemes: steps per contact time (default 200)")(
      "rel-tol", po::value<double>(&rel_tol)->value_name("TOL"), "adaptive: relative tolerance (default 1e-10)")(
      "find-vcrit", po::bool_switch(&find_vcrit), "bisect the critical sticking velocity")(
      "vcrit-tol", po::value<double>(&vcrit_tol)->value_name("TOL"), "relative bracket width of --find-vcrit (default 1e-6)")(
      "sweep", po::bool_switch(&sweep), "tabulate e_eff(v) beside Eq. 23 (writes CSV + gnuplot figure)")(
      "points", po::value<int>(&points)->value_name("N"), "sweep points (default 40; --quick: 12)")(
      "overwrite", po::bool_switch(&overwrite), kOverwriteHelp);
  po::variables_map vm;
  if (!p.parse(args, vm)) return kExitOk;
  if (cohesion_on != "on" && cohesion_on != "off")
    throw InvalidParameter("--cohesion = " + cohesion_on + ": must be on or off");
  require_in_range("--v", v, Range::positive(), "m/s");
  require_in_range("--steps-per-tc", steps, Range::at_least(4), "-");
  require_in_range("--rel-tol", rel_tol, Range::closed(1e-14, 1e-2), "-");  // contact::validate's rel_tol range
  require_in_range("--vcrit-tol", vcrit_tol, Range::closed(1e-12, 0.1), "-");
  if (f.quick && !vm.count("points")) points = 12;
  require_in_range("--points", points, Range::closed(2, 10000), "-");
  if (find_vcrit && sweep) throw UsageError("--find-vcrit and --sweep are exclusive (--sweep finds v_crit itself)");
  if (sweep) claim_run_folder(f.out.empty() ? std::string("out/collide") : f.out, RunKind::CollideSweep, overwrite);

  const scene::Scene sc = load_scene(f, scene::kShearScene);
  const contact::ContactParams cp = contact::contact_params(sc);
  scene::Scene sc_coh = sc;
  if (cohesion_on == "off") sc_coh.set("cohesion.enabled", scene::Value(false), "--cohesion off");
  const auto table = cohesion::CapillaryForceTable::from_scene(sc_coh);
  contact::CollisionSetup s;
  s.pair = contact::primary_pair(cp);
  s.cohesion = &table;
  s.impact_speed = v;
  s.integrator = contact::parse_integrator(integrator);
  s.steps_per_tc = steps;
  s.rel_tol = rel_tol;
  contact::validate(s);

  Json meta{{"cohesion", cohesion_on == "on" && table.enabled()},
            {"surrogate", cohesion::surrogate_kind_name(table.kind())},
            {"damping_force", contact::damping_force_name(cp.mode)},
            {"restitution_input", cp.restitution},
            {"m_eff_kg", s.pair.m_eff},
            {"rupture_distance_m", table.rupture_distance()}};

  if (!find_vcrit && !sweep) {
    Json j = result_json(contact::simulate_collision(s), s);
    for (auto& [k, val] : meta.items()) j[k] = val;
    emit(j, f);
    return kExitOk;
  }
  if (!table.enabled()) throw InvalidParameter("--find-vcrit/--sweep need cohesion: --cohesion on and cohesion.enabled = true");
  const contact::CriticalVelocity c = contact::find_critical_velocity(s, vcrit_tol);
  const double e_int = cp.restitution;
  Json j{{"critical_velocity_m_s", c.critical_velocity}, {"stuck_below_m_s", c.stuck_below},
         {"rebound_above_m_s", c.rebound_above}, {"simulations", c.simulations},
         {"integrator", contact::integrator_name(s.integrator)}};
  const double d_well = e_int < 1 ? contact::square_well_depth(s.pair.m_eff, c.critical_velocity, e_int) : 0.0;
  j["d_well_J"] = d_well;
  j["cohesive_energy_J"] = table.cohesive_energy();
  for (auto& [k, val] : meta.items()) j[k] = val;
  if (sweep) {
    // e_0: the restitution without cohesion (speed-independent, V-CON-002).
    contact::CollisionSetup s0 = s;
    s0.cohesion = nullptr;
    const double e0 = contact::simulate_collision(s0).restitution;
    const double d_well0 = contact::square_well_depth(s.pair.m_eff, c.critical_velocity, e0);
    Table t;
    t.add_column("v_m_s", "m/s");
    t.add_column("v_over_vcrit", "-");
    t.add_column("e_sim", "-");
    t.add_column("e_eq23_eint", "-");
    t.add_column("e_eq23_e0", "-");
    t.add_column("stuck", "-");
    double max_dev = 0;
    for (int i = 0; i < points; ++i) {
      const double ratio = (1.0 + kSweepMinExcess) *
                           std::pow(kSweepMaxRatio / (1.0 + kSweepMinExcess), double(i) / (points - 1));
      s.impact_speed = ratio * c.rebound_above;
      const auto r = contact::simulate_collision(s);
      const double e23 = contact::square_well_restitution(s.impact_speed, s.pair.m_eff, d_well, c.critical_velocity, e_int);
      const double e23b = contact::square_well_restitution(s.impact_speed, s.pair.m_eff, d_well0, c.critical_velocity, e0);
      max_dev = std::max(max_dev, std::abs(r.restitution - e23b));
      t.add_row({s.impact_speed, s.impact_speed / c.critical_velocity, r.restitution, e23, e23b, r.stuck ? 1.0 : 0.0});
    }
    t.set_meta("critical_velocity_m_s", format_number(c.critical_velocity));
    t.set_meta("e_int", format_number(e_int));
    t.set_meta("e0_no_cohesion", format_number(e0));
    t.stamp_provenance("cohbench collide --sweep");
    const std::filesystem::path out = f.out.empty() ? std::filesystem::path("out/collide") : std::filesystem::path(f.out);
    std::filesystem::create_directories(out);
    t.write(out / "collide_sweep.csv");
    write_file_atomic(out / "collide_sweep.gp", sweep_gnuplot());
    bool plotted = false;
    plotted = run_gnuplot(out, "collide_sweep.gp");
    j["e0_no_cohesion"] = e0;
    j["sweep_points"] = points;
    j["max_abs_deviation_from_eq23_e0"] = max_dev;
    j["csv"] = (out / "collide_sweep.csv").string();
    j["plot"] = plotted ? (out / "collide_sweep.png").string() : "";
  }
  emit(j, f);
  return kExitOk;
}

}  // namespace cohbench::cli
