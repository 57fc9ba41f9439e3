// cohbench gas — variable-eps_g projection solver (see gas_solver.h).
#include "gas/gas_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::gas {

namespace {
constexpr const char* kStateFormat = "cohbench-gas-state-1";
constexpr double kNormalStressFactor = 4.0 / 3.0;  // tau_aa = eps mu (2 - 2/3) d u_a/d x_a for a 1-D mode
constexpr double kStokesBulk = 2.0 / 3.0;          // Stokes' hypothesis: zero bulk viscosity

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

void require_size(const std::vector<double>& v, std::size_t n, const std::string& name) {
  if (v.size() != n)
    throw InvalidParameter(name + ": " + std::to_string(v.size()) + " values, must be " + std::to_string(n) +
                           " (one per cell of the grid)");
}
}  // namespace

const char* to_string(TimeScheme s) {
  switch (s) {
    case TimeScheme::Euler: return "euler";
    case TimeScheme::Heun: return "heun";
    case TimeScheme::HeunIncremental: return "heun_incremental";
    default: throw InvalidParameter("gas::TimeScheme: unknown value");
  }
}

TimeScheme time_scheme_from_string(const std::string& s) {
  if (s == "euler") return TimeScheme::Euler;
  if (s == "heun") return TimeScheme::Heun;
  if (s == "heun_incremental") return TimeScheme::HeunIncremental;
  throw InvalidParameter("gas time scheme = \"" + s + "\": must be one of euler, heun, heun_incremental");
}

void validate(const GasParams& p) {
  require_in_range("GasParams.density", p.density, Range::positive(), "kg/m^3");
  require_in_range("GasParams.viscosity", p.viscosity, Range::positive(), "Pa s");
  for (int a = 0; a < 3; ++a) {
    const auto s = static_cast<std::size_t>(a);
    require_in_range(std::string("GasParams.gravity.") + axis_name(a), p.gravity[s], Range{}, "m/s^2");
    require_in_range(std::string("GasParams.mean_pressure_gradient.") + axis_name(a), p.mean_pressure_gradient[s],
                     Range{}, "Pa/m");
  }
  require_in_range("GasParams.cfl", p.cfl, Range::open_closed(0.0, 1.0), "");
  require_in_range("GasParams.viscous_safety", p.viscous_safety, Range::open_closed(0.0, 1.0), "");
  require_in_range("GasParams.pressure_tolerance", p.pressure_tolerance, Range::open_closed(0.0, 1e-2), "");
  require_in_range("GasParams.pressure_max_iterations", p.pressure_max_iterations, Range::at_least(1), "");
}

namespace {
const GasParams& validated(const GasParams& p) {
  validate(p);
  return p;
}
}  // namespace

GasSolver::GasSolver(const GridSpec& grid, const GasParams& params)
    : grid_(grid),
      params_(validated(params)),
      poisson_(std::make_unique<PressurePoisson>(grid_, params_.preconditioner, params_.pressure_tolerance,
                                                 params_.pressure_max_iterations)) {
  const std::size_t n = grid_.size();
  eps_.assign(n, 1.0);
  rate_.assign(n, 0.0);
  p_.assign(n, 0.0);
  phi1_.assign(n, 0.0);
  phi2_.assign(n, 0.0);
  for (auto* f : {&u_, &eps_f_, &src_, &gp_, &r0_, &r1_, &m0_, &u1_, &src_work_, &eps_f_new_})
    for (auto& a : *f) a.assign(n, 0.0);
  face_fractions(eps_, eps_f_);
  eps_new_.assign(n, 1.0);
  div_.assign(n, 0.0);
  work_.assign(n, 0.0);
}

void GasSolver::face_fractions(const std::vector<double>& eps, FaceField& eps_f) const {
  using Off = std::array<std::ptrdiff_t, 3>;
  const double* const e = eps.data();
  double* const fx = eps_f[0].data();
  double* const fy = eps_f[1].data();
  double* const fz = eps_f[2].data();
  grid_.for_each_cell([&](std::size_t c, const Off&, const Off& down) {
    const auto i = static_cast<std::ptrdiff_t>(c);
    fx[c] = 0.5 * (e[c] + e[i + down[0]]);
    fy[c] = 0.5 * (e[c] + e[i + down[1]]);
    fz[c] = 0.5 * (e[c] + e[i + down[2]]);
  });
}

