// cohbench coupling — the DEM riser with two-way gas coupling (see riser_dem.h for the model card).
#include "coupling/riser_dem.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/atomic_file.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/table.h"
#include "core/validate.h"
#include "coupling/filter.h"
#include "coupling/self_response.h"
#include "dem/checkpoint.h"
#include "dem/observe_snapshot.h"
#include "kinetic/drag_bso.h"

namespace cohbench::coupling {

namespace {

/// The per-particle inputs of the external-force hook (each n values; read only).
struct HookArrays {
  const double *vx, *vy, *vz, *beta, *ux, *uy, *uz, *cx, *cy, *cz;
};

// The hook's loop, outside the lambda with restrict-qualified arrays: no output aliases an input
// (forces, impulses and the coupling arrays are distinct buffers), which lets the compiler vectorise
// it. Element-wise, so the result is the same in any order. F = beta (u - v) + c, Eq. (29) [N];
// with Accumulate, also j += beta (u - v) dt [N s], the drag impulse of the interval.
template <bool Accumulate>
void add_hook_forces(int n, const HookArrays& h, double dt_s, double* __restrict jx, double* __restrict jy,
                     double* __restrict jz, double* __restrict fx, double* __restrict fy, double* __restrict fz) {
  const double *__restrict vx = h.vx, *__restrict vy = h.vy, *__restrict vz = h.vz, *__restrict beta = h.beta;
  const double *__restrict ux = h.ux, *__restrict uy = h.uy, *__restrict uz = h.uz;
  const double *__restrict cx = h.cx, *__restrict cy = h.cy, *__restrict cz = h.cz;
  for (int i = 0; i < n; ++i) {
    const double dx = beta[i] * (ux[i] - vx[i]);
    const double dy = beta[i] * (uy[i] - vy[i]);
    const double dz = beta[i] * (uz[i] - vz[i]);
    if constexpr (Accumulate) {
      jx[i] += dx * dt_s;
      jy[i] += dy * dt_s;
      jz[i] += dz * dt_s;
    }
    fx[i] += dx + cx[i];
    fy[i] += dy + cy[i];
    fz[i] += dz + cz[i];
  }
}

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr double kPi = constants::kPi;
}  // namespace

// ---------------------------------------------------------------------------------------------
// spec

RiserDemSpec riser_dem_spec(const scene::Scene& s, int particles_override) {
  RiserDemSpec p;
  p.box_m = {s.real("riser.width"), s.real("riser.height"), s.real("riser.width")};
  p.diameter_m = s.real("particle.diameter");
  p.density_kg_m3 = s.real("particle.density");
  const double vol = p.box_m[0] * p.box_m[1] * p.box_m[2];
  const double vp = kPi / 6.0 * std::pow(p.diameter_m, 3);
  const double eps = s.real("riser.solids_fraction");
  require_in_range("--particles", particles_override, Range::at_least(0));
  p.particles = particles_override > 0 ? particles_override : static_cast<int>(std::lround(eps * vol / vp));
  require(p.particles >= 1, "riser.solids_fraction", format_number(eps),
          "gives no particle in the box (N = eps_s V / V_p rounds to 0); raise it or give --particles");
  p.solids_fraction = p.particles * vp / vol;
  p.gravity_m_s2 = s.real("riser.gravity");
  p.target_gas_velocity_m_s = s.real("riser.target_gas_velocity");
  p.filter_width_m = s.real("riser.filter_width_over_diameter") * p.diameter_m;
  p.self_correction = s.boolean("riser.self_correction");
  p.drag_fraction = s.choice("riser.drag_fraction") == "mean" ? DragFraction::Mean : DragFraction::Local;
  p.frozen = s.boolean("riser.frozen_particles");
  p.duration_s = s.real("riser.duration");
  p.averaging_start_s = s.real("riser.averaging_start");
  require(p.averaging_start_s < p.duration_s, "riser.averaging_start", format_number(p.averaging_start_s),
          "must be below riser.duration = " + format_number(p.duration_s) + " s");
  p.output_interval_s = s.real("riser.output_interval");
  p.checkpoint_interval_s = s.real("riser.checkpoint_interval");
  p.gas_step_fraction = s.real("riser.gas_step_fraction");
  p.gas_drag_courant = s.real("riser.gas_drag_courant");
  p.intervals_per_gas_step = static_cast<int>(s.integer("riser.intervals_per_gas_step"));
  p.sizes = static_cast<int>(s.integer("closures.sizes"));
  p.summary_blocks = static_cast<int>(s.integer("riser.summary_blocks"));
  p.grid = gas::grid_for_box(p.box_m, s.real("riser.grid_ratio") * p.diameter_m);
  gas::validate(p.grid);
  p.gas.density = s.real("gas.density");
  p.gas.viscosity = s.real("gas.viscosity");
  p.gas.gravity = {0.0, -p.gravity_m_s2, 0.0};
  p.gas.scheme = gas::time_scheme_from_string(s.choice("riser.gas_scheme"));
  p.gas.preconditioner = gas::preconditioner_from_string(s.choice("riser.gas_preconditioner"));
  p.gas.cfl = s.real("riser.gas_cfl");
  p.gas.viscous_safety = s.real("riser.gas_viscous_safety");
  // the balancing mean gradient: G = -(rho_g V_g + M_s) |g| / V in y (Sec. 2.2.1)
  const double vs = p.particles * vp;
  const double ms = p.density_kg_m3 * vs;
  p.gas.mean_pressure_gradient = {0.0, -(p.gas.density * (vol - vs) + ms) * p.gravity_m_s2 / vol, 0.0};
  gas::validate(p.gas);
  p.dem.box_lengths_m = p.box_m;
  p.dem.protocol = {{0.0, 1.0}};  // no shear: the Lees-Edwards box reduces to a periodic one
  p.dem.integrator = dem::Integrator::SemiImplicitEuler;
  dem::apply_particle_physics(p.dem, s);
  dem::validate(p.dem);
  // the collision observer (riser_collisions.h): K dt <= riser.collision_sample_contact_times t_c
  p.collision_tracking = s.boolean("riser.collision_tracking");
  {
    auto& c = p.collisions;
    const double mass = p.density_kg_m3 * vp;
    c.contact_time_s = dem::hertz_contact_time(0.5 * p.diameter_m, mass, p.dem.youngs_modulus_pa, p.dem.poisson_ratio,
                                               s.real("dem.reference_impact_speed"));
    const double dt = p.dem.dt_s;
    // the t_c/10 requirement only binds when the observer runs
    c.sample_steps = dem::observer_sample_steps("riser.collision_sample_contact_times",
                                                s.real("riser.collision_sample_contact_times"), c.contact_time_s, dt,
                                                p.collision_tracking);
    c.sample_interval_s = static_cast<double>(c.sample_steps) * dt;
    c.events.settle_time_s = s.real("riser.collision_settle_contact_times") * c.contact_time_s;
    c.events.decide_time_s = s.real("riser.collision_decide_contact_times") * c.contact_time_s;
    c.events.max_duration_s = s.real("riser.collision_max_contact_times") * c.contact_time_s;
    c.sizes = p.sizes;
    c.window_start_s = p.averaging_start_s;
    c.box_volume_m3 = vol;
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// the coupled system

struct RiserDem::Impl {
  Impl(const gas::PeriodicGrid& g, double sigma) : transfer(g, sigma) {}
  Transfer transfer;
  std::unique_ptr<SelfResponse> self;
  // per particle, frozen over an interval
  std::vector<double> ux, uy, uz;       // undisturbed gas velocity [m/s]
  std::vector<double> beta;             // drag coefficient [kg/s]
  std::vector<double> cx, cy, cz;       // gravity + pressure force [N]
  std::vector<double> jx, jy, jz;       // drag impulse of the interval [N s]
  // the hook adds F_drag dt to j while this is set: from the interval's first force evaluation
  // (refresh_forces) to the one before its last step's, i.e. exactly the drags its kicks apply
  bool accumulate = false;
  // carried between intervals (checkpointed)
  std::vector<double> fpx, fpy, fpz;    // mean drag over the previous gas step [N]
  std::vector<double> fnx, fny, fnz;    // the same, being summed over this gas step's intervals [N]
  double dt_prev = 0;                   // length of the previous gas step [s]
  double dt_last = 0;                   // length of the last gas step [s]
  // the gas step's filtered fields, G (1 - eps_g) and G A_cf u_a: filtered once at the gas step's
  // start (gather()) and interpolated at every coupling interval's positions (gather_particles())
  std::vector<double> gphi;
  std::array<std::vector<double>, 3> gu;
  // scratch
  std::vector<double> a, b, c, phi, selfw, field;
  mutable std::vector<double> rate;     // drag_rate_max(): the deposited coefficients B [kg/(m^3 s)]
  gas::FaceField src;
  double vp = 0;                        // particle volume [m^3]
  int k_last = 0;
};

RiserDem::RiserDem(const RiserDemSpec& spec, std::vector<dem::Particle> particles)
    : spec_(spec), gas_(spec.grid, spec.gas) {
  sys_ = std::make_unique<dem::DemSystem>(spec_.dem, std::move(particles));
  impl_ = std::make_shared<Impl>(gas_.grid(), spec_.filter_width_m);
  auto& m = *impl_;
  const std::size_t n = static_cast<std::size_t>(sys_->size());
  for (auto* v : {&m.ux, &m.uy, &m.uz, &m.beta, &m.cx, &m.cy, &m.cz, &m.jx, &m.jy, &m.jz,
                  &m.fpx, &m.fpy, &m.fpz, &m.fnx, &m.fny, &m.fnz})
    v->assign(n, 0.0);
  m.vp = kPi / 6.0 * std::pow(spec_.diameter_m, 3);
  for (int a = 0; a < 3; ++a) m.src[static_cast<std::size_t>(a)].assign(gas_.grid().size(), 0.0);
  // Initial eps_g from the initial positions (gas at rest).
  m.transfer.set_positions(sys_->x().data(), sys_->y().data(), sys_->z().data(), n);
  m.transfer.deposit(std::vector<double>(n, m.vp), m.field);
  for (auto& v : m.field) v = 1.0 - v;
  gas_.set_eps(m.field);
  if (spec_.self_correction) {
    SelfResponseParams sp;
    sp.viscosity_pa_s = spec_.gas.viscosity;
    sp.density_kg_m3 = spec_.gas.density;
    sp.gas_fraction = 1.0 - spec_.solids_fraction;
    const double vol = spec_.box_m[0] * spec_.box_m[1] * spec_.box_m[2];
    const double mg = spec_.gas.density * vol * (1.0 - spec_.solids_fraction);
    const double ms = spec_.density_kg_m3 * vol * spec_.solids_fraction;
    // share of the slip carried by the gas over the grid in the zero-momentum frame (frozen: all)
    sp.gas_share = spec_.frozen ? 1.0 : ms / (ms + mg);
    sp.max_slip_m_s = std::max(2.0, 8.0 * isolated_terminal_slip());
    // Brinkman screening by the other particles: n beta(U) at the box's eps_s
    const double n_other = (spec_.particles - 1) / vol;
    const double phi = spec_.solids_fraction, d = spec_.diameter_m, mu = spec_.gas.viscosity, rho = spec_.gas.density;
    sp.screening = [n_other, phi, d, mu, rho](double u) {
      const double F = kinetic::bso_drag(phi, kinetic::bso_reynolds(rho, mu, phi, u, d)).F;
      return n_other * kinetic::bso_particle_drag_coefficient(mu, phi, d, F);
    };
    m.self = std::make_unique<SelfResponse>(m.transfer.filter(), sp);
  }
  // The hook: gravity + pressure (constant over an interval) + drag beta (u - v).
  Impl* mp = impl_.get();
  sys_->set_external_force([mp](const dem::DemSystem& s, double* fx, double* fy, double* fz) {
    const HookArrays h{s.vx().data(), s.vy().data(), s.vz().data(), mp->beta.data(), mp->ux.data(), mp->uy.data(),
                       mp->uz.data(), mp->cx.data(), mp->cy.data(), mp->cz.data()};
    if (mp->accumulate)  // the drag this evaluation hands to the next kick, into the interval's impulse
      add_hook_forces<true>(s.size(), h, s.dt(), mp->jx.data(), mp->jy.data(), mp->jz.data(), fx, fy, fz);
    else
      add_hook_forces<false>(s.size(), h, 0.0, nullptr, nullptr, nullptr, fx, fy, fz);
  });
}

double homogeneous_slip(const RiserDemSpec& spec, double phi) {
  require_in_range("homogeneous_slip: phi", phi, Range::closed_open(0.0, 0.64), "-");
  const double d = spec.diameter_m, mu = spec.gas.viscosity, rho = spec.gas.density;
  const double vp = kPi / 6.0 * d * d * d;
  // the force the drag must carry: V_p (rho_s - rho_g) g V_g / V (the weight less the mean gradient)
  const double net = vp * (spec.density_kg_m3 - rho) * spec.gravity_m_s2 * (1.0 - spec.solids_fraction);
  if (net <= 0.0) return 0.0;
  struct P {
    double d, mu, rho, net, phi;
  } par{d, mu, rho, net, phi};
  gsl_function f;
  f.function = [](double s, void* v) {
    const auto* q = static_cast<const P*>(v);
    const double re = kinetic::bso_reynolds(q->rho, q->mu, q->phi, s, q->d);
    const double F = kinetic::bso_drag(q->phi, re).F;  // App. A
    return kinetic::bso_particle_drag_coefficient(q->mu, q->phi, q->d, F) * s - q->net;
  };
  f.params = &par;
  // bracket [0, hi]: f(0) = -net < 0; widen hi from the Stokes slip until the drag exceeds net
  // ((1 - phi)^2 F < 1 is possible at large phi, where the Stokes slip is not an upper bound)
  double hi = net / (3.0 * kPi * mu * d);
  for (int k = 0; k < 60 && f.function(hi, &par) <= 0.0; ++k) hi *= 2.0;
  if (!(f.function(hi, &par) > 0.0))
    throw NumericalFailure("homogeneous_slip: no slip up to " + format_number(hi) + " m/s carries the weight at phi = " +
                           format_number(phi));
  gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(solver, &f, 0.0, hi);
  double root = hi;
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(solver);
    root = gsl_root_fsolver_root(solver);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver), gsl_root_fsolver_x_upper(solver), 0.0, 1e-14) ==
        GSL_SUCCESS)
      break;
  }
  gsl_root_fsolver_free(solver);
  return root;
}

