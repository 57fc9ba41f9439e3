// cohbench contact — head-on binary collision of two bodies: Hertz + damping (+ capillary bridge).
//
// MODEL CARD
//   Model:       the relative-coordinate ODE of a head-on (normal) impact,
//                  m_eff dδ²/dt² = −F_cont(δ, dδ/dt) + F_coh(D = −δ),   δ(0) = −D_start, δ'(0) = v,
//                with F_cont from hertz.h (Table 2, corrected) and F_coh from a CapillaryForceTable
//                (Eqs. 2-3). δ = overlap (> 0 in contact), v = impact speed > 0 (approach).
//                [Kellogg2023, Eq. (1), Table 2, Eqs. (2)-(7)]
//   Start/end:   the bodies start at the edge of the interaction range, D_start = D_r with
//                cohesion (0 without); the collision ends when D > D_start while separating
//                (no force acts there, so the speed is final): restitution = −δ'(end)/v.
//                "stuck": the separating bodies turn back while still interacting (they stay
//                bound: agglomeration), or the run exceeds kMaxContactTimes undamped t_c.
//   Integrators: forward Euler (explicit, energy-gaining on a Hertz spring), semi-implicit
//                (symplectic) Euler, velocity Verlet (with one velocity corrector so that the
//                velocity-dependent damping stays second order), all with dt = t_c(v)/N where
//                t_c is the undamped Hertz contact time at the impact speed; and `adaptive`:
//                Boost.Odeint controlled Dormand–Prince 5(4) with dense output, integrated region
//                by region (free, bridge, plateau, contact, clipped contact) with the right-hand
//                side pinned to the region, and each region change (contact start/end, D_min,
//                D_r, clip onset) located by bisection on the dense output; the stepper restarts
//                at every event. The maximum overlap is located as the root of δ' on the dense
//                output. This is the accurate reference.
//   Units: SI.
#pragma once
#include <string_view>

#include "cohesion/capillary_surrogates.h"
#include "contact/hertz.h"

namespace cohbench::contact {

enum class Integrator { ForwardEuler, SemiImplicitEuler, VelocityVerlet, Adaptive };
/// "forward-euler" | "semi-implicit-euler" | "velocity-verlet" | "adaptive"; else InvalidParameter.
Integrator parse_integrator(std::string_view name);
const char* integrator_name(Integrator i);

/// A run that has not separated after this many undamped contact times counts as stuck.
inline constexpr double kMaxContactTimes = 200.0;

struct CollisionSetup {
  HertzPair pair;                                       ///< contact law of the two bodies
  const cohesion::CapillaryForceTable* cohesion = nullptr;  ///< null or disabled: no cohesion
  double impact_speed = 0;                              ///< v [m/s], > 0
  Integrator integrator = Integrator::Adaptive;
  int steps_per_tc = 200;                               ///< N: dt = t_c(v)/N (fixed-step schemes), >= 4
  double rel_tol = 1e-10;                               ///< adaptive: relative tolerance (abs scaled)
};
void validate(const CollisionSetup& s);

struct CollisionResult {
  double restitution = 0;       ///< −δ'(end)/v [-] (0 if stuck)
  double contact_time = 0;      ///< duration of the first contact, δ > 0 [s]
  double max_overlap = 0;       ///< max δ [m]
  bool stuck = false;           ///< bodies stay bound (no separation)
  double outgoing_speed = 0;    ///< −δ'(end) [m/s]
  double hertz_contact_time = 0;  ///< undamped analytic t_c(v) [s] (sets dt)
  double dt = 0;                ///< fixed step [s] (adaptive: mean accepted step)
  long steps = 0;               ///< time steps taken (adaptive: accepted steps)
  long force_evaluations = 0;   ///< right-hand-side evaluations
  double energy_in = 0;         ///< ½ m_eff v² [J]
  double energy_out = 0;        ///< ½ m_eff v_out² [J]
  double duration = 0;          ///< simulated time [s]
};

/// Runs one head-on collision.  [Kellogg2023, Eq. (1)]
CollisionResult simulate_collision(const CollisionSetup& s);

struct CriticalVelocity {
  double critical_velocity = 0;  ///< v_crit [m/s]: stuck below, rebound above
  double stuck_below = 0;        ///< bracket [m/s]
  double rebound_above = 0;      ///< bracket [m/s]
  int simulations = 0;
};
/// Bisects the sticking/rebound boundary (with setup's integrator; its impact_speed is the
/// first guess) to relative bracket width rel_tol. Throws NumericalFailure if no bracket is
/// found within [1e-9, 1e3] m/s.
CriticalVelocity find_critical_velocity(const CollisionSetup& s, double rel_tol = 1e-6);

/// Square-well depth from the critical velocity, D_well = 2 m_eff v_c² e²/(1 − e²) [J]
/// (e in (0, 1)).  [Kellogg2023, Eq. (25)]
double square_well_depth(double m_eff, double v_crit, double e_int);
/// Square-well effective restitution H(v − v_c) (e² + (e² − 1) D_well/(2 m_eff v²))^{1/2} [-],
/// evaluated literally (with D_well from Eq. (25) it equals e √(1 − v_c²/v²), ERRATA). 0 for
/// v ≤ v_c.  [Kellogg2023, Eqs. (23)-(24)]
double square_well_restitution(double v, double m_eff, double d_well, double v_crit, double e_int);

}  // namespace cohbench::contact