void GasSolver::set_eps(const std::vector<double>& eps, EpsUpdate keep) {
  require_size(eps, grid_.size(), "GasSolver::set_eps eps");
  for (std::size_t c = 0; c < eps.size(); ++c)
    if (!(eps[c] > 0.0 && eps[c] <= 1.0))
      require_in_range("GasSolver::set_eps eps[" + std::to_string(c) + "]", eps[c], Range::open_closed(0.0, 1.0), "");
  FaceField old = eps_f_;
  eps_ = eps;
  face_fractions(eps_, eps_f_);
  if (keep == EpsUpdate::KeepMomentum)
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t c = 0; c < grid_.size(); ++c) u_[a][c] *= old[a][c] / eps_f_[a][c];
}

void GasSolver::set_eps_rate(const std::vector<double>& r) {
  require_size(r, grid_.size(), "GasSolver::set_eps_rate deps_dt");
  double sum = 0, abs_sum = 0;
  for (std::size_t c = 0; c < r.size(); ++c) {
    // the message (and its name) is built only for a bad value: this runs once per coupling interval
    if (!std::isfinite(r[c]))
      require_in_range("GasSolver::set_eps_rate deps_dt[" + std::to_string(c) + "]", r[c], Range{}, "1/s");
    sum += r[c];
    abs_sum += std::abs(r[c]);
  }
  if (std::abs(sum) > kRateMeanTol * abs_sum)
    throw InvalidParameter("GasSolver::set_eps_rate: sum of deps_dt = " + format_number(sum) + " 1/s (sum |deps_dt| = " +
                           format_number(abs_sum) + "): must vanish to within " + format_number(kRateMeanTol) +
                           " of sum |deps_dt|, as a periodic box keeps its gas volume");
  rate_ = r;
}

void GasSolver::set_momentum_source(const FaceField& s) {
  for (int a = 0; a < 3; ++a) require_size(s[static_cast<std::size_t>(a)], grid_.size(), std::string("GasSolver::set_momentum_source S_") + axis_name(a));
  src_ = s;
}

std::vector<double>& GasSolver::momentum_source(int axis) {
  require_in_range("GasSolver::momentum_source axis", axis, Range::closed(0, 2), "");
  return src_[static_cast<std::size_t>(axis)];
}

void GasSolver::zero_momentum_source() {
  for (auto& a : src_) std::fill(a.begin(), a.end(), 0.0);
}

void GasSolver::set_velocity(const FaceField& u) {
  for (int a = 0; a < 3; ++a) {
    const auto& ua = u[static_cast<std::size_t>(a)];
    require_size(ua, grid_.size(), std::string("GasSolver::set_velocity u_") + axis_name(a));
    for (std::size_t c = 0; c < ua.size(); ++c)
      if (!std::isfinite(ua[c]))
        require_in_range(std::string("GasSolver::set_velocity u_") + axis_name(a) + "[" + std::to_string(c) + "]",
                         ua[c], Range{}, "m/s");
  }
  u_ = u;
}

void GasSolver::set_mean_pressure_gradient(const Vec3& g) {
  GasParams p = params_;
  p.mean_pressure_gradient = g;
  validate(p);
  params_ = p;
}

double StableSteps::min() const { return std::min({advective, viscous, central_advection}); }

StableSteps GasSolver::stable_steps() const {
  const double nu = params_.viscosity / params_.density;
  double emin = 1, emax = 0;
  for (double e : eps_) {
    emin = std::min(emin, e);
    emax = std::max(emax, e);
  }
  double adv = 0, u2 = 0, ih2 = 0;
  for (int a = 0; a < 3; ++a) {
    double umax = 0;
    for (double v : u_[static_cast<std::size_t>(a)]) umax = std::max(umax, std::abs(v));
    adv += umax / grid_.h(a);
    u2 += umax * umax;
    ih2 += 1 / (grid_.h(a) * grid_.h(a));
  }
  const double r_eps = emax / emin;
  const double inf = std::numeric_limits<double>::infinity();
  const double dt_adv = adv > 0 ? params_.cfl / adv : inf;
  const double dt_visc = params_.viscous_safety / (2 * kNormalStressFactor * nu * r_eps * ih2);
  // Central advection with explicit time stepping: Euler needs |1 + z| <= 1 for the resolved modes,
  // z = -nu k^2 dt + i u k dt, i.e. dt <= 2 nu/|u|^2; Heun's |1 + z + z^2/2| <= 1 needs only
  // (u k dt)^4/4 <= 2 nu k^2 dt, bounded over k <= pi/h by dt^3 <= 8 nu/(|u|^4 sum_a 1/h_a^2).
  double dt_cd = inf;
  if (u2 > 0)
    dt_cd = params_.scheme == TimeScheme::Euler ? params_.viscous_safety * 2 * nu / u2
                                                : params_.viscous_safety * std::cbrt(8 * nu / (u2 * u2 * ih2));
  return {dt_adv, dt_visc, dt_cd};
}