void RiserDem::set_uniform_gas_velocity(const std::array<double, 3>& u) {
  gas::FaceField f;
  for (int a = 0; a < 3; ++a) f[static_cast<std::size_t>(a)].assign(gas_.grid().size(), u[static_cast<std::size_t>(a)]);
  gas_.set_velocity(f);
}

std::array<double, 3> RiserDem::mean_gas_velocity() const {
  const auto p = gas_.total_momentum();
  const double m = gas_.total_mass();
  return {p[0] / m, p[1] / m, p[2] / m};
}

void RiserDem::gather() {
  const auto t0 = Clock::now();
  auto& m = *impl_;
  // the gas fields the gas step's intervals gather from, filtered once: G (1 - eps_g), G A_cf u_a
  m.field.resize(gas_.grid().size());
  for (std::size_t c = 0; c < m.field.size(); ++c) m.field[c] = 1.0 - gas_.eps()[c];
  m.transfer.filter_cells(m.field, m.gphi);
  for (int a = 0; a < 3; ++a) m.transfer.filter_faces(gas_.velocity(a), a, m.gu[static_cast<std::size_t>(a)]);
  gather_particles();
  // pressure gradient: the periodic part of the last gas step (its impulse, spread over this gas
  // step: scaled by dt_prev / dt of this gas step in advance()) and the mean G. Gathered at the
  // positions the gas step's eps_g was deposited from, so that the particles receive the impulse
  // the gas gave (the cancellation in riser_dem.h); frozen over the gas step's intervals.
  m.transfer.gather_face(gas_.pressure_gradient(0), 0, m.a);
  m.transfer.gather_face(gas_.pressure_gradient(1), 1, m.b);
  m.transfer.gather_face(gas_.pressure_gradient(2), 2, m.c);
  coupling_s_ += seconds_since(t0);
}

