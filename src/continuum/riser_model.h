// cohbench continuum — homogeneous (0-D) continuum model of the unbounded riser.
//
// Model card
//   Model: the spatially homogeneous (fully periodic, gradient-free) reduction of the continuum
//          theory of [Kellogg2023, Eqs. (8)-(28)] for S agglomerate sizes: number density n_i,
//          vertical mean velocity u_i and granular temperature T_i = m_i theta_i per size, and
//          the gas velocity u_g. Population balance Eqs. (8)-(16) (population_balance.h),
//          momentum Eq. (20), granular energy Eq. (21), gas Eqs. (27)-(28), closures from
//          src/kinetic: omega (Eq. 17), psi (Eqs. 18-19), <e_eff> (Eqs. 22-26), BSO drag (App. A),
//          Iddir–Arastoopour solid–solid drag F_D,ij and exchange/dissipation N_ij (App. B) with
//          Lebowitz g_ij.
//   References: [Kellogg2023]; [IddirArastoopour2005]; [Benyahia2006]; ERRATA.md ("The riser
//          continuum model as printed is not closed"). Every simplification and choice is listed
//          in docs/theory-riser.md.
//   Homogeneous reduction: all divergences vanish (convective terms, P_c, P_k, q_c, q_k), the
//          shear-production term (P : grad u) vanishes, and the gradient parts of F_D,ij and N_ij
//          vanish. eps_g = 1 - eps_s is constant (equivalent-volume agglomerates conserve volume),
//          so Eq. (27) is identically satisfied.
//   Choices (RiserParams): F_D,ip opposes relative motion (force on i = C_ip (u_p - u_i));
//          frame-free split of the drag generation term; granular energy carried by births and
//          deaths; regularised primitives for empty sizes; optional gas damping -3 K_gi theta_i;
//          gas weight included in dP/H (consistent) or left out of both.
//   Sign convention: y (vertical) positive upward; gravity acts in -y with magnitude g.
//   Units: SI. n [1/m^3], u [m/s], theta [m^2/s^2], T [J], forces per volume [N/m^3].
//   State vector (size 3S+1, scaled so that every entry is O(1) or a velocity/theta):
//          z[k]      = n_k / N0                     (N0 = eps_s / v_1: primaries per m^3)
//          z[S+k]    = (k+1) n_k u_k / N0           [m/s]   (= phi_k u_k, momentum)
//          z[2S+k]   = (k+1) n_k theta_k / N0       [m^2/s^2] (= n_k T_k/(N0 m_1), energy)
//          z[3S]     = u_g                          [m/s]
//   so sum_k (k+1) z[k] = 1 is the conserved primary-particle count.
#pragma once
#include <Eigen/Dense>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "continuum/inputs_table.h"
#include "kinetic/effective_restitution.h"
#include "scene/scene.h"