Vec3 GasSolver::momentum_rhs(const FaceField& u, const std::vector<double>& eps, const FaceField& eps_f, double t,
                             FaceField& r) {
  const std::size_t n = grid_.size();
  const double rho = params_.density, mu = params_.viscosity;
  const double h[3] = {grid_.h(0), grid_.h(1), grid_.h(2)};
  using Off = std::array<std::ptrdiff_t, 3>;
  // The kernels read and write through raw pointers hoisted out of the loops, so that the
  // compiler sees loop-invariant bases and vectorises the x-line interiors of for_each_cell.
  const double* const ux = u[0].data();
  const double* const uy = u[1].data();
  const double* const uz = u[2].data();
  const double* const up3[3] = {ux, uy, uz};
  const double* const ep = eps.data();
  double* const div = div_.data();
  double* const w = work_.data();
  // div u per cell (for the (2/3) div u I part of tau)
  grid_.for_each_cell([&](std::size_t c, const Off& up, const Off&) {
    const auto i = static_cast<std::ptrdiff_t>(c);
    double d = 0;
    d += (ux[i + up[0]] - ux[i]) / h[0];
    d += (uy[i + up[1]] - uy[i]) / h[1];
    d += (uz[i + up[2]] - uz[i]) / h[2];
    div[c] = d;
  });
  const FaceField* src = &src_;
  if (source_fn_) {
    source_fn_(t, src_work_);
    src = &src_work_;
  }
  Vec3 ext{};
  const double vol = grid_.cell_volume();
  for (int a = 0; a < 3; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    const double* const ua = up3[a];
    const double* const ea = eps_f[sa].data();
    const double* const sra = (*src)[sa].data();
    double* const ra = r[sa].data();
    const double body = rho * params_.gravity[sa] - params_.mean_pressure_gradient[sa];
    for (std::size_t c = 0; c < n; ++c) ra[c] = ea[c] * body + sra[c];
    double e = 0;
    for (std::size_t c = 0; c < n; ++c) e += ra[c];
    ext[sa] = e * vol;
    const double ha = h[a];
    for (int b = 0; b < 3; ++b) {
      const auto sb = static_cast<std::size_t>(b);
      const double* const ub = up3[b];
      const double* const mb_eps = eps_f[sb].data();
      const double hb = h[b];
      // F[c]: flux of a-momentum through the upper b-side of the control volume of a-face c,
      // advective (rho eps u_b u_a) minus viscous (tau_ab). [Morinishi1998]
      if (a == b) {  // at the centre of cell c
        grid_.for_each_cell([&](std::size_t c, const Off& up, const Off&) {
          const std::size_t cp = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + up[sa]);
          const double m = 0.5 * (ea[c] * ua[c] + ea[cp] * ua[cp]);
          const double adv = rho * m * 0.5 * (ua[c] + ua[cp]);
          const double tau = ep[c] * mu * (2 * (ua[cp] - ua[c]) / ha - kStokesBulk * div[c]);
          w[c] = adv - tau;
        });
      } else {  // at the edge between a-faces c and c + e_b
        grid_.for_each_cell([&](std::size_t c, const Off& up, const Off& down) {
          const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(c);
          const std::size_t cb = static_cast<std::size_t>(i + up[sb]), cba = static_cast<std::size_t>(i + up[sb] + down[sa]),
                            ca = static_cast<std::size_t>(i + down[sa]);
          const double m = 0.5 * (mb_eps[cb] * ub[cb] + mb_eps[cba] * ub[cba]);
          const double adv = rho * m * 0.5 * (ua[c] + ua[cb]);
          const double e_edge = 0.25 * (ep[c] + ep[ca] + ep[cb] + ep[cba]);
          const double tau = e_edge * mu * ((ua[cb] - ua[c]) / hb + (ub[cb] - ub[cba]) / ha);
          w[c] = adv - tau;
        });
      }
      const double ih = 1 / hb;
      grid_.for_each_cell([&](std::size_t c, const Off&, const Off& down) {
        ra[c] -= (w[c] - w[static_cast<std::ptrdiff_t>(c) + down[sb]]) * ih;  // [Kellogg2023, Eq. (31)]
      });
    }
  }
  return ext;
}