void RiserDem::gather_particles() {
  auto& m = *impl_;
  const std::size_t n = static_cast<std::size_t>(sys_->size());
  m.transfer.set_positions(sys_->x().data(), sys_->y().data(), sys_->z().data(), n);
  // solids fraction seen by each particle (own volume removed below) and the gas velocity: the
  // gas step's filtered fields (gather()) interpolated at the current positions, T G f
  m.transfer.interpolate(m.gphi, m.phi);
  m.transfer.self_weight(m.selfw);
  m.transfer.interpolate(m.gu[0], m.a);
  m.transfer.interpolate(m.gu[1], m.b);
  m.transfer.interpolate(m.gu[2], m.c);
  const double d = spec_.diameter_m, mu = spec_.gas.viscosity, rho = spec_.gas.density;
  for (std::size_t i = 0; i < n; ++i) {
    double phi = spec_.drag_fraction == DragFraction::Mean ? spec_.solids_fraction
                                                           : std::max(0.0, m.phi[i] - m.vp * m.selfw[i]);
    phi = std::min(phi, 0.6);
    double ux = m.a[i], uy = m.b[i], uz = m.c[i];
    if (m.self) {
      const double sx = ux - sys_->vx()[i], sy = uy - sys_->vy()[i], sz = uz - sys_->vz()[i];
      const auto M = m.self->at(std::sqrt(sx * sx + sy * sy + sz * sz));
      // the gas got -F_p: its own disturbance at the particle is -M F_p
      ux += M[0] * m.fpx[i];
      uy += M[1] * m.fpy[i];
      uz += M[2] * m.fpz[i];
    }
    m.ux[i] = ux, m.uy[i] = uy, m.uz[i] = uz;
    const double sx = ux - sys_->vx()[i], sy = uy - sys_->vy()[i], sz = uz - sys_->vz()[i];
    const double slip = std::sqrt(sx * sx + sy * sy + sz * sz);
    const double re = kinetic::bso_reynolds(rho, mu, phi, slip, d);
    const double F = kinetic::bso_drag(phi, re).F;  // App. A (the continuum's code)
    m.beta[i] = kinetic::bso_particle_drag_coefficient(mu, phi, d, F);
  }
}

