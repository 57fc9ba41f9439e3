// Hertz contact with δ^{1/4} damping — see hertz.h for the model card.
#include "contact/hertz.h"

#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"
#include "scene/scene.h"

namespace cohbench::contact {

void validate(const Body& b) {
  require_in_range("Body.radius", b.radius, Range::positive(), "m");
  require_in_range("Body.mass", b.mass, Range::positive(), "kg");
  require_in_range("Body.youngs_modulus", b.youngs_modulus, Range::positive(), "Pa");
  require_in_range("Body.poisson_ratio", b.poisson_ratio, Range::closed_open(0.0, 0.5), "-");
}

double effective_modulus(const Body& a, const Body& b) {
  // [Kellogg2023, Table 2, corrected per ERRATA: (1 - nu^2), own modulus in each term]
  const double inv = (1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                     (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus;
  return 1.0 / inv;
}

double effective_radius(const Body& a, const Body& b) {
  return a.radius * b.radius / (a.radius + b.radius);  // [Kellogg2023, Table 2]
}

double effective_mass(const Body& a, const Body& b) {
  return a.mass * b.mass / (a.mass + b.mass);  // [Kellogg2023, Table 2]
}

double damping_prefactor(double e_eff_pa, double r_eff_m, double m_eff_kg, double restitution) {
  require_in_range("restitution", restitution, Range::open_closed(0.0, 1.0), "-");
  const double ln_e = std::log(restitution);
  // [Kellogg2023, Table 2, corrected per ERRATA: the square root closes before R^{1/4} ln e]
  const double k2sqrt15_3 = 2.0 * std::sqrt(15.0) / 3.0;
  return -k2sqrt15_3 * std::sqrt(m_eff_kg * e_eff_pa) * std::sqrt(std::sqrt(r_eff_m)) * ln_e /
         std::sqrt(constants::kPi * constants::kPi + ln_e * ln_e);
}

DampingForce parse_damping_force(std::string_view name) {
  if (name == "clipped") return DampingForce::Clipped;
  if (name == "tensile") return DampingForce::Tensile;
  throw InvalidParameter("contact.damping_force = " + std::string(name) + ": must be one of clipped, tensile");
}

const char* damping_force_name(DampingForce m) {
  switch (m) {
    case DampingForce::Clipped: return "clipped";
    case DampingForce::Tensile: return "tensile";
    default: throw InvalidParameter("DampingForce: unknown enum value");
  }
}

HertzPair make_hertz_pair(const Body& a, const Body& b, double restitution, DampingForce mode) {
  validate(a);
  validate(b);
  HertzPair p;
  p.e_eff = effective_modulus(a, b);
  p.r_eff = effective_radius(a, b);
  p.m_eff = effective_mass(a, b);
  p.k_hertz = 4.0 / 3.0 * p.e_eff * std::sqrt(p.r_eff);  // [Kellogg2023, Table 2]
  p.c_damp = damping_prefactor(p.e_eff, p.r_eff, p.m_eff, restitution);
  p.mode = mode;
  return p;
}

double hertz_max_overlap(const HertzPair& p, double impact_speed) {
  require_in_range("impact_speed", impact_speed, Range::positive(), "m/s");
  // Energy balance 1/2 m v^2 = (2/5) k delta_max^{5/2}.  [Johnson1985, Sec. 11.4]
  return std::pow(1.25 * p.m_eff * impact_speed * impact_speed / p.k_hertz, 0.4);
}

double hertz_contact_time_prefactor() {
  // 2 * int_0^1 (1 - x^{5/2})^{-1/2} dx = 2 sqrt(pi) Gamma(7/5) / Gamma(9/10)
  return 2.0 * std::sqrt(constants::kPi) * std::tgamma(1.4) / std::tgamma(0.9);
}

double hertz_contact_time(const HertzPair& p, double impact_speed) {
  return hertz_contact_time_prefactor() * hertz_max_overlap(p, impact_speed) / impact_speed;  // [Johnson1985, Sec. 11.4]
}

ContactParams contact_params(const scene::Scene& s) {
  ContactParams c;
  const double d = s.real("particle.diameter");
  c.primary.radius = 0.5 * d;
  c.primary.mass = s.real("particle.density") * constants::kPi / 6.0 * d * d * d;
  c.primary.youngs_modulus = s.real("particle.youngs_modulus");
  c.primary.poisson_ratio = s.real("particle.poisson_ratio");
  c.restitution = s.real("particle.restitution");
  c.mode = parse_damping_force(s.choice("contact.damping_force"));
  validate(c);
  return c;
}

void validate(const ContactParams& p) {
  validate(p.primary);
  require_in_range("ContactParams.restitution", p.restitution, Range::open_closed(0.0, 1.0), "-");
}

HertzPair primary_pair(const ContactParams& p) {
  return make_hertz_pair(p.primary, p.primary, p.restitution, p.mode);
}

}  // namespace cohbench::contact
