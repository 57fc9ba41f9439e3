// cohbench contact — Hertz normal contact with δ^¼ (Tsuji-type) viscous damping.
//
// MODEL CARD
//   Model:       Hertz elastic normal force plus a viscous term whose coefficient grows as δ^{1/4}
//                (Table 2 of [Kellogg2023], corrected per ERRATA.md "Hertz contact").
//   References:  [Kellogg2023, Table 2]; [Hertz1882]/[Johnson1985, Sec. 4.2] (elastic law and
//                impact time); [Tsuji1992] and LIGGGHTS `normal_model_hertz.h` (damping form).
//   Equations (as implemented, SI):
//     1/E_eff = (1 − ν_i²)/E_i + (1 − ν_j²)/E_j                (Table 2, corrected: ERRATA)
//     R_eff = R_i R_j/(R_i + R_j),  m_eff = m_i m_j/(m_i + m_j)   (Table 2)
//     F_el  = (4/3) E_eff √R_eff δ^{3/2}                          (Table 2)
//     η(δ)  = −(2√15/3) √(m_eff E_eff) R_eff^{1/4} δ^{1/4} ln e / √(π² + ln² e)   (Table 2, corrected)
//     F_n   = F_el + η dδ/dt for δ ≥ 0, 0 for δ < 0              (Table 2)
//   Damping-force choice (scene key `contact.damping_force`):
//     clipped (default): F_n = max(0, F_el + η dδ/dt) — a contact never pulls the bodies together;
//     tensile: the literal Table 2 sum, which turns attractive just before separation (the δ^{1/4}
//     damping outlives the δ^{3/2} spring as δ → 0). The effect on restitution is measured in
//     V-CON-002 and docs/theory-contact.md.
//   Sign convention: δ = R_i + R_j − |r_ij| > 0 in contact; dδ/dt = v_n > 0 on approach; a
//     positive force is repulsive, acting on i along +n_ij (n_ij from j to i). docs/conventions.md.
//   Validity: small overlaps δ ≪ R_eff (Hertz); no tangential force (the paper has none).
//   Scale invariance: with η ∝ δ^{1/4} the head-on restitution coefficient is independent of the
//     impact speed: m δ'' = −k δ^{3/2} − c δ^{1/4} δ' is invariant under δ → λ δ, t → λ^{-1/4} t
//     (both terms scale alike), which maps an impact at v onto one at λ^{5/4} v with the same
//     velocity ratio (docs/theory-contact.md). Clipping preserves this invariance.
//   Units: SI (m, kg, s, Pa, N).
//
// HOW THE DEM CALLS THIS (hot pair loop):
//   // once, at setup, per pair of body types (e.g. primary–primary):
//   const contact::HertzPair hp = contact::make_hertz_pair(body_i, body_j, e_int, mode);
//   // per contact, per step (inline, no allocation, no virtual call):
//   const double fn = hp.normal_force(delta, delta_dot);   // [N], > 0 repulsive along n_ij
//   // force on i: +fn * n_ij, on j: −fn * n_ij.
//   For agglomerates of identical primaries, the contact is primary–primary: one HertzPair.
//
// TANGENTIAL SEAM: the paper has no friction. A tangential law would be a separate kernel taking
//   its spring history as an explicit in/out argument (STYLE.md §1) and adding to the force; the
//   normal kernel below needs no change.
#pragma once
#include <cmath>
#include <string_view>

namespace cohbench::scene {
class Scene;
}

namespace cohbench::contact {

/// One body's material and inertia. SI units.
struct Body {
  double radius = 0;          ///< R [m], > 0
  double mass = 0;            ///< m [kg], > 0
  double youngs_modulus = 0;  ///< E [Pa], > 0
  double poisson_ratio = 0;   ///< ν [-], in [0, 0.5)
};
/// Throws InvalidParameter naming the field, value and range.
void validate(const Body& b);

/// Effective modulus E_eff [Pa]: 1/E_eff = (1−ν_i²)/E_i + (1−ν_j²)/E_j.  [Kellogg2023, Table 2, corrected]
double effective_modulus(const Body& a, const Body& b);
/// Effective radius R_eff = R_i R_j/(R_i + R_j) [m].  [Kellogg2023, Table 2]
double effective_radius(const Body& a, const Body& b);
/// Effective mass m_eff = m_i m_j/(m_i + m_j) [kg].  [Kellogg2023, Table 2]
double effective_mass(const Body& a, const Body& b);

/// The damping-coefficient prefactor c [kg s^-1 m^-1/4] with η(δ) = c δ^{1/4}:
///   c = −(2√15/3) √(m_eff E_eff) R_eff^{1/4} ln e / √(π² + ln² e) ≥ 0.
/// e in (0, 1]; e = 1 gives c = 0.  [Kellogg2023, Table 2, corrected per ERRATA]
double damping_prefactor(double e_eff_pa, double r_eff_m, double m_eff_kg, double restitution);

/// Whether the damped normal force may become attractive before separation.
enum class DampingForce { Clipped, Tensile };
/// "clipped" / "tensile" → enum; throws InvalidParameter otherwise.
DampingForce parse_damping_force(std::string_view name);
const char* damping_force_name(DampingForce m);

/// Pair constants precomputed once for a pair of body types; the kernel is inline.
struct HertzPair {
  double e_eff = 0;        ///< E_eff [Pa]
  double r_eff = 0;        ///< R_eff [m]
  double m_eff = 0;        ///< m_eff [kg]
  double k_hertz = 0;      ///< (4/3) E_eff √R_eff [N m^-3/2]
  double c_damp = 0;       ///< η/δ^{1/4} [kg s^-1 m^-1/4]
  DampingForce mode = DampingForce::Clipped;