PoissonStats GasSolver::project(FaceField& u, double dt, std::vector<double>& phi) {
  using Off = std::array<std::ptrdiff_t, 3>;
  const double rho = params_.density;
  const double h[3] = {grid_.h(0), grid_.h(1), grid_.h(2)};
  const double* const ex = eps_f_new_[0].data();
  const double* const ey = eps_f_new_[1].data();
  const double* const ez = eps_f_new_[2].data();
  double* const ux = u[0].data();
  double* const uy = u[1].data();
  double* const uz = u[2].data();
  const double* const rate = rate_.data();
  double* const b = work_.data();
  // b = (rho/dt) (div(eps_f u*) + r): the discrete Eq. (30) after the correction. [Kellogg2023, Eq. (30)]
  grid_.for_each_cell([&](std::size_t c, const Off& up, const Off&) {
    const auto i = static_cast<std::ptrdiff_t>(c);
    double d = 0;
    d += (ex[i + up[0]] * ux[i + up[0]] - ex[c] * ux[c]) / h[0];
    d += (ey[i + up[1]] * uy[i + up[1]] - ey[c] * uy[c]) / h[1];
    d += (ez[i + up[2]] * uz[i + up[2]] - ez[c] * uz[c]) / h[2];
    b[c] = rho / dt * (d + rate[c]);
  });
  const PoissonStats st = poisson_->solve(work_, phi);
  const double* const f = phi.data();
  const double kx = dt / (rho * h[0]), ky = dt / (rho * h[1]), kz = dt / (rho * h[2]);
  grid_.for_each_cell([&](std::size_t c, const Off&, const Off& down) {
    const auto i = static_cast<std::ptrdiff_t>(c);
    ux[c] -= kx * (f[c] - f[i + down[0]]);
    uy[c] -= ky * (f[c] - f[i + down[1]]);
    uz[c] -= kz * (f[c] - f[i + down[2]]);
  });
  return st;
}

void GasSolver::update_pressure_gradient() {
  using Off = std::array<std::ptrdiff_t, 3>;
  const double h[3] = {grid_.h(0), grid_.h(1), grid_.h(2)};
  const double* const p = p_.data();
  double* const gx = gp_[0].data();
  double* const gy = gp_[1].data();
  double* const gz = gp_[2].data();
  grid_.for_each_cell([&](std::size_t c, const Off&, const Off& down) {
    const auto i = static_cast<std::ptrdiff_t>(c);
    gx[c] = (p[c] - p[i + down[0]]) / h[0];
    gy[c] = (p[c] - p[i + down[1]]) / h[1];
    gz[c] = (p[c] - p[i + down[2]]) / h[2];
  });
}

