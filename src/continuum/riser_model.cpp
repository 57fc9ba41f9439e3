// cohbench continuum — homogeneous riser model; see riser_model.h and docs/theory-riser.md.
#include "continuum/riser_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "continuum/population_balance.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"
#include "kinetic/collision_frequency.h"
#include "kinetic/drag_bso.h"
#include "kinetic/effective_restitution.h"
#include "kinetic/iddir_arastoopour.h"
#include "kinetic/radial_distribution.h"
#include "kinetic/success_factors.h"

namespace cohbench::continuum {

using constants::kPi;

Stepper parse_stepper(const std::string& name) {
  if (name == "euler") return Stepper::Euler;
  if (name == "rk4") return Stepper::Rk4;
  if (name == "dopri5") return Stepper::Dopri5;
  if (name == "cash_karp54") return Stepper::CashKarp54;
  if (name == "msbdf") return Stepper::Msbdf;
  throw InvalidParameter("continuum.stepper = '" + name + "': must be one of euler, rk4, dopri5, cash_karp54, msbdf");
}

const char* to_string(Stepper s) {
  switch (s) {
    case Stepper::Euler: return "euler";
    case Stepper::Rk4: return "rk4";
    case Stepper::Dopri5: return "dopri5";
    case Stepper::CashKarp54: return "cash_karp54";
    case Stepper::Msbdf: return "msbdf";
  }
  throw InvalidParameter("Stepper: unknown enumerator");
}

void validate(const RiserParams& p) {
  require_in_range("RiserParams.sizes", p.sizes, Range::closed(1, 64));
  require_in_range("RiserParams.d1", p.d1, Range::positive(), "m");
  require_in_range("RiserParams.rho_s", p.rho_s, Range::positive(), "kg/m^3");
  require_in_range("RiserParams.e_int", p.e_int, Range::open_closed(0.0, 1.0));
  require_in_range("RiserParams.rho_g", p.rho_g, Range::positive(), "kg/m^3");
  require_in_range("RiserParams.mu_g", p.mu_g, Range::positive(), "Pa s");
  require_in_range("RiserParams.gravity", p.gravity, Range::non_negative(), "m/s^2");
  require_in_range("RiserParams.eps_s", p.eps_s, Range::open(0.0, 0.64));
  require_in_range("RiserParams.initial_theta", p.initial_theta, Range::positive(), "m^2/s^2");
  require_in_range("RiserParams.target_gas_velocity", p.target_gas_velocity, Range(), "m/s");
  require_in_range("RiserParams.empty_size_weight", p.empty_size_weight, Range::open_closed(0.0, 1e-3));
  require_in_range("RiserParams.abs_tol", p.abs_tol, Range::open(0.0, 1.0));
  require_in_range("RiserParams.rel_tol", p.rel_tol, Range::open(0.0, 1.0));
  require_in_range("RiserParams.steady_tol", p.steady_tol, Range::open(0.0, 1.0));
  require_in_range("RiserParams.check_interval", p.check_interval, Range::positive(), "s");
  require_in_range("RiserParams.max_time", p.max_time, Range::positive(), "s");
  require_in_range("RiserParams.max_steps", static_cast<double>(p.max_steps), Range::closed(1, 1e12));
  require_in_range("RiserParams.initial_dt", p.initial_dt, Range::positive(), "s");
}

void require_continuum_solids_fraction(std::string_view option, double eps_s) {
  if (Range::open_closed(0.0, kContinuumMaxSolidsFraction).contains(eps_s)) return;
  throw InvalidParameter(std::string(option) + " = " + format_number(eps_s) + ": must be in (0, " +
                         format_number(kContinuumMaxSolidsFraction) +
                         "] for the continuum riser (its kinetic-theory closures have no frictional stress, "
                         "which dominates denser flows; docs/theory-riser.md)");
}

RiserParams riser_params(const scene::Scene& sc) {
  RiserParams p;
  p.sizes = static_cast<int>(sc.integer("closures.sizes"));
  p.d1 = sc.real("particle.diameter");
  p.rho_s = sc.real("particle.density");
  p.e_int = sc.real("particle.restitution");
  p.rho_g = sc.real("gas.density");
  p.mu_g = sc.real("gas.viscosity");
  p.gravity = sc.real("riser.gravity");
  p.eps_s = sc.real("riser.solids_fraction");
  p.initial_theta = sc.real("riser.initial_theta");
  p.target_gas_velocity = sc.real("riser.target_gas_velocity");
  p.eeff_lower_limit = kinetic::parse_eeff_lower_limit(sc.choice("closures.eeff_lower_limit"));
  p.stepper = parse_stepper(sc.choice("continuum.stepper"));
  p.abs_tol = sc.real("continuum.abs_tol");
  p.rel_tol = sc.real("continuum.rel_tol");
  p.steady_tol = sc.real("continuum.steady_tol");
  p.check_interval = sc.real("continuum.check_interval");
  p.max_time = sc.real("continuum.max_time");
  p.max_steps = sc.integer("continuum.max_steps");
  p.initial_dt = sc.real("continuum.initial_dt");
  p.empty_size_weight = sc.real("continuum.empty_size_weight");
  p.gas_damping = sc.boolean("continuum.gas_damping");
  p.gas_gravity = sc.choice("continuum.gas_gravity") == "none" ? GasGravity::None : GasGravity::Consistent;
  p.generation_split = sc.choice("continuum.generation_split") == "equal" ? DragGenerationSplit::Equal
                                                                          : DragGenerationSplit::MassWeighted;
  p.like_pairs_distinct = sc.choice("continuum.like_pair_counting") == "distinct";
  p.birth_death_energy = sc.choice("continuum.birth_death_energy") == "carried";
  p.drag_dense_at_switch = sc.choice("continuum.drag_branch_at_switch") == "dense";
  p.aggregation = sc.boolean("continuum.aggregation");
  p.breakage = sc.boolean("continuum.breakage");
  validate(p);
  return p;
}

RiserRhs::RiserRhs(RiserParams p, ContinuumInputs inputs) : p_(std::move(p)), in_(std::move(inputs)), S_(p_.sizes) {
  validate(p_);
  if (in_.sizes() < S_)
    throw InvalidParameter("continuum inputs '" + in_.origin + "' cover " + std::to_string(in_.sizes()) +
                           " sizes: the model needs S = " + std::to_string(S_));
  v1_ = kPi * p_.d1 * p_.d1 * p_.d1 / 6.0;
  n0_ = p_.eps_s / v1_;
  eps_g_ = 1.0 - p_.eps_s;
  // dP/H: the weight of the system per volume, applied upward (Sec. 2.2.1, Eq. 20).
  dpdh_ = p_.gravity * (p_.rho_s * p_.eps_s + (p_.gas_gravity == GasGravity::Consistent ? p_.rho_g * eps_g_ : 0.0));
  for (int k = 0; k < S_; ++k) {
    d_.push_back(p_.d1 * std::cbrt(k + 1.0));           // d_i = d_1 i^(1/3)
    m_.push_back((k + 1.0) * p_.rho_s * v1_);           // m_i = i m_1
    dof_.push_back(kinetic::dof_for_size(k + 1));       // text after Eq. (19)
  }
}

std::vector<double> RiserRhs::initial_state() const {
  Eigen::VectorXd n = Eigen::VectorXd::Zero(S_), u = Eigen::VectorXd::Zero(S_), th = Eigen::VectorXd::Zero(S_);
  n(0) = n0_;
  th(0) = p_.initial_theta;
  return state_from_primitives(n, u, th, 0.0);
}

std::vector<double> RiserRhs::state_from_primitives(const Eigen::VectorXd& n, const Eigen::VectorXd& u,
                                                    const Eigen::VectorXd& theta, double u_g) const {
  std::vector<double> z(static_cast<std::size_t>(state_size()), 0.0);
  for (int k = 0; k < S_; ++k) {
    const double zn = n(k) / n0_;
    z[static_cast<std::size_t>(k)] = zn;
    z[static_cast<std::size_t>(S_ + k)] = (k + 1.0) * zn * u(k);
    z[static_cast<std::size_t>(2 * S_ + k)] = (k + 1.0) * zn * theta(k);
  }
  z[static_cast<std::size_t>(3 * S_)] = u_g;
  return z;
}

RiserPrimitives RiserRhs::primitives(const double* z) const {
  RiserPrimitives q;
  q.n.resize(S_);
  q.u.resize(S_);
  q.theta.resize(S_);
  q.eps.resize(S_);
  double phi_sum = 0, p_sum = 0, e_sum = 0;
  for (int k = 0; k < S_; ++k) {
    const double phi = (k + 1.0) * std::max(z[k], 0.0);  // clip: a stepper may overshoot below 0
    phi_sum += phi;
    p_sum += z[S_ + k];
    e_sum += z[2 * S_ + k];
  }
  const double u_mix = phi_sum > 0 ? p_sum / phi_sum : 0.0;
  const double th_mix = phi_sum > 0 && e_sum > 0 ? e_sum / phi_sum : p_.initial_theta;
  // Precision floor: theta must stay > 0 for sqrt(sigma2); far below any physical value.
  const double th_floor = 1e-12 * p_.initial_theta;
  const double w = p_.empty_size_weight;
  for (int k = 0; k < S_; ++k) {
    const double phi = (k + 1.0) * std::max(z[k], 0.0);
    q.n(k) = std::max(z[k], 0.0) * n0_;
    q.eps(k) = phi * p_.eps_s;  // eps_i = n_i i v_1
    // Regularised ratios (docs/theory-riser.md "Empty sizes"): exact for phi >> w, the mixture
    // value for an empty size.
    q.u(k) = (z[S_ + k] + w * u_mix) / (phi + w);
    q.theta(k) = std::max((z[2 * S_ + k] + w * th_mix) / (phi + w), th_floor);
  }
  q.u_g = z[3 * S_];
  return q;
}

void RiserRhs::operator()(const double* z, double* dzdt, double t, RiserTerms* terms) const {
  const RiserPrimitives q = primitives(z);
  const int S = S_;
  const double g = p_.gravity;
  // Radial distribution at contact (Lebowitz, App. B, eps_g = 1 - sum eps_k).
  const std::vector<double> eps_v(q.eps.data(), q.eps.data() + S);
  const auto gmat = kinetic::lebowitz_g0_matrix(d_, eps_v);
  Eigen::MatrixXd beta = Eigen::MatrixXd::Zero(S, S), alpha = Eigen::MatrixXd::Zero(S, S);
  Eigen::MatrixXd e_eff = Eigen::MatrixXd::Zero(S, S), c_drag = Eigen::MatrixXd::Zero(S, S);
  Eigen::MatrixXd n_exch = Eigen::MatrixXd::Zero(S, S);  // N_ip [W/m^3], energy of i from i-p collisions
  for (int i = 0; i < S; ++i)
    for (int j = i; j < S; ++j) {
      const bool like = i == j;
      const bool like_half = like && p_.like_pairs_distinct;  // 1/(1 + delta_ij) in omega (docs/conventions.md)
      const double sigma2 = kinetic::relative_velocity_variance(q.theta(i), dof_[i], q.theta(j), dof_[j]);
      const double dcoll = in_.d_coll(i, j);
      const double g0 = gmat[i][j];
      if (p_.aggregation && in_.v_a_crit(i, j) > 0.0)  // [Kellogg2023, Eqs. (15), (17), (18)]
        beta(i, j) = beta(j, i) =
            kinetic::aggregation_kernel(kinetic::psi_agglomeration(in_.v_a_crit(i, j), sigma2), dcoll, g0, sigma2, like_half);
      if (p_.breakage && std::isfinite(in_.v_b_crit(i, j)))  // [Kellogg2023, Eqs. (16), (17), (19)]
        alpha(i, j) = alpha(j, i) =
            kinetic::breakage_kernel(kinetic::psi_breakage(in_.v_b_crit(i, j), sigma2), dcoll, g0, sigma2, like_half);
      // <e_eff>_ij, Eqs. (22)-(26).
      e_eff(i, j) = e_eff(j, i) =
          p_.eeff_lower_limit == kinetic::EeffLowerLimit::Singlet
              ? kinetic::mean_e_eff(in_.v_a_crit(i, j), sigma2, p_.e_int, in_.v_a_crit(0, 0))
              : kinetic::mean_e_eff(in_.v_a_crit(i, j), sigma2, p_.e_int);
      // Iddir–Arastoopour homogeneous closures (App. B), T in joules, e_ij = <e_eff>_ij.
      const kinetic::IaSpecies si{d_[i], m_[i], q.n(i), m_[i] * q.theta(i)};
      const kinetic::IaSpecies sj{d_[j], m_[j], q.n(j), m_[j] * q.theta(j)};
      if (p_.solid_drag && !like)  // C_ij of F_D,ij = C_ij (u_j - u_i)
        c_drag(i, j) = c_drag(j, i) = kinetic::ia_drag_coefficient(si, sj, g0, e_eff(i, j));
      if (p_.collisional_energy) {
        n_exch(i, j) = kinetic::ia_energy_exchange(si, sj, g0, e_eff(i, j));
        if (!like) n_exch(j, i) = kinetic::ia_energy_exchange(sj, si, g0, e_eff(i, j));
      }
    }
  // Population balance, Eqs. (8)-(16).
  const PairEvents ev = pair_event_rates(q.n, beta, alpha);
  const Eigen::VectorXd dndt = dndt_from_events(ev);
  // Momentum and fluctuation energy carried by births and deaths (docs/theory-riser.md).
  Eigen::VectorXd bmom = Eigen::VectorXd::Zero(S), bene = Eigen::VectorXd::Zero(S);
  for (int j = 0; j < S; ++j)
    for (int k = j; k < S; ++k) {
      const double a = ev.aggregation(j, k), b = ev.breakage(j, k);
      if (a == 0.0 && b == 0.0) continue;
      const double pj = m_[j] * q.u(j), pk = m_[k] * q.u(k);
      const double ej = 1.5 * m_[j] * q.theta(j), ek = 1.5 * m_[k] * q.theta(k);
      // deaths: a body leaves with its population's mean momentum and fluctuation energy (Eq. 20)
      bmom(j) -= (a + b) * pj;
      bmom(k) -= (a + b) * pk;
      bene(j) -= (a + b) * ej;
      bene(k) -= (a + b) * ek;
      if (a != 0.0) {  // aggregation j + k -> l: momentum conserved, fluctuations mass-averaged
        const int l = j + k + 1;
        const double M = m_[j] + m_[k];
        const double w = (pj + pk) / M;
        const double t_new = (m_[j] * m_[j] * q.theta(j) + m_[k] * m_[k] * q.theta(k)) / M;  // T of the newborn [J]
        bmom(l) += a * (pj + pk);
        bene(l) += a * (1.5 * t_new + 0.5 * M * (w - q.u(l)) * (w - q.u(l)));
      }
      if (b != 0.0) {  // breakage: j + k singlets, each keeping its parent's velocity
        const double m1 = m_[0];
        bmom(0) += b * (pj + pk);
        bene(0) += b * ((j + 1.0) * (1.5 * m1 * q.theta(j) + 0.5 * m1 * (q.u(j) - q.u(0)) * (q.u(j) - q.u(0))) +
                        (k + 1.0) * (1.5 * m1 * q.theta(k) + 0.5 * m1 * (q.u(k) - q.u(0)) * (q.u(k) - q.u(0))));
      }
    }
  if (!p_.birth_death_energy) bene.setZero();  // Eq. (21) as printed: births and deaths carry no T
  // Gas–solid drag (App. A) with the total solids fraction (at the branch switch 0.01 exactly, the
  // dense branch's limit phi -> 0.01+ when asked; docs/theory-riser.md item 7).
  const double phi_drag = p_.drag_dense_at_switch && p_.eps_s == kinetic::kBsoDiluteLimit
                              ? std::nextafter(kinetic::kBsoDiluteLimit, 1.0)
                              : p_.eps_s;
  Eigen::VectorXd kg = Eigen::VectorXd::Zero(S), fgas = Eigen::VectorXd::Zero(S);
  if (p_.gas_drag)
    for (int i = 0; i < S; ++i) {
      const double slip = q.u_g - q.u(i);
      const double re = kinetic::bso_reynolds(p_.rho_g, p_.mu_g, phi_drag, std::abs(slip), d_[i]);
      const double F = kinetic::bso_drag(phi_drag, re).F;
      kg(i) = kinetic::bso_volumetric_coefficient(p_.mu_g, phi_drag, q.eps(i), d_[i], F);
      fgas(i) = kg(i) * slip;  // [Kellogg2023, Eq. (20)] K_g,i (u_g - u_i)
    }
  Eigen::VectorXd fsol = Eigen::VectorXd::Zero(S), gen = Eigen::VectorXd::Zero(S), coll = Eigen::VectorXd::Zero(S);
  Eigen::VectorXd damp = Eigen::VectorXd::Zero(S);
  for (int i = 0; i < S; ++i) {
    for (int p = 0; p < S; ++p) {
      if (p == i) continue;
      const double du = q.u(p) - q.u(i);
      fsol(i) += c_drag(i, p) * du;  // F_D,ip opposes relative motion (ERRATA sign choice)
      const double share = p_.generation_split == DragGenerationSplit::Equal ? 0.5 : m_[p] / (m_[i] + m_[p]);
      gen(i) += share * c_drag(i, p) * du * du;  // frame-free split of sum_p u_i . F_D,ip
    }
    for (int p = 0; p < S; ++p) coll(i) += n_exch(i, p);  // [Kellogg2023, Eq. (21)] sum_p N_ip
    if (p_.gas_damping) damp(i) = -3.0 * kg(i) * q.theta(i);  // optional sink (ERRATA), MFiX form
  }
  const double scale = n0_ * m_[0];  // N0 m_1 [kg/m^3]
  double gas_force = p_.gas_gravity == GasGravity::Consistent ? eps_g_ * dpdh_ - eps_g_ * p_.rho_g * g : eps_g_ * dpdh_;
  for (int i = 0; i < S; ++i) {
    dzdt[i] = dndt(i) / n0_;  // [Kellogg2023, Eq. (8)]
    // [Kellogg2023, Eq. (20)], homogeneous: eps_i dP/H - n_i m_i g + K(u_g - u_i) + F_D + births - deaths
    const double f = q.eps(i) * dpdh_ - q.n(i) * m_[i] * g + fgas(i) + fsol(i) + bmom(i);
    dzdt[S + i] = f / scale;
    // [Kellogg2023, Eq. (21)], homogeneous: d(n T)/dt = 2/3 [sum_p N_ip + generation] (+ births, sink)
    dzdt[2 * S + i] = (2.0 / 3.0) * (coll(i) + gen(i) + damp(i) + bene(i)) / scale;
    gas_force -= fgas(i);  // [Kellogg2023, Eq. (28)] - sum_i F_drag,g,i
  }
  dzdt[3 * S] = gas_force / (eps_g_ * p_.rho_g);  // [Kellogg2023, Eqs. (27)-(28)], homogeneous
  if (forcing) {
    std::vector<double> s(static_cast<std::size_t>(state_size()));
    forcing(t, s.data());
    for (int k = 0; k < state_size(); ++k) dzdt[k] += s[static_cast<std::size_t>(k)];
  }
  for (int k = 0; k < state_size(); ++k)
    if (!std::isfinite(dzdt[k]))
      throw NumericalFailure("riser right-hand side: component " + std::to_string(k) + " is not finite at t = " +
                             format_number(t) + " s");
  if (terms != nullptr) {
    terms->dndt = dndt;
    terms->gas_drag = fgas;
    terms->solid_drag = fsol;
    terms->generation = gen;
    terms->collisional = coll;
    terms->gas_damping = damp;
    terms->birth_momentum = bmom;
    terms->birth_energy = bene;
    terms->e_eff = e_eff;
    terms->beta = beta;
    terms->alpha = alpha;
    terms->k_gas = kg;
  }
}

double RiserRhs::steady_residual(const double* z, const double* dzdt) const {
  double th_bar = 0;
  for (int k = 0; k < S_; ++k) th_bar += z[2 * S_ + k];
  th_bar = std::max(th_bar, 1e-12 * p_.initial_theta);
  const double g = p_.gravity > 0 ? p_.gravity : constants::kGravity;
  double r = std::abs(dzdt[3 * S_]) / g;
  for (int k = 0; k < S_; ++k) {
    r = std::max(r, std::abs((k + 1.0) * dzdt[k]));          // d phi_k/dt [1/s]
    r = std::max(r, std::abs(dzdt[S_ + k]) / g);             // d(phi_k u_k)/dt / g [-]
    r = std::max(r, std::abs(dzdt[2 * S_ + k]) / th_bar);    // d(phi_k theta_k)/dt / theta_bar [1/s]
  }
  return r;
}

double RiserRhs::primary_fraction(const double* z) const {
  double s = 0;
  for (int k = 0; k < S_; ++k) s += (k + 1.0) * z[k];
  return s;
}

double RiserRhs::total_momentum(const double* z) const {
  double p = 0;
  for (int k = 0; k < S_; ++k) p += z[S_ + k];
  return p * n0_ * m_[0] + eps_g_ * p_.rho_g * z[3 * S_];
}

double RiserRhs::total_energy(const double* z) const {
  double e = 0;
  for (int k = 0; k < S_; ++k) {
    const double phi = (k + 1.0) * z[k];
    if (phi > 0) e += 0.5 * z[S_ + k] * z[S_ + k] / phi;  // mean: 1/2 phi u^2
    e += 1.5 * z[2 * S_ + k];                             // fluctuation: 3/2 phi theta
  }
  return e * n0_ * m_[0] + 0.5 * eps_g_ * p_.rho_g * z[3 * S_] * z[3 * S_];
}

}  // namespace cohbench::continuum