  /// Elastic force (4/3) E_eff √R_eff δ^{3/2} [N] for δ > 0, else 0.  [Kellogg2023, Table 2]
  double elastic_force(double delta) const {
    return delta > 0 ? k_hertz * delta * std::sqrt(delta) : 0.0;
  }
  /// η(δ) = c δ^{1/4} [kg/s] for δ > 0, else 0.  [Kellogg2023, Table 2, corrected]
  double damping_coefficient(double delta) const {
    return delta > 0 ? c_damp * std::sqrt(std::sqrt(delta)) : 0.0;
  }
  /// Damping force η(δ) dδ/dt [N] (unclipped; positive on approach).  [Kellogg2023, Table 2]
  double damping_force(double delta, double delta_dot) const {
    return damping_coefficient(delta) * delta_dot;
  }
  /// Total normal contact force [N] (> 0 repulsive) at overlap δ [m] and rate dδ/dt [m/s]
  /// (> 0 on approach). Zero for δ ≤ 0. Clipped at zero unless mode == Tensile.
  /// [Kellogg2023, Table 2]
  double normal_force(double delta, double delta_dot) const {
    if (delta <= 0) return 0.0;
    const double sq = std::sqrt(delta);
    const double f = k_hertz * delta * sq + c_damp * std::sqrt(sq) * delta_dot;  // Table 2
    return (mode == DampingForce::Clipped && f < 0) ? 0.0 : f;
  }
  /// Elastic energy stored at overlap δ: (2/5) k_hertz δ^{5/2} [J] (∫ F_el dδ).
  double elastic_energy(double delta) const {
    return delta > 0 ? 0.4 * k_hertz * delta * delta * std::sqrt(delta) : 0.0;
  }
};

/// Builds the pair constants (validates both bodies and e in (0, 1]).  [Kellogg2023, Table 2]
HertzPair make_hertz_pair(const Body& a, const Body& b, double restitution, DampingForce mode);

/// Undamped Hertz impact: maximum overlap δ_max = (15 m_eff v² / (16 E_eff √R_eff))^{2/5} [m]
/// for a head-on impact at relative normal speed v [m/s] > 0.  [Johnson1985, Sec. 11.4]
double hertz_max_overlap(const HertzPair& p, double impact_speed);
/// Undamped Hertz contact duration t_c = 2 I δ_max / v, I = ∫₀¹ (1 − x^{5/2})^{-1/2} dx
/// = √π Γ(7/5)/Γ(9/10) = 1.4716..., so t_c = 2.9432 δ_max/v [s].  [Johnson1985, Sec. 11.4]
/// (derivation in docs/theory-contact.md)
double hertz_contact_time(const HertzPair& p, double impact_speed);
/// The prefactor 2 I = 2√π Γ(7/5)/Γ(9/10) of t_c = (2 I) δ_max / v (computed with std::tgamma).
double hertz_contact_time_prefactor();

/// Contact settings from a scene.
struct ContactParams {
  Body primary;            ///< one primary particle (particle.* keys; mass = ρ π d³/6)
  double restitution = 0;  ///< e_int [-], (0, 1]
  DampingForce mode = DampingForce::Clipped;
};
/// Reads particle.diameter, particle.density, particle.youngs_modulus, particle.poisson_ratio,
/// particle.restitution, contact.damping_force.
ContactParams contact_params(const scene::Scene& s);
void validate(const ContactParams& p);
/// The primary–primary pair of a scene (what the DEM uses for every contact).
HertzPair primary_pair(const ContactParams& p);

}  // namespace cohbench::contact