StepStats GasSolver::step(double dt) {
  require_in_range("GasSolver::step dt", dt, Range::positive(), "s");
  const std::size_t n = grid_.size();
  const double rho = params_.density;
  const double vol = grid_.cell_volume();
  StepStats st;
  st.dt = dt;
  // eps^{n+1} = eps^n + dt r (the caller's rate, linear within the step)
  for (std::size_t c = 0; c < n; ++c) {
    eps_new_[c] = eps_[c] + dt * rate_[c];
    if (!(eps_new_[c] > 0 && eps_new_[c] <= 1))
      throw InvalidParameter("GasSolver::step: eps_g + dt * deps_dt in cell " + std::to_string(c) + " = " +
                             format_number(eps_new_[c]) + " (dt = " + format_number(dt) + " s): must be in (0, 1]");
  }
  face_fractions(eps_new_, eps_f_new_);
  poisson_->update(eps_f_new_);
  auto record = [&](const PoissonStats& ps) {
    st.pressure_iterations += ps.iterations;
    st.pressure_residual = std::max(st.pressure_residual, ps.relative_residual);
    st.removed_mean = std::max(st.removed_mean, std::abs(ps.removed_mean));
  };
  // Stage 1: rho eps_f^{n+1} u* = rho eps_f^n u^n + dt R(u^n, t^n); project.
  const Vec3 ext0 = momentum_rhs(u_, eps_, eps_f_, time_s_, r0_);
  // HeunIncremental: stage 1 without a pressure solve, the previous step's pressure gradient
  // standing in for the projection, u1 = u* - (dt/rho) grad p'^n, in the same pass. [LeMoin1991]
  const bool incremental = params_.scheme == TimeScheme::HeunIncremental;
  const double k = dt / rho;
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t c = 0; c < n; ++c) {
      m0_[a][c] = rho * eps_f_[a][c] * u_[a][c];
      const double ustar = (m0_[a][c] + dt * r0_[a][c]) / (rho * eps_f_new_[a][c]);
      u1_[a][c] = incremental ? ustar - k * gp_[a][c] : ustar;
    }
  if (!incremental) record(project(u1_, dt, phi1_));
  Vec3 ext = ext0;
  if (params_.scheme == TimeScheme::Euler) {
    p_ = phi1_;
    u_ = u1_;
  } else {
    // Stage 2 (Heun / SSP-RK2): rho eps_f^{n+1} u** = (m^n + rho eps_f^{n+1} u1 + dt R(u1, t^{n+1}))/2. [ShuOsher1988]
    const Vec3 ext1 = momentum_rhs(u1_, eps_new_, eps_f_new_, time_s_ + dt, r1_);
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t c = 0; c < n; ++c)
        u_[a][c] = 0.5 * (m0_[a][c] + rho * eps_f_new_[a][c] * u1_[a][c] + dt * r1_[a][c]) / (rho * eps_f_new_[a][c]);
      ext[a] = 0.5 * (ext0[a] + ext1[a]);
    }
    record(project(u_, dt, phi2_));
    // the pressure whose gradient, times dt eps_f, is the step's pressure impulse: the first stage
    // enters u^{n+1} with weight 1/2 (its phi_1, or p'^n for HeunIncremental), the second with 1
    const std::vector<double>& first = incremental ? p_ : phi1_;
    for (std::size_t c = 0; c < n; ++c) p_[c] = 0.5 * first[c] + phi2_[c];
  }
  eps_.swap(eps_new_);
  eps_f_.swap(eps_f_new_);
  update_pressure_gradient();
  for (std::size_t a = 0; a < 3; ++a) {
    double s = 0;
    for (std::size_t c = 0; c < n; ++c) {
      s += eps_f_[a][c] * gp_[a][c];
      if (!std::isfinite(u_[a][c]))
        throw NumericalFailure(std::string("GasSolver::step: u_") + axis_name(static_cast<int>(a)) + " on face " +
                               std::to_string(c) + " is not finite at t = " + format_number(time_s_ + dt) +
                               " s (dt = " + format_number(dt) + " s, stable_dt was exceeded?)");
    }
    st.pressure_impulse[a] = -dt * s * vol;
    st.external_impulse[a] = dt * ext[a];
  }
  time_s_ += dt;
  ++steps_;
  return st;
}

AdvanceStats GasSolver::advance(double dt_total) {
  require_in_range("GasSolver::advance dt_total", dt_total, Range::positive(), "s");
  AdvanceStats as;
  double remaining = dt_total;
  while (remaining > 0) {
    const double n_rest = std::ceil(remaining / stable_dt());
    const double dt = n_rest <= 1 ? remaining : remaining / n_rest;
    const StepStats st = step(dt);
    remaining = n_rest <= 1 ? 0.0 : remaining - dt;
    ++as.substeps;
    as.pressure_iterations += st.pressure_iterations;
    as.max_pressure_iterations = std::max(as.max_pressure_iterations, st.pressure_iterations);
    for (std::size_t a = 0; a < 3; ++a) {
      as.pressure_impulse[a] += st.pressure_impulse[a];
      as.external_impulse[a] += st.external_impulse[a];
    }
  }
  return as;
}

Vec3 GasSolver::cell_velocity(std::size_t c) const {
  Vec3 v{};
  for (int a = 0; a < 3; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    v[sa] = 0.5 * (u_[sa][c] + u_[sa][grid_.plus(c, a)]);
  }
  return v;
}

Vec3 GasSolver::velocity_at(const Vec3& x) const {
  Vec3 v{};
  for (int a = 0; a < 3; ++a) v[static_cast<std::size_t>(a)] = grid_.interpolate(u_[static_cast<std::size_t>(a)].data(), face_location(a), x);
  return v;
}

double GasSolver::eps_at(const Vec3& x) const { return grid_.interpolate(eps_.data(), Location::Centre, x); }

Vec3 GasSolver::pressure_gradient_at(const Vec3& x) const {
  Vec3 g{};
  for (int a = 0; a < 3; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    g[sa] = grid_.interpolate(gp_[sa].data(), face_location(a), x) + params_.mean_pressure_gradient[sa];
  }
  return g;
}

