// Scene keys: DEM engine and oscillating-shear protocol (Sec. 2.1.1-2.1.2, Table 1). Owned by src/dem.
#include "scene/scene.h"
#include "core/error.h"
#include "core/validate.h"

namespace cohbench::scene {

void declare_dem_keys(Schema& s) {
  const std::vector<std::string> shear = {kShearScene};
  const std::vector<std::string> both = {kShearScene, kRiserScene};
  s.choice("dem.integrator", "semi-implicit-euler", {"semi-implicit-euler", "velocity-verlet"},
           "time integrator (Sec. 2.1.2: 'Euler' read as semi-implicit Euler, see docs/errata.md)", shear);
  s.real("dem.steps_per_contact_time", 50.0, "-", Range::at_least(1.0),
         "dt = t_c / this, t_c the Hertz contact time at dem.reference_impact_speed", both);
  s.real("dem.reference_impact_speed", 1.0, "m/s", Range::positive(),
         "impact speed at which the Hertz contact time fixing dt is evaluated", both);
  s.boolean("dem.allow_underresolved_dt", false,
            "accept dt > t_c/10 (refused by default: a contact would not be resolved)", both);
  s.integer("dem.particles", 471, Range::at_least(2), "N, number of particles (Table 1)", shear);
  s.real("dem.box_length_over_diameter", 13.51, "-", Range::positive(), "L/d, cubic box side over d_1 (Table 1)", shear);
  s.real("shear.solids_fraction", 0.1, "-", Range::open(0.0, 0.64), "eps_s, solid volume fraction (Table 1)", shear);
  s.real_list("shear.rates", {75.0, 200.0}, "1/s", Range::non_negative(), 1, 1000,
              "shear-rate steps of one oscillation, gamma_dot (Sec. 2.1.1: 75 and 200 1/s)", shear);
  s.real_list("shear.durations", {1.0, 1.0}, "s", Range::positive(), 1, 1000,
              "duration of each step in shear.rates (Sec. 2.1.1: 1 s intervals)", shear);
  s.integer("shear.oscillations", 5, Range::at_least(1), "number of oscillations per replicate (Sec. 2.1.3)", shear);
  s.real("shear.initial_random_fraction", 4.6, "-", Range::closed(0.0, 1e4),
         "initial random velocity: standard deviation of each component as a fraction of gamma_dot_0 d. 4.6 "
         "(default) starts near the steady 75 1/s temperature, a hot start that stays dispersed (Sec. 2.1.1 in "
         "docs/errata.md); 0.01 is the earlier cold start, whose first 75 1/s interval bonds every particle into "
         "one box-spanning agglomerate that survived all 10 s in 3 of 10 replicates (docs/theory-dem.md sec. 5)",
         shear);
  s.integer("shear.replicates", 10, Range::at_least(1), "replicates in the paper's ensemble (Sec. 2.1.3)", shear);
  // Observers and outputs of `cohbench shear` (owned by the observers room, src/dem/shear_run.h).
  s.real("shear.sample_contact_times", 0.1, "-", Range::open_closed(0.0, 0.1),
         "observer sample interval K*dt as a fraction of t_c (K*dt <= t_c/10: no contact born and ended unseen)", shear);
  s.real("shear.settle_contact_times", 10.0, "-", Range::closed(1.0, 1000.0),
         "tau_settle / t_c: quiet time that ends a collision episode (docs/theory-events.md)", shear);
  s.real("shear.decide_contact_times", 5.0, "-", Range::closed(0.0, 1000.0),
         "tau_decide / t_c: a pending collision touched by a new one is decided then if its partition has been "
         "quiet this long (its contact is over), else it goes on, flagged overlapped (docs/theory-events.md); <= "
         "shear.settle_contact_times",
         shear);
  s.real("shear.max_collision_contact_times", 100.0, "-", Range::closed(1.0, 1e5),
         "tau_max / t_c: a collision still rearranging this long after its onset is decided from its partition "
         "then (docs/theory-events.md); >= shear.settle_contact_times",
         shear);
  s.integer("shear.temperature_sample_every", 10, Range::closed(1, 1000000),
            "temperatures, number densities and the fraction above S are averaged over every this-many-th observer "
            "sample (events use every sample; consecutive samples are t_c/10 apart, far below the collision time)",
            shear);
  s.integer("shear.max_size", 5, Range::closed(1, 1000), "S, largest agglomerate size tabulated (docs/conventions.md)", shear);
  s.real("shear.output_interval", 1e-3, "s", Range::positive(), "time-series (CSV) row interval", shear);
  s.real("shear.checkpoint_interval", 0.1, "s", Range::positive(),
         "simulated time between checkpoints (a killed run loses at most this much)", shear);
  s.real("shear.snapshot_interval", 0.0, "s", Range::non_negative(),
         "particle snapshots (extended XYZ, OVITO/ParaView) every this much simulated time; 0 = off", shear);
  s.choice("shear.snapshot_format", "xyz", {"xyz", "vtp", "both"},
           "snapshot files: extended XYZ (OVITO, ASE), VTK PolyData .vtp with a snapshots.pvd collection "
           "(ParaView), or both",
           shear);
  s.integer("shear.summary_blocks", 20, Range::closed(2, 10000),
            "blocks for the standard error of the summary temperature (block averaging)", shear);
  s.add_event_time_check("shear.settle_contact_times", "shear.decide_contact_times", "shear.max_collision_contact_times");
  s.add_check([](const Scene& sc) {
    if (!sc.has("shear.rates")) return;
    const auto& r = sc.reals("shear.rates");
    const auto& d = sc.reals("shear.durations");
    if (r.size() != d.size())
      throw InvalidParameter("scene keys shear.rates (" + std::to_string(r.size()) + " steps) and shear.durations (" +
                             std::to_string(d.size()) + " steps): must have the same length");
  });
}

}  // namespace cohbench::scene