void RiserDem::set_step_observer(StepObserver f, std::int64_t every) {
  require_in_range("step observer interval", static_cast<double>(every), Range::at_least(1.0), "steps");
  observer_ = std::move(f);
  observe_every_ = every;
}

void RiserDem::advance() {
  auto& m = *impl_;
  const std::size_t n = static_cast<std::size_t>(sys_->size());
  const double dt = sys_->dt();
  const int intervals = spec_.intervals_per_gas_step;
  gather();
  // One gas step of M coupling intervals of K DEM steps each: M K dt <= fraction * the gas stable
  // step and, if asked, M K dt <= the drag Courant number / lambda_max of the coefficients just
  // gathered (at the gas step's start; the drag reaction enters the gas over the whole gas step)
  double dt_gas = spec_.gas_step_fraction * gas_.stable_dt();
  if (spec_.gas_drag_courant > 0.0) {
    const auto t0 = Clock::now();  // one more deposit: part of the coupling transfer's cost
    const double lam = drag_rate_max();
    if (lam > 0.0) dt_gas = std::min(dt_gas, spec_.gas_drag_courant / lam);
    coupling_s_ += seconds_since(t0);
  }
  const int k = std::max(1, static_cast<int>(std::floor(dt_gas / (intervals * dt))));
  const double dt_c = k * dt;                // one coupling interval
  const double dt_g = intervals * dt_c;      // the gas step
  const double scale = m.dt_prev > 0.0 ? m.dt_prev / dt_g : 0.0;
  const auto& G = spec_.gas.mean_pressure_gradient;
  const double g = spec_.gravity_m_s2;
  for (std::size_t i = 0; i < n; ++i) {
    const double mass = sys_->masses()[i];
    m.cx[i] = -m.vp * (G[0] + scale * m.a[i]);
    m.cy[i] = -mass * g - m.vp * (G[1] + scale * m.b[i]);
    m.cz[i] = -m.vp * (G[2] + scale * m.c[i]);
  }
  for (auto& f : m.src) std::fill(f.begin(), f.end(), 0.0);
  for (auto* f : {&m.fnx, &m.fny, &m.fnz}) std::fill(f->begin(), f->end(), 0.0);
  for (int q = 0; q < intervals; ++q) {
    if (q > 0) {  // a new interval within the gas step: u_i, phi_i, beta_i at the particles' new positions
      const auto t0 = Clock::now();
      gather_particles();
      coupling_s_ += seconds_since(t0);
    }
    std::fill(m.jx.begin(), m.jx.end(), 0.0);
    std::fill(m.jy.begin(), m.jy.end(), 0.0);
    std::fill(m.jz.begin(), m.jz.end(), 0.0);
    if (spec_.frozen) {
      // particles held: the drag at v = 0 for the whole interval
      for (std::size_t i = 0; i < n; ++i) {
        m.jx[i] = m.beta[i] * m.ux[i] * dt_c;
        m.jy[i] = m.beta[i] * m.uy[i] * dt_c;
        m.jz[i] = m.beta[i] * m.uz[i] * dt_c;
      }
    } else {
      // Kick s (s = 0..k-1) applies the drag of the evaluation before it: refresh_forces() for
      // s = 0, the force evaluation of step s - 1 after. Those k drags are the interval's impulse;
      // the evaluation at the end of step k - 1 belongs to the next interval.
      m.accumulate = true;
      sys_->refresh_forces();  // the first kick of the interval uses this interval's coupling
      for (int s = 0; s < k; ++s) {
        if (s == k - 1) m.accumulate = false;
        sys_->step();
        if (observer_ && sys_->steps() % observe_every_ == 0) observer_(*sys_);
      }
      m.accumulate = false;
    }
    deposit_drag(dt_g);
  }
  m.k_last = intervals * k;
  finish(dt_g);
}