namespace cohbench::continuum {

/// Which fraction of the pair generation C_ip (u_i - u_p)^2 goes to size i.
enum class DragGenerationSplit {
  MassWeighted,  ///< m_p/(m_i + m_p): the split of a binary collision's velocity change (default)
  Equal,         ///< 1/2 each
};
/// Gas weight in Eq. (28) and in dP/H.
enum class GasGravity {
  Consistent,  ///< dP/H = g (rho_s eps_s + rho_g eps_g); the gas feels its own weight (default)
  None,        ///< dP/H = g rho_s eps_s; no gas weight (the alternative reading)
};
/// ODE steppers (Boost.Odeint).
enum class Stepper {
  Euler,        ///< fixed step, order 1 (MMS only)
  Rk4,          ///< fixed step, classical Runge–Kutta, order 4 (MMS only)
  Dopri5,       ///< error-controlled Dormand–Prince 5(4) (default)
  CashKarp54,   ///< error-controlled Cash–Karp 5(4)
  Msbdf,        ///< error-controlled, stiff: GSL variable-order BDF (msbdf) with a finite-difference Jacobian
};
Stepper parse_stepper(const std::string& name);
const char* to_string(Stepper s);

/// Everything the riser model needs. Symbols as in docs/theory-riser.md.
struct RiserParams {
  int sizes = 5;                       ///< S, number of sizes [-], 1..64
  double d1 = 64e-6;                   ///< d_1, primary diameter [m] > 0 (Table 1)
  double rho_s = 2500.0;               ///< rho_s, particle density [kg/m^3] > 0 (Table 1)
  double e_int = 0.97;                 ///< e_int, intrinsic restitution (0, 1] (Table 1)
  double rho_g = 0.97;                 ///< rho_g [kg/m^3] > 0 (Table 3)
  double mu_g = 1.8335e-5;             ///< mu_g [Pa s] > 0 (Table 3)
  double gravity = 9.81;               ///< |g| [m/s^2] >= 0, acting in -y
  double eps_s = 0.01;                 ///< total solids fraction [-] in (0, 0.64)
  double initial_theta = 1e-4;         ///< T_i/m_i at t = 0 [m^2/s^2] > 0 (Sec. 2.2.2)
  double target_gas_velocity = 0.515;  ///< u_g after the frame shift [m/s] (Table 3)
  // physics switches (all on for the riser; verification turns pieces off)
  bool aggregation = true;             ///< beta_ij from Eqs. (15), (17), (18)
  bool breakage = true;                ///< alpha_ij from Eqs. (16), (17), (19)
  bool gas_drag = true;                ///< K_g,i (App. A) in Eqs. (20), (28)
  bool solid_drag = true;              ///< F_D,ip (App. B) and its generation in Eq. (21)
  bool collisional_energy = true;      ///< N_ip (App. B) in Eq. (21)
  bool gas_damping = false;            ///< optional sink -3 K_g,i theta_i in Eq. (21) (ERRATA)
  GasGravity gas_gravity = GasGravity::Consistent;
  DragGenerationSplit generation_split = DragGenerationSplit::MassWeighted;
  kinetic::EeffLowerLimit eeff_lower_limit = kinetic::EeffLowerLimit::Pair;  ///< Eq. (22) lower limit
  bool like_pairs_distinct = true;     ///< omega_ii with 1/(1 + delta_ii) (docs/conventions.md); false: Eqs. 9-12 as
                                       ///< printed without it (i-i aggregation and breakage rates doubled)
  bool birth_death_energy = true;      ///< granular energy carried by births and deaths (docs/theory-riser.md item 3)
  bool drag_dense_at_switch = false;   ///< App. A at eps_s = 0.01 exactly on the dense branch (phi -> 0.01+)
  double empty_size_weight = 1e-12;    ///< w: regularisation of u_i, theta_i for n_i -> 0, relative to N0 (0, 1e-3]
  // numerics
  Stepper stepper = Stepper::Dopri5;
  double abs_tol = 1e-10;              ///< absolute tolerance on the scaled state (0, 1)
  double rel_tol = 1e-8;               ///< relative tolerance (0, 1)
  double steady_tol = 1e-6;            ///< steady when residual < this (see steady_residual) (0, 1)
  double check_interval = 0.02;        ///< simulated time between residual checks [s] > 0
  double max_time = 200.0;             ///< give up (not steady) after this simulated time [s] > 0
  /// give up (not steady) after this many stepper steps, accepted + rejected, a bound that does not
  /// depend on the machine's speed [1, 1e12]
  long long max_steps = 2000000;
  double initial_dt = 1e-6;            ///< first trial step [s] > 0
};
/// The largest total solids fraction the continuum riser accepts [-]. Its kinetic-theory closures
/// (Eqs. 17-21, App. B) are collisional only: they carry no frictional, enduring-contact stress,
/// which takes over in dense flows (MFiX, for one, switches its frictional stress on above a solids
/// fraction of 0.5 by default, EPS_F_MIN). Beyond this bound the model is outside its validity and
/// its transient crawls (steps of microseconds); docs/theory-riser.md.
inline constexpr double kContinuumMaxSolidsFraction = 0.5;

/// Refuses (InvalidParameter naming `option`) an eps_s outside (0, kContinuumMaxSolidsFraction].
void require_continuum_solids_fraction(std::string_view option, double eps_s);

/// Throws InvalidParameter naming the field, value and range.
void validate(const RiserParams& p);
/// Builds RiserParams from a scene (keys particle.*, gas.*, riser.*, closures.*, continuum.*).
RiserParams riser_params(const scene::Scene& scene);

/// Primitive (physical) variables of a state, with empty sizes regularised:
///   u_i = (P_i + w u_mix)/(phi_i + w i... ) -- see docs/theory-riser.md "Empty sizes".
struct RiserPrimitives {
  Eigen::VectorXd n;       ///< n_i [1/m^3] (clipped at 0)
  Eigen::VectorXd u;       ///< u_i [m/s]
  Eigen::VectorXd theta;   ///< theta_i = T_i/m_i [m^2/s^2] (> 0)
  Eigen::VectorXd eps;     ///< eps_i = n_i i v_1 [-]
  double u_g = 0;          ///< [m/s]
};

/// Optional per-term breakdown of one right-hand-side evaluation (SI, per volume).
struct RiserTerms {
  Eigen::VectorXd dndt;             ///< [1/(m^3 s)]
  Eigen::VectorXd gas_drag;         ///< K_g,i (u_g - u_i) [N/m^3]
  Eigen::VectorXd solid_drag;       ///< sum_p C_ip (u_p - u_i) [N/m^3]
  Eigen::VectorXd generation;       ///< drag generation of fluctuation energy [W/m^3]
  Eigen::VectorXd collisional;      ///< sum_p N_ip [W/m^3]
  Eigen::VectorXd gas_damping;      ///< -3 K_g,i theta_i [W/m^3]
  Eigen::VectorXd birth_momentum;   ///< momentum carried by births - deaths [N/m^3]
  Eigen::VectorXd birth_energy;     ///< fluctuation energy carried by births - deaths [W/m^3]
  Eigen::MatrixXd e_eff;            ///< <e_eff>_ij used [-]
  Eigen::MatrixXd beta, alpha;      ///< kernels [m^3/s]
  Eigen::VectorXd k_gas;            ///< K_g,i [kg/(m^3 s)]
};

/// The right-hand side dz/dt = f(z) (+ an optional forcing s(t) for manufactured solutions).
class RiserRhs {
 public:
  RiserRhs(RiserParams p, ContinuumInputs inputs);
  int sizes() const { return S_; }
  int state_size() const { return 3 * S_ + 1; }
  const RiserParams& params() const { return p_; }
  const ContinuumInputs& inputs() const { return in_; }
  double primaries_per_volume() const { return n0_; }   ///< N0 [1/m^3]
  double mass(int k) const { return m_[k]; }             ///< m_i [kg]
  double diameter(int k) const { return d_[k]; }         ///< d_i [m]
  double pressure_gradient() const { return dpdh_; }     ///< dP/H [Pa/m], upward force per volume