double GasSolver::pressure_at(const Vec3& x) const {
  const Vec3 w = grid_.wrap(x);
  double p = grid_.interpolate(p_.data(), Location::Centre, w);
  for (std::size_t a = 0; a < 3; ++a) p += params_.mean_pressure_gradient[a] * w[a];
  return p;
}

Vec3 GasSolver::total_momentum() const {
  Vec3 m{};
  for (std::size_t a = 0; a < 3; ++a) {
    double s = 0;
    for (std::size_t c = 0; c < grid_.size(); ++c) s += eps_f_[a][c] * u_[a][c];
    m[a] = params_.density * s * grid_.cell_volume();
  }
  return m;
}

double GasSolver::total_mass() const {
  double s = 0;
  for (double e : eps_) s += e;
  return params_.density * s * grid_.cell_volume();
}

std::vector<double> GasSolver::mass_flux_divergence() const {
  std::vector<double> d(grid_.size(), 0.0);
  for (std::size_t c = 0; c < grid_.size(); ++c)
    for (int a = 0; a < 3; ++a) {
      const auto sa = static_cast<std::size_t>(a);
      const std::size_t cp = grid_.plus(c, a);
      d[c] += (eps_f_[sa][cp] * u_[sa][cp] - eps_f_[sa][c] * u_[sa][c]) / grid_.h(a);
    }
  return d;
}

double GasSolver::continuity_residual() const {
  const std::vector<double> d = mass_flux_divergence();
  double worst = 0;
  for (std::size_t c = 0; c < d.size(); ++c) worst = std::max(worst, std::abs(d[c] + rate_[c]));
  return worst;
}

Json GasSolver::state() const {
  Json j;
  j["format"] = kStateFormat;
  j["cells"] = grid_.spec().cells;
  j["length_m"] = grid_.spec().length_m;
  j["time_s"] = time_s_;
  j["steps"] = steps_;
  j["mean_pressure_gradient_pa_m"] = params_.mean_pressure_gradient;
  j["eps"] = eps_;
  j["eps_rate"] = rate_;
  j["pressure"] = p_;
  j["phi1"] = phi1_;
  j["phi2"] = phi2_;
  for (int a = 0; a < 3; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    j[std::string("u_") + axis_name(a)] = u_[sa];
    j[std::string("source_") + axis_name(a)] = src_[sa];
  }
  return j;
}

void GasSolver::restore(const JsonIn& j) {
  try {
    if (j.at("format").get<std::string>() != kStateFormat)
      throw InvalidParameter("GasSolver::restore: format = " + j.at("format").dump() + ", must be " + kStateFormat);
    if (j.at("cells").get<std::array<int, 3>>() != grid_.spec().cells ||
        j.at("length_m").get<std::array<double, 3>>() != grid_.spec().length_m)
      throw InvalidParameter("GasSolver::restore: the state's grid (cells " + j.at("cells").dump() + ", length_m " +
                             j.at("length_m").dump() + ") differs from this solver's");
    const std::size_t n = grid_.size();
    auto field = [&](const char* key) {
      auto v = j.at(key).get<std::vector<double>>();
      require_size(v, n, std::string("GasSolver::restore ") + key);
      return v;
    };
    std::vector<double> eps = field("eps"), rate = field("eps_rate"), p = field("pressure"), phi1 = field("phi1"),
                        phi2 = field("phi2");
    FaceField u, s;
    for (int a = 0; a < 3; ++a) {
      u[static_cast<std::size_t>(a)] = field((std::string("u_") + axis_name(a)).c_str());
      s[static_cast<std::size_t>(a)] = field((std::string("source_") + axis_name(a)).c_str());
    }
    const double t = j.at("time_s").get<double>();
    const long steps = j.at("steps").get<long>();
    const Vec3 g = j.at("mean_pressure_gradient_pa_m").get<Vec3>();
    set_mean_pressure_gradient(g);
    set_eps(eps);
    rate_ = rate;
    set_velocity(u);
    src_ = s;
    p_ = p;
    phi1_ = phi1;
    phi2_ = phi2;
    time_s_ = t;
    steps_ = steps;
    update_pressure_gradient();
  } catch (const Json::exception& e) {
    throw InvalidParameter(std::string("GasSolver::restore: malformed gas state: ") + e.what());
  }
}

}  // namespace cohbench::gas