void RiserDem::deposit_drag(double dt_g) {
  auto& m = *impl_;
  const auto t0 = Clock::now();
  const std::size_t n = static_cast<std::size_t>(sys_->size());
  // The interval's drag impulse as the gas step's mean force: F_p = sum over the intervals of
  // j / dt_g (summed into fn, zeroed with the source in advance()), and its reaction -F_p
  // deposited (added to the gas step's source) with the stencils the interval gathered with.
  const double inv = 1.0 / dt_g;
  m.a.resize(n), m.b.resize(n), m.c.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double fx = m.jx[i] * inv, fy = m.jy[i] * inv, fz = m.jz[i] * inv;
    m.fnx[i] += fx, m.fny[i] += fy, m.fnz[i] += fz;
    m.a[i] = -fx, m.b[i] = -fy, m.c[i] = -fz;
  }
  m.transfer.deposit_face(m.a, 0, m.src[0]);
  m.transfer.deposit_face(m.b, 1, m.src[1]);
  m.transfer.deposit_face(m.c, 2, m.src[2]);
  coupling_s_ += seconds_since(t0);
}

void RiserDem::finish(double dt_g) {
  auto& m = *impl_;
  const auto t0 = Clock::now();
  const std::size_t n = static_cast<std::size_t>(sys_->size());
  // the gas step's mean drag: the disturbance the gas is about to receive (the next gather's
  // self-correction, riser_dem.h)
  std::swap(m.fpx, m.fnx), std::swap(m.fpy, m.fny), std::swap(m.fpz, m.fnz);
  // new solids fraction and the rate that takes the gas there in this step
  const double inv = 1.0 / dt_g;
  m.transfer.set_positions(sys_->x().data(), sys_->y().data(), sys_->z().data(), n);
  m.transfer.deposit(std::vector<double>(n, m.vp), m.field);
  const auto& eps = gas_.eps();
  double mean = 0.0;
  for (std::size_t c = 0; c < m.field.size(); ++c) {
    m.field[c] = ((1.0 - m.field[c]) - eps[c]) * inv;
    mean += m.field[c];
  }
  mean /= static_cast<double>(m.field.size());
  for (auto& v : m.field) v -= mean;  // round-off only: both fields hold the same gas volume
  gas_.set_eps_rate(m.field);
  gas_.set_momentum_source(m.src);
  coupling_s_ += seconds_since(t0);
  const auto t1 = Clock::now();
  const auto st = gas_.step(dt_g);
  gas_s_ += seconds_since(t1);
  cg_total_ += st.pressure_iterations;
  cg_max_ = std::max(cg_max_, st.pressure_iterations);
  m.dt_prev = dt_g;
  m.dt_last = dt_g;
}