  /// The paper's initial state: all singlets, zero velocities, theta = initial_theta (Sec. 2.2.1).
  std::vector<double> initial_state() const;
  /// The state of given primitive variables (n [1/m^3], u [m/s], theta [m^2/s^2], u_g).
  std::vector<double> state_from_primitives(const Eigen::VectorXd& n, const Eigen::VectorXd& u,
                                            const Eigen::VectorXd& theta, double u_g) const;
  RiserPrimitives primitives(const double* z) const;

  /// dz/dt at time t. terms (may be null) receives the breakdown.  [Kellogg2023, Eqs. (8)-(28)]
  void operator()(const double* z, double* dzdt, double t, RiserTerms* terms = nullptr) const;
  template <class State>
  void operator()(const State& z, State& dzdt, double t) const { (*this)(&z[0], &dzdt[0], t); }

  /// Additive forcing s(t) (scaled state units per second) for manufactured solutions.
  std::function<void(double t, double* s)> forcing;

  /// The steady-state residual (see docs/theory-riser.md "Steady state"): the largest of
  /// |d phi_i/dt|, |d(phi_i u_i)/dt|/g, |du_g/dt|/g [1/s or -] and |d(phi_i theta_i)/dt|/theta_bar [1/s].
  double steady_residual(const double* z, const double* dzdt) const;
  /// sum_i i n_i / N0 (= 1 exactly for a conserving model).
  double primary_fraction(const double* z) const;
  /// Total vertical momentum per volume, solids + gas [kg/(m^2 s)].
  double total_momentum(const double* z) const;
  /// Total kinetic energy per volume, mean + fluctuation, solids + gas [J/m^3].
  double total_energy(const double* z) const;

 private:
  RiserParams p_;
  ContinuumInputs in_;
  int S_;
  double v1_, n0_, eps_g_, dpdh_;
  std::vector<double> d_, m_, dof_;
};

}  // namespace cohbench::continuum