std::array<double, 2> RiserDem::mean_drag_y() const {
  const auto& m = *impl_;
  const std::size_t n = m.fpy.size();
  double f = 0.0;
  for (double v : m.fpy) f += v;
  f /= static_cast<double>(n);
  const double slip = mean_gas_velocity()[1] - (spec_.frozen ? 0.0 : sys_->momentum()[1] / (n * sys_->masses()[0]));
  const double phi = spec_.solids_fraction;
  const double re = kinetic::bso_reynolds(spec_.gas.density, spec_.gas.viscosity, phi, std::abs(slip), spec_.diameter_m);
  const double F = kinetic::bso_drag(phi, re).F;
  return {f, kinetic::bso_particle_drag_coefficient(spec_.gas.viscosity, phi, spec_.diameter_m, F) * slip};
}

RiserSample RiserDem::sample() const {
  const auto& m = *impl_;
  RiserSample s;
  s.t_s = time();
  const int S = spec_.sizes;
  const std::size_t n = static_cast<std::size_t>(sys_->size());
  s.phi.assign(static_cast<std::size_t>(S), 0.0);
  s.flux.assign(static_cast<std::size_t>(S), 0.0);
  s.theta.assign(static_cast<std::size_t>(S), 0.0);
  s.slip.assign(static_cast<std::size_t>(S), 0.0);
  s.u.assign(static_cast<std::size_t>(S), 0.0);
  const auto ug = mean_gas_velocity();
  s.u_gas = ug[1];
  const double shift = spec_.target_gas_velocity_m_s - ug[1];
  // agglomerates
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bonds;
  for (const auto& [i, j] : sys_->bonded_pairs()) bonds.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
  const auto agg = dem::find_agglomerates(n, bonds);
  std::vector<std::array<double, 3>> vsum(static_cast<std::size_t>(S), {0.0, 0.0, 0.0});
  std::vector<double> v2(static_cast<std::size_t>(S), 0.0), count(static_cast<std::size_t>(S), 0.0);
  std::vector<std::array<double, 3>> vcom(agg.count());
  std::size_t above = 0;
  double v_above = 0.0;  // sum over the particles in agglomerates above S of their agglomerate's v_y
  for (std::size_t c = 0; c < agg.count(); ++c) {
    std::array<double, 3> v{0.0, 0.0, 0.0};
    for (auto p : agg.members[c]) {
      v[0] += sys_->vx()[p], v[1] += sys_->vy()[p], v[2] += sys_->vz()[p];
    }
    const double k = static_cast<double>(agg.members[c].size());
    for (auto& x : v) x /= k;  // equal masses: the centre-of-mass velocity
    vcom[c] = v;
    const std::size_t sz = agg.members[c].size();
    if (sz > static_cast<std::size_t>(S)) {
      above += sz;
      v_above += k * v[1];
      continue;
    }
    auto& q = vsum[sz - 1];
    for (int a = 0; a < 3; ++a) q[static_cast<std::size_t>(a)] += v[static_cast<std::size_t>(a)];
    count[sz - 1] += 1.0;
  }
  for (std::size_t c = 0; c < agg.count(); ++c) {
    const std::size_t sz = agg.members[c].size();
    if (sz > static_cast<std::size_t>(S)) continue;
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double dv = vcom[c][static_cast<std::size_t>(a)] - vsum[sz - 1][static_cast<std::size_t>(a)] / count[sz - 1];
      d2 += dv * dv;
    }
    v2[sz - 1] += d2;
  }
  for (int i = 0; i < S; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    s.phi[k] = count[k] * (i + 1) / static_cast<double>(n);
    if (count[k] > 0) {
      s.u[k] = vsum[k][1] / count[k] + shift;
      s.theta[k] = v2[k] / (3.0 * count[k]);
      s.slip[k] = ug[1] - vsum[k][1] / count[k];
    }
    s.flux[k] = spec_.density_kg_m3 * spec_.solids_fraction * s.phi[k] * s.u[k];
    s.flux_total += s.flux[k];
  }
  s.phi_above = static_cast<double>(above) / static_cast<double>(n);
  // particle temperatures by axis about the particles' mean velocity
  std::array<double, 3> mean{0.0, 0.0, 0.0}, sq{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const double v[3] = {sys_->vx()[i], sys_->vy()[i], sys_->vz()[i]};
    for (int a = 0; a < 3; ++a) mean[static_cast<std::size_t>(a)] += v[a], sq[static_cast<std::size_t>(a)] += v[a] * v[a];
  }
  for (int a = 0; a < 3; ++a) {
    const double mu = mean[static_cast<std::size_t>(a)] / n;
    s.theta_axes[static_cast<std::size_t>(a)] = std::max(0.0, sq[static_cast<std::size_t>(a)] / n - mu * mu);
  }
  // The same particles counted once more: those above S, and all of them straight from the
  // particle velocities (sum_i J_i + J_above = J_all is a bookkeeping check of figure4).
  const double nn = static_cast<double>(n);
  s.flux_above = spec_.density_kg_m3 * spec_.solids_fraction * (v_above / nn + s.phi_above * shift);
  s.flux_all = spec_.density_kg_m3 * spec_.solids_fraction * (mean[1] / nn + shift);
  // box temperature with N - 1 degrees of freedom per axis (the bin-local one below uses n_b - 1)
  s.theta_global = n > 1 ? (s.theta_axes[0] + s.theta_axes[1] + s.theta_axes[2]) / 3.0 * nn / (nn - 1.0) : 0.0;
  // structure: counts and velocities on bins of 4 x 4 x 4 gas cells (at least one per axis)
  {
    std::array<int, 3> nb{};
    for (int a = 0; a < 3; ++a) nb[static_cast<std::size_t>(a)] = std::max(1, spec_.grid.cells[static_cast<std::size_t>(a)] / 4);
    const std::size_t B = static_cast<std::size_t>(nb[0]) * nb[1] * nb[2];
    std::vector<double> cnt(B, 0.0);
    std::vector<std::array<double, 3>> vs(B, {0.0, 0.0, 0.0});
    std::vector<double> v2(B, 0.0);
    std::vector<double> slab(static_cast<std::size_t>(nb[1]), 0.0);
    auto bin_of = [&](double x, int a) {
      const double L = spec_.box_m[static_cast<std::size_t>(a)];
      int b = static_cast<int>(std::floor(x / L * nb[static_cast<std::size_t>(a)]));
      return std::clamp(b, 0, nb[static_cast<std::size_t>(a)] - 1);
    };
    for (std::size_t i = 0; i < n; ++i) {
      const int bx = bin_of(sys_->x()[i], 0), by = bin_of(sys_->y()[i], 1), bz = bin_of(sys_->z()[i], 2);
      const std::size_t b = static_cast<std::size_t>(bx + nb[0] * (by + nb[1] * bz));
      const double v[3] = {sys_->vx()[i], sys_->vy()[i], sys_->vz()[i]};
      cnt[b] += 1.0;
      slab[static_cast<std::size_t>(by)] += 1.0;
      for (int a = 0; a < 3; ++a) vs[b][static_cast<std::size_t>(a)] += v[a];
      v2[b] += v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    }
    const double per_bin = nn / static_cast<double>(B);
    double var = 0.0, within = 0.0, dof = 0.0;
    for (std::size_t b = 0; b < B; ++b) {
      var += (cnt[b] - per_bin) * (cnt[b] - per_bin);
      if (cnt[b] >= 2.0) {
        double m2 = 0.0;
        for (int a = 0; a < 3; ++a) m2 += vs[b][static_cast<std::size_t>(a)] * vs[b][static_cast<std::size_t>(a)];
        within += v2[b] - m2 / cnt[b];
        dof += cnt[b] - 1.0;
      }
    }
    s.dispersion_index = per_bin > 0.0 ? var / static_cast<double>(B) / per_bin : 0.0;
    s.theta_local = dof > 0.0 ? within / (3.0 * dof) : 0.0;
    const double ms = nn / nb[1];
    double dev = 0.0;
    for (double c : slab) dev += (c / ms - 1.0) * (c / ms - 1.0);
    s.axial_rms_over_poisson = ms > 0.0 && nb[1] > 1 ? std::sqrt(dev / nb[1]) / std::sqrt(1.0 / ms) : 0.0;
  }
  // momentum balance: gas + solids + the pressure impulse the particles are still owed
  const auto pg = gas_.total_momentum();
  const auto ps = sys_->momentum();
  double owed = 0.0;
  if (m.dt_prev > 0.0) {
    const auto& gp = gas_.pressure_gradient(1);
    const auto& eps = gas_.eps();
    const auto& grid = gas_.grid();
    for (std::size_t c = 0; c < grid.size(); ++c)
      owed += gp[c] * 0.5 * ((1.0 - eps[c]) + (1.0 - eps[grid.minus(c, 1)]));
    owed *= -m.dt_prev * grid.cell_volume();
  }
  s.momentum_total_y = pg[1] + ps[1] + owed;
  const double scale = std::abs(pg[1]) + std::abs(ps[1]);
  s.momentum_balance = scale > 0.0 ? std::abs(s.momentum_total_y) / scale : 0.0;
  const double vol = spec_.box_m[0] * spec_.box_m[1] * spec_.box_m[2];
  const double mg0 = spec_.gas.density * vol * (1.0 - spec_.solids_fraction);
  s.gas_mass_error = std::abs(gas_.total_mass() - mg0) / mg0;
  s.kinetic_energy_solids = sys_->kinetic_energy();
  {
    double e = 0.0;
    const auto& grid = gas_.grid();
    for (int a = 0; a < 3; ++a) {
      const auto& u = gas_.velocity(a);
      const auto& ef = gas_.eps_face(a);
      for (std::size_t c = 0; c < grid.size(); ++c) e += 0.5 * spec_.gas.density * ef[c] * u[c] * u[c];
    }
    s.kinetic_energy_gas = e * grid.cell_volume();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double sx = m.ux[i] - sys_->vx()[i], sy = m.uy[i] - sys_->vy()[i], sz = m.uz[i] - sys_->vz()[i];
    s.drag_power += m.beta[i] * (sx * sx + sy * sy + sz * sz);
  }
  s.dem_steps_per_gas_step = m.k_last;
  // the gas step and its limits
  const auto lim = gas_.stable_steps();
  s.gas_dt_advective_s = lim.advective, s.gas_dt_viscous_s = lim.viscous, s.gas_dt_central_s = lim.central_advection;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.gas_dt_s = m.k_last > 0 ? m.dt_last : nan;
  // the drag coefficients of the last interval deposited with the stencils of its end (finish())
  s.gas_drag_rate_max_1_s = m.k_last > 0 ? drag_rate_max() : nan;
  return s;
}

// The drag source of Eq. (31), -B (u_g - v) per volume with the App. A coefficients beta_i deposited
// as B [kg/(m^3 s)], relaxes the gas velocity at lambda = B / (rho_g eps_g) [1/s]. [Kellogg2023,
// Eq. (31), App. A]
double RiserDem::drag_rate_max() const {
  const auto& m = *impl_;
  const std::size_t n = static_cast<std::size_t>(sys_->size());
  if (m.beta.size() != n || m.transfer.particles() != n) return std::numeric_limits<double>::quiet_NaN();
  auto& b = m.rate;  // kept between calls: with the drag cap this runs every gas step
  m.transfer.deposit(m.beta, b);  // [kg/(m^3 s)]
  const auto& eps = gas_.eps();
  double lam = 0.0;
  for (std::size_t c = 0; c < b.size(); ++c) lam = std::max(lam, b[c] / (spec_.gas.density * eps[c]));
  return lam;
}

Json RiserDem::state() const {
  const auto& m = *impl_;
  Json j;
  j["dem"] = dem::dem_state_to_json(sys_->state());
  j["gas"] = gas_.state();
  j["fpx"] = m.fpx, j["fpy"] = m.fpy, j["fpz"] = m.fpz;
  j["dt_prev"] = m.dt_prev;
  j["dt_last"] = m.dt_last;
  j["k_last"] = m.k_last;
  j["pressure_iterations"] = cg_total_;
  j["pressure_iterations_max"] = cg_max_;
  return j;
}

void RiserDem::restore(const JsonIn& j) {
  auto& m = *impl_;
  gas_.restore(j.at("gas"));
  m.fpx = j.at("fpx").get<std::vector<double>>();
  m.fpy = j.at("fpy").get<std::vector<double>>();
  m.fpz = j.at("fpz").get<std::vector<double>>();
  const std::size_t n = static_cast<std::size_t>(sys_->size());
  require(m.fpx.size() == n && m.fpy.size() == n && m.fpz.size() == n, "riser checkpoint", "fpx/fpy/fpz",
          "must hold one value per particle");
  m.dt_prev = j.at("dt_prev").get<double>();
  m.dt_last = j.at("dt_last").get<double>();
  m.k_last = j.at("k_last").get<int>();
  cg_total_ = j.at("pressure_iterations").get<std::int64_t>();
  cg_max_ = j.at("pressure_iterations_max").get<int>();
  sys_->set_state(dem::dem_state_from_json(j.at("dem")));
}

}  // namespace cohbench::coupling
