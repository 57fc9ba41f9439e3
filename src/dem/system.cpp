// cohbench dem — the DEM engine (see system.h for the model card).
#include "dem/system.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>

#include "core/constants.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/validate.h"
#include "cohesion/capillary_bridge.h"
#include "cohesion/capillary_surrogates.h"
#include "dem/pair_law.h"
#include "scene/scene.h"

#ifdef COHBENCH_HAVE_OPENMP
#include <omp.h>
#endif

namespace cohbench::dem {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Wraps a coordinate into [0, L). Handles values a few boxes away (restart input).
inline double wrap_coord(double v, double l) {
  if (v >= 0.0 && v < l) return v;
  double w = v - l * std::floor(v / l);
  if (w >= l) w -= l;  // floor rounding at the top end
  if (w < 0.0) w = 0.0;
  return w;
}

/// Minimum image of d = r_i - r_j in a Lees-Edwards box; shift_y = +1 when j's image is the
/// box above (relative velocity gains -gamma_dot L in x), -1 below, 0 otherwise.
/// The box policy (DemConfig::box()): edge lengths L_a and half lengths. A cube passes the same
/// value three times, so the arithmetic is that of the cube code, bit for bit.
struct Box {
  double lx, ly, lz, hx, hy, hz;
  explicit Box(const std::array<double, 3>& l)
      : lx(l[0]), ly(l[1]), lz(l[2]), hx(0.5 * l[0]), hy(0.5 * l[1]), hz(0.5 * l[2]) {}
};

inline void le_minimum_image(double& dx, double& dy, double& dz, const Box& b, double offset, int& shift_y) {
  shift_y = 0;
  if (dy > b.hy) {
    dy -= b.ly;
    dx -= offset;
    shift_y = 1;
  } else if (dy < -b.hy) {
    dy += b.ly;
    dx += offset;
    shift_y = -1;
  }
  // Inputs are wrapped into [0, L) and offset in [0, L_x), so |dx| < 2L_x and |dz| < L_z: at most
  // two shifts, written symmetrically in sign so that d_ji = -d_ij bit for bit (Newton's third law).
  if (dx > b.hx) {
    dx -= b.lx;
    if (dx > b.hx) dx -= b.lx;
  } else if (dx < -b.hx) {
    dx += b.lx;
    if (dx < -b.hx) dx += b.lx;
  }
  if (dz > b.hz) {
    dz -= b.lz;
  } else if (dz < -b.hz) {
    dz += b.lz;
  }
}

}  // namespace

const char* integrator_name(Integrator i) {
  return i == Integrator::SemiImplicitEuler ? "semi-implicit-euler" : "velocity-verlet";
}

std::array<double, 3> DemConfig::box() const {
  if (box_lengths_m[0] == 0.0 && box_lengths_m[1] == 0.0 && box_lengths_m[2] == 0.0)
    return {box_length_m, box_length_m, box_length_m};
  return box_lengths_m;
}

void validate(const DemConfig& c) {
  const bool cube = c.box_lengths_m[0] == 0.0 && c.box_lengths_m[1] == 0.0 && c.box_lengths_m[2] == 0.0;
  if (cube) {
    require_in_range("DemConfig.box_length_m", c.box_length_m, Range::positive(), "m");
  } else {
    static const char* names[3] = {"DemConfig.box_lengths_m[0]", "DemConfig.box_lengths_m[1]",
                                   "DemConfig.box_lengths_m[2]"};
    for (int a = 0; a < 3; ++a) require_in_range(names[a], c.box_lengths_m[a], Range::positive(), "m");
  }
  require_in_range("DemConfig.dt_s", c.dt_s, Range::positive(), "s");
  require(!c.protocol.empty(), "DemConfig.protocol", "[]", "must hold at least one (rate, duration) step");
  for (std::size_t k = 0; k < c.protocol.size(); ++k) {
    require_in_range("DemConfig.protocol[" + std::to_string(k) + "].rate_1_s", c.protocol[k].rate_1_s,
                     Range::non_negative(), "1/s");
    require_in_range("DemConfig.protocol[" + std::to_string(k) + "].duration_s", c.protocol[k].duration_s,
                     Range::positive(), "s");
  }
  require_in_range("DemConfig.youngs_modulus_pa", c.youngs_modulus_pa, Range::positive(), "Pa");
  require_in_range("DemConfig.poisson_ratio", c.poisson_ratio, Range::closed_open(0.0, 0.5), "-");
  require_in_range("DemConfig.restitution", c.restitution, Range::open_closed(0.0, 1.0), "-");
  if (c.cohesion) {
    require(static_cast<bool>(c.cohesion_force_n), "DemConfig.cohesion_force_n", "empty",
            "must be set when cohesion is on");
    require_in_range("DemConfig.min_separation_m", c.min_separation_m, Range::positive(), "m");
    require_in_range("DemConfig.rupture_distance_m", c.rupture_distance_m,
                     Range::open(c.min_separation_m, Range::inf), "m");
    require_in_range("DemConfig.cohesion_table_points", c.cohesion_table_points, Range::at_least(2), "-");
  }
  require_in_range("DemConfig.threads", c.threads, Range::at_least(0), "-");
}

std::array<double, 3> minimum_image(const std::array<double, 3>& ri, const std::array<double, 3>& rj,
                                    const std::array<double, 3>& box_m, double offset_m, int& shift_y) {
  // General inputs (not necessarily wrapped): reduce y first (it decides the image row), then x, z.
  double dx = ri[0] - rj[0], dy = ri[1] - rj[1], dz = ri[2] - rj[2];
  const double ky = std::round(dy / box_m[1]);
  dy -= ky * box_m[1];
  dx -= ky * offset_m;
  shift_y = static_cast<int>(ky);
  dx -= box_m[0] * std::round(dx / box_m[0]);
  dz -= box_m[2] * std::round(dz / box_m[2]);
  return {dx, dy, dz};
}

std::array<double, 3> minimum_image(const std::array<double, 3>& ri, const std::array<double, 3>& rj,
                                    double box_length_m, double offset_m, int& shift_y) {
  return minimum_image(ri, rj, {box_length_m, box_length_m, box_length_m}, offset_m, shift_y);
}

std::array<double, 3> minimum_image(const std::array<double, 3>& ri, const std::array<double, 3>& rj,
                                    double box_length_m, double offset_m) {
  int s = 0;
  return minimum_image(ri, rj, box_length_m, offset_m, s);
}

double hertz_contact_time(double radius_m, double mass_kg, double youngs_modulus_pa, double poisson_ratio,
                          double impact_speed_m_s) {
  require_in_range("radius_m", radius_m, Range::positive(), "m");
  require_in_range("mass_kg", mass_kg, Range::positive(), "kg");
  require_in_range("impact_speed_m_s", impact_speed_m_s, Range::positive(), "m/s");
  const contact::Body b{radius_m, mass_kg, youngs_modulus_pa, poisson_ratio};
  const contact::HertzPair p = contact::make_hertz_pair(b, b, 1.0, contact::DampingForce::Clipped);
  return contact::hertz_contact_time(p, impact_speed_m_s);
}

// ---------------------------------------------------------------------------------------------
// construction

DemSystem::DemSystem(const DemConfig& cfg, std::vector<Particle> particles) : cfg_(cfg) {
  validate(cfg_);
  require(particles.size() >= 1, "particles", "0", "at least one particle");
  const std::size_t n = particles.size();
  id_.resize(n);
  radius_.resize(n);
  mass_.resize(n);
  inv_mass_.resize(n);
  x_.resize(n), y_.resize(n), z_.resize(n);
  vx_.resize(n), vy_.resize(n), vz_.resize(n);
  const auto box = cfg_.box();
  lx_ = box[0], ly_ = box[1], lz_ = box[2];
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = particles[i];
    const std::string who = "particle[" + std::to_string(i) + "] (id " + std::to_string(p.id) + ")";
    require_in_range(who + ".radius_m", p.radius_m, Range::positive(), "m");
    require_in_range(who + ".mass_kg", p.mass_kg, Range::positive(), "kg");
    for (int k = 0; k < 3; ++k) {
      require(std::isfinite(p.position_m[k]), who + ".position_m", format_number(p.position_m[k]), "finite");
      require(std::isfinite(p.velocity_m_s[k]), who + ".velocity_m_s", format_number(p.velocity_m_s[k]), "finite");
    }
    id_[i] = p.id;
    radius_[i] = p.radius_m;
    mass_[i] = p.mass_kg;
    inv_mass_[i] = 1.0 / p.mass_kg;
    x_[i] = p.position_m[0];
    y_[i] = p.position_m[1];
    z_[i] = p.position_m[2];
    vx_[i] = p.velocity_m_s[0];
    vy_[i] = p.velocity_m_s[1];
    vz_[i] = p.velocity_m_s[2];
  }
  // Wrap into the primary box with the LE rule (offset 0 at t = 0: plain wrap in y).
  for (std::size_t i = 0; i < n; ++i) {
    x_[i] = wrap_coord(x_[i], lx_);
    y_[i] = wrap_coord(y_[i], ly_);
    z_[i] = wrap_coord(z_[i], lz_);
  }
  init_derived();
  build_neighbours();
  compute_forces();
  // The first pass establishes contacts present at t = 0: they are not collisions.
  onsets_total_ = 0;
}

DemSystem::~DemSystem() = default;

void DemSystem::init_derived() {
  const std::size_t n = x_.size();
  fx_.assign(n, 0.0), fy_.assign(n, 0.0), fz_.assign(n, 0.0);
  max_radius_ = *std::max_element(radius_.begin(), radius_.end());
  {
    const contact::Body b0{radius_[0], mass_[0], cfg_.youngs_modulus_pa, cfg_.poisson_ratio};
    pair_ = contact::make_hertz_pair(b0, b0, cfg_.restitution, cfg_.damping_force);
    e_eff_ = pair_.e_eff;
    // c = c_unit sqrt(m_eff) R_eff^{1/4} (Table 2, corrected): the prefactor at unit m_eff, R_eff.
    c_unit_ = contact::damping_prefactor(e_eff_, 1.0, 1.0, cfg_.restitution);
    uniform_ = true;
    for (std::size_t i = 1; i < radius_.size(); ++i)
      uniform_ = uniform_ && radius_[i] == radius_[0] && mass_[i] == mass_[0];
  }
  coh_range_ = cfg_.cohesion ? cfg_.rupture_distance_m : 0.0;
  bond_distance_ = coh_range_;
  coh_table_.clear();
  if (cfg_.cohesion) {
    // F_coh tabulated uniformly in s = sqrt(D_r - D), s in [0, sqrt(D_r - D_min)]: near rupture
    // F ~ F(D_r) + b sqrt(D_r - D) (the fold of Eqs. 6-7), which a table uniform in D resolves to
    // only O(sqrt h) (1.9 % at 4097 points); in s it is smooth and the interpolation error is
    // O(h^2) everywhere (benchmarks/results/particle_capillary_surrogates.md).
    const int np = cfg_.cohesion_table_points;
    coh_d0_ = cfg_.min_separation_m;
    coh_dr_ = cfg_.rupture_distance_m;
    const double smax = std::sqrt(coh_dr_ - coh_d0_);
    const double h = smax / (np - 1);
    coh_inv_h_ = 1.0 / h;
    coh_table_.resize(static_cast<std::size_t>(np));
    for (int k = 0; k < np; ++k) {
      const double d = (k == 0) ? coh_dr_ : (k == np - 1 ? coh_d0_ : coh_dr_ - (k * h) * (k * h));
      const double f = cfg_.cohesion_force_n(d);
      if (!std::isfinite(f) || f < 0.0)
        throw InvalidParameter("DemConfig.cohesion_force_n(" + format_number(d) + " m) = " + format_number(f) +
                               ": must be finite and >= 0 (attractive magnitude)");
      coh_table_[static_cast<std::size_t>(k)] = f;
    }
  }
  skin_ = cfg_.skin_m > 0.0 ? cfg_.skin_m : 0.2 * 2.0 * max_radius_;
  list_cutoff_ = 2.0 * max_radius_ + coh_range_ + skin_;
  const double lmin = std::min({lx_, ly_, lz_});
  if (!(list_cutoff_ < 0.5 * lmin))
    throw InvalidParameter(std::string(lx_ == ly_ && ly_ == lz_ ? "DemConfig.box_length_m" : "DemConfig.box_lengths_m (shortest)") +
                           " = " + format_number(lmin) +
                           ": must exceed twice the neighbour cutoff 2 R_max + D_rupture + skin = " +
                           format_number(list_cutoff_) + " m");
  ncx_ = std::max(1, static_cast<int>(std::floor(lx_ / list_cutoff_)));
  ncy_ = std::max(1, static_cast<int>(std::floor(ly_ / list_cutoff_)));
  ncz_ = std::max(1, static_cast<int>(std::floor(lz_ / list_cutoff_)));
}

int DemSystem::threads() const {
#ifdef COHBENCH_HAVE_OPENMP
  return cfg_.threads > 0 ? cfg_.threads : omp_get_max_threads();
#else
  return 1;
#endif
}

// ---------------------------------------------------------------------------------------------
// neighbour search: cell list (cells >= list cutoff) feeding a full Verlet list sorted by j.
//
// Lees-Edwards: a cell row at the top (bottom) of the box borders the bottom (top) row of the
// image box, which is displaced by +offset (-offset) in x; there the x cells searched are those
// overlapping [x_cell - offset - cutoff, x_cell + width - offset + cutoff] (up to four cells).
// Every candidate is accepted on its minimum-image distance with the current offset.

void DemSystem::build_neighbours() {
  const auto t0 = Clock::now();
  const int n = size();
  const Box box({lx_, ly_, lz_});
  const int ncx = ncx_, ncy = ncy_, ncz = ncz_;
  const double csx = lx_ / ncx, csy = ly_ / ncy, csz = lz_ / ncz;
  cell_head_.assign(static_cast<std::size_t>(ncx) * ncy * ncz, -1);
  cell_next_.assign(n, -1);
  auto cidx = [ncy, ncz](int a, int b, int c) { return (static_cast<std::size_t>(a) * ncy + b) * ncz + c; };
  auto cell_of = [](double v, double cs, int nc) { return std::min(nc - 1, std::max(0, static_cast<int>(v / cs))); };
  auto cell_x = [&](double v) { return cell_of(v, csx, ncx); };
  auto cell_y = [&](double v) { return cell_of(v, csy, ncy); };
  auto cell_z = [&](double v) { return cell_of(v, csz, ncz); };
  // Insert in reverse so that each cell's chain is in increasing particle index.
  for (int i = n - 1; i >= 0; --i) {
    const std::size_t c = cidx(cell_x(x_[i]), cell_y(y_[i]), cell_z(z_[i]));
    cell_next_[i] = cell_head_[c];
    cell_head_[c] = i;
  }
  // Keep the previous contact flags to carry them over (collision-onset detection).
  old_start_.swap(nbr_start_);
  old_j_.swap(nbr_j_);
  old_contact_.swap(nbr_contact_);
  const bool have_old = old_start_.size() == static_cast<std::size_t>(n) + 1;

  const double rc2 = list_cutoff_ * list_cutoff_;
  const double off = offset_;
  // Candidate x-cell list of a row, deduplicated (small boxes have fewer than 3-5 cells).
  auto for_candidates = [&](int i, auto&& visit) {
    const int cx = cell_x(x_[i]), cy = cell_y(y_[i]), cz = cell_z(z_[i]);
    int zc[3], nz = 0;
    for (int dz = -1; dz <= 1; ++dz) {
      const int c = ((cz + dz) % ncz + ncz) % ncz;
      bool dup = false;
      for (int k = 0; k < nz; ++k) dup = dup || zc[k] == c;
      if (!dup) zc[nz++] = c;
    }
    int yc[3], ys[3], ny = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      const int raw = cy + dy;
      const int c = (raw % ncy + ncy) % ncy;
      const int shift = raw >= ncy ? 1 : (raw < 0 ? -1 : 0);
      bool dup = false;
      for (int k = 0; k < ny; ++k) dup = dup || (yc[k] == c);
      if (!dup) {
        yc[ny] = c;
        ys[ny] = shift;
        ++ny;
      }
    }
    for (int a = 0; a < ny; ++a) {
      int xcells[8], nx = 0;
      auto add_x = [&](int c) {
        c = ((c % ncx) + ncx) % ncx;
        for (int k = 0; k < nx; ++k)
          if (xcells[k] == c) return;
        xcells[nx++] = c;
      };
      // A row is "across" the sheared face when it was reached through y wrap, or when ncy < 3
      // makes the same row both neighbour and image: search it with the offset too.
      const bool across = ys[a] != 0 || ncy < 3;
      if (!across || ncx <= 4) {
        if (ncx <= 4) {
          for (int c = 0; c < ncx; ++c) add_x(c);
        } else {
          for (int dx = -1; dx <= 1; ++dx) add_x(cx + dx);
        }
      } else {
        // image row displaced by shift*offset: particle i at x sees j's image at x_j + shift*off,
        // so j's own x lies in [x_i - shift*off - cut, x_i - shift*off + cut].
        const double xc = x_[i] - ys[a] * off;
        const int lo = static_cast<int>(std::floor((xc - list_cutoff_) / csx));
        const int hi = static_cast<int>(std::floor((xc + list_cutoff_) / csx));
        for (int c = lo; c <= hi; ++c) add_x(c);
      }
      for (int b = 0; b < nx; ++b)
        for (int k = 0; k < nz; ++k)
          for (int j = cell_head_[cidx(xcells[b], yc[a], zc[k])]; j >= 0; j = cell_next_[j]) visit(j);
    }
  };
  const bool half = half_list();
  auto accept = [&](int i, int j) {
    if (half ? j <= i : j == i) return false;
    double dx = x_[i] - x_[j], dy = y_[i] - y_[j], dz = z_[i] - z_[j];
    int s = 0;
    le_minimum_image(dx, dy, dz, box, off, s);
    return dx * dx + dy * dy + dz * dz < rc2;
  };

  nbr_start_.assign(static_cast<std::size_t>(n) + 1, 0);
  const int nt = threads();
  (void)nt;
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1 && n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    int count = 0;
    for_candidates(i, [&](int j) { count += accept(i, j) ? 1 : 0; });
    nbr_start_[i + 1] = count;
  }
  for (int i = 0; i < n; ++i) nbr_start_[i + 1] += nbr_start_[i];
  nbr_j_.resize(static_cast<std::size_t>(nbr_start_[n]));
  nbr_contact_.assign(nbr_j_.size(), 0);
  nbr_bond_.assign(nbr_j_.size(), 0);
#pragma omp parallel for schedule(static) num_threads(nt) if (nt > 1 && n >= kParallelMinParticles)
  for (int i = 0; i < n; ++i) {
    int k = nbr_start_[i];
    for_candidates(i, [&](int j) {
      if (accept(i, j)) nbr_j_[k++] = j;
    });
    std::sort(nbr_j_.begin() + nbr_start_[i], nbr_j_.begin() + nbr_start_[i + 1]);
    if (have_old) {  // carry the contact flags over (a pair in contact is always in both lists)
      int o = old_start_[i];
      const int oe = old_start_[i + 1];
      for (int e = nbr_start_[i]; e < nbr_start_[i + 1]; ++e) {
        while (o < oe && old_j_[o] < nbr_j_[e]) ++o;
        if (o < oe && old_j_[o] == nbr_j_[e]) nbr_contact_[e] = old_contact_[o];
      }
    }
  }
  max_path_ = 0.0;
  strain_since_build_ = 0.0;
  ++cost_.list_builds;
  cost_.neighbours_s += seconds_since(t0);
}

bool DemSystem::half_list() const { return size() < kParallelMinParticles; }

bool DemSystem::needs_rebuild() const {
  // A pair outside the list (|r| > r_list) at the build can come within the interaction range
  // r_cut only if, over the time it spent inside r_list, its separation shrank by r_list - r_cut.
  // With v = c + gamma_dot (y - L/2) x_hat, d|r_ij|/dt >= -|c_i - c_j| - |gamma_dot| |y_ij|, and
  // |y_ij| <= r_list while inside r_list, so the shrink is at most p_i + p_j + Gamma r_list, with
  // p the peculiar path length since the build and Gamma = integral |gamma_dot| dt. The images
  // across the sheared faces follow the same bound (their offset moves exactly with the
  // streaming), so the LE offset needs no separate term. Rebuild when
  //   2 p_max + Gamma r_list >= skin  (with a 1% margin for the O(dt) step error).
  // p_i + p_j <= 2 max p <= 2 max_path_
  return (2.0 * max_path_ + strain_since_build_ * list_cutoff_) * kRebuildSafety >= skin_;
}

// ---------------------------------------------------------------------------------------------
// forces: below kParallelMinParticles (always serial) over a half list with Newton's third law;
// above it over the full list, per particle (fixed order => identical for any thread count)

void DemSystem::compute_forces() {
  const auto t0 = Clock::now();
  const int n = size();
  const Box box({lx_, ly_, lz_});
  const double off = offset_;
  const double gl = rate_at(time_) * ly_;  // velocity jump across the sheared faces [m/s]
  const bool coh = cfg_.cohesion;
  const double coh_range = coh_range_, bond_d = bond_distance_;
  const bool uniform = uniform_;
  const contact::HertzPair pair0 = pair_;
  const int nt = threads();
  (void)nt;
  std::uint64_t onsets_pass = 0;  // integer sum: order-independent
  int bad = 0;
  // Force on i from list entry e = (i, j) along +n_ij [N] (0 outside the interaction range);
  // updates the entry's contact and bond flags and counts a new contact once per pair (j > i).
  auto pair_force = [&](int i, int e, double xi, double yi, double zi, double vxi, double vyi, double vzi,
                        double ri, double mi, std::uint32_t& onsets, double& nx, double& ny, double& nz) -> double {
    const int j = nbr_j_[e];
    double dx = xi - x_[j], dy = yi - y_[j], dz = zi - z_[j];
    int s = 0;
    le_minimum_image(dx, dy, dz, box, off, s);
    const double rsum = ri + radius_[j];
    const double reach = rsum + coh_range;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 >= reach * reach) {
      nbr_contact_[e] = 0;
      nbr_bond_[e] = 0;
      return 0.0;
    }
    const double dist = std::sqrt(d2);
    const double inv = 1.0 / dist;
    nx = dx * inv, ny = dy * inv, nz = dz * inv;
    const double gap = dist - rsum;  // D [m], < 0 in contact
    double fn = 0.0;                 // normal force on i along +n_ij [N], > 0 repulsive
    const std::uint8_t was = nbr_contact_[e];
    if (gap < 0.0) {
      const double delta = -gap;
      // relative velocity of i with respect to j's image: v_i - v_j - shift gamma_dot L x_hat
      const double rvx = vxi - vx_[j] - s * gl, rvy = vyi - vy_[j], rvz = vzi - vz_[j];
      const double vn = -(rvx * nx + rvy * ny + rvz * nz);  // d delta/dt, > 0 on approach
      fn = uniform ? pair0.normal_force(delta, vn) : pair_for(mi, mass_[j], ri, radius_[j]).normal_force(delta, vn);
      nbr_contact_[e] = 1;
      if (!was && j > i) ++onsets;
    } else {
      nbr_contact_[e] = 0;
    }
    if (coh) fn -= cohesion_force(gap);  // Eqs. (2)-(7), tabulated; Eq. (3) below D_min; attractive
    nbr_bond_[e] = gap < bond_d || gap < 0.0 ? 1 : 0;
    return fn;
  };
  if (half_list()) {
    // Half list (each pair once, j > i), serial: Newton's third law halves the pair work. The
    // accumulation order (scatter from k < i, then i's own pairs) is fixed by the set of pairs in
    // range, so results do not depend on which valid list is held (checkpoint restarts).
    std::fill(fx_.begin(), fx_.end(), 0.0);
    std::fill(fy_.begin(), fy_.end(), 0.0);
    std::fill(fz_.begin(), fz_.end(), 0.0);
    std::uint32_t onsets = 0;
    for (int i = 0; i < n; ++i) {
      double fxi = 0.0, fyi = 0.0, fzi = 0.0;
      const double xi = x_[i], yi = y_[i], zi = z_[i], vxi = vx_[i], vyi = vy_[i], vzi = vz_[i];
      const double ri = radius_[i], mi = mass_[i];
      for (int e = nbr_start_[i], ee = nbr_start_[i + 1]; e < ee; ++e) {
        double nx = 0, ny = 0, nz = 0;
        const double fn = pair_force(i, e, xi, yi, zi, vxi, vyi, vzi, ri, mi, onsets, nx, ny, nz);
        if (fn == 0.0) continue;
        const int j = nbr_j_[e];
        fxi += fn * nx;
        fyi += fn * ny;
        fzi += fn * nz;
        fx_[j] -= fn * nx;
        fy_[j] -= fn * ny;
        fz_[j] -= fn * nz;
      }
      fx_[i] += fxi;
      fy_[i] += fyi;
      fz_[i] += fzi;
    }
    for (int i = 0; i < n; ++i) bad |= std::isfinite(fx_[i] + fy_[i] + fz_[i]) ? 0 : 1;
    onsets_pass = onsets;
  } else {
    // Full list, one particle per iteration: no write conflicts, and each particle sums its own
    // pairs in list order, so results are identical for any thread count.
    auto body = [&](int i, std::uint64_t& onsets_acc, int& bad_acc) {
      double fxi = 0.0, fyi = 0.0, fzi = 0.0;
      std::uint32_t onsets = 0;
      const double xi = x_[i], yi = y_[i], zi = z_[i], vxi = vx_[i], vyi = vy_[i], vzi = vz_[i];
      const double ri = radius_[i], mi = mass_[i];
      for (int e = nbr_start_[i], ee = nbr_start_[i + 1]; e < ee; ++e) {
        double nx = 0, ny = 0, nz = 0;
        const double fn = pair_force(i, e, xi, yi, zi, vxi, vyi, vzi, ri, mi, onsets, nx, ny, nz);
        fxi += fn * nx;
        fyi += fn * ny;
        fzi += fn * nz;
      }
      fx_[i] = fxi;
      fy_[i] = fyi;
      fz_[i] = fzi;
      onsets_acc += onsets;
      bad_acc |= std::isfinite(fxi + fyi + fzi) ? 0 : 1;
    };
    // The serial branch does not enter the OpenMP runtime at all: an `if(false)` parallel region
    // still costs a call into libgomp (with syscalls) per pass, measurable at N = 471.
    if (nt > 1 && n >= kParallelMinParticles) {
#pragma omp parallel for schedule(static) num_threads(nt) reduction(+ : onsets_pass) reduction(| : bad)
      for (int i = 0; i < n; ++i) body(i, onsets_pass, bad);
    } else {
      for (int i = 0; i < n; ++i) body(i, onsets_pass, bad);
    }
  }
  onsets_total_ += onsets_pass;
  bonded_valid_ = false;
  cost_.forces_s += seconds_since(t0);
  if (bad) check_forces();  // throws NumericalFailure naming the particles
  if (external_) {
    // The per-particle external force (gravity, pressure gradient, drag: the caller's physics),
    // added after the pair loop, which does not know about it.
    const auto t1 = Clock::now();
    external_(*this, fx_.data(), fy_.data(), fz_.data());
    for (int i = 0; i < n; ++i) bad |= std::isfinite(fx_[i] + fy_[i] + fz_[i]) ? 0 : 1;
    cost_.external_s += seconds_since(t1);
    if (bad) check_forces();
  }
}

void DemSystem::check_forces() const {
  const int n = size();
  bool ok = true;
  for (int i = 0; i < n; ++i) ok = ok && std::isfinite(fx_[i] + fy_[i] + fz_[i]);
  if (ok) return;
  std::ostringstream msg;
  msg << "DEM: non-finite contact/cohesion force at t = " << format_number(time_) << " s (step " << step_
      << ") on particle ids";
  int shown = 0;
  for (int i = 0; i < n && shown < 8; ++i)
    if (!std::isfinite(fx_[i] + fy_[i] + fz_[i])) {
      msg << ' ' << id_[i] << " (F = " << format_number(fx_[i]) << ", " << format_number(fy_[i]) << ", "
          << format_number(fz_[i]) << " N)";
      ++shown;
    }
  throw NumericalFailure(msg.str());
}

// ---------------------------------------------------------------------------------------------
// integration

void DemSystem::kick(double h) {
  const int n = size();
  const int nt = threads();
  (void)nt;
  auto body = [&](int i) {
    const double a = h * inv_mass_[i];
    vx_[i] += a * fx_[i];
    vy_[i] += a * fy_[i];
    vz_[i] += a * fz_[i];
  };
  if (nt > 1 && n >= kParallelMinParticles) {  // (serial branch: see compute_forces)
#pragma omp parallel for schedule(static) num_threads(nt)
    for (int i = 0; i < n; ++i) body(i);
  } else {
    for (int i = 0; i < n; ++i) body(i);
  }
}

void DemSystem::kick_drift_wrap(double hk, double h) {
  // One pass over the particles: v += hk F/m; peculiar path length; x += h v; Lees-Edwards wrap
  // with the offset at the end of the step (the image has moved on with the boundary).
  const int n = size();
  const double rate = rate_at(time_);  // the rate of the step [t_n, t_n + dt)
  const double lx = lx_, ly = ly_, lz = lz_, half_ly = 0.5 * ly;
  double off = offset_ + rate * ly * h;  // d offset/dt = gamma_dot L_y, kept in [0, L_x)
  if (off >= lx || off < 0.0) off = wrap_coord(off, lx);
  const double gl = rate * ly;
  double pmax = 0.0;
  const int nt = threads();
  (void)nt;
  auto body = [&](int i, double& pmax_acc) {
    const double a = hk * inv_mass_[i];
    double vx = vx_[i] + a * fx_[i], vy = vy_[i] + a * fy_[i], vz = vz_[i] + a * fz_[i];
    const double cx = vx - rate * (y_[i] - half_ly);
    const double c2 = cx * cx + vy * vy + vz * vz;
    pmax_acc = c2 > pmax_acc ? c2 : pmax_acc;  // max |c|^2 this step
    double x = x_[i] + h * vx, y = y_[i] + h * vy, z = z_[i] + h * vz;
    if (y >= ly) {  // crossed the top face: re-enter at the bottom, shifted by -offset, v_x - gamma_dot L
      y -= ly;
      x -= off;
      vx -= gl;
    } else if (y < 0.0) {
      y += ly;
      x += off;
      vx += gl;
    }
    if (!(y >= 0.0 && y < ly)) y = wrap_coord(y, ly);
    if (!(x >= 0.0 && x < lx)) x = wrap_coord(x, lx);
    if (!(z >= 0.0 && z < lz)) z = wrap_coord(z, lz);
    x_[i] = x, y_[i] = y, z_[i] = z;
    vx_[i] = vx, vy_[i] = vy, vz_[i] = vz;
  };
  if (nt > 1 && n >= kParallelMinParticles) {  // (serial branch: see compute_forces)
#pragma omp parallel for schedule(static) num_threads(nt) reduction(max : pmax)
    for (int i = 0; i < n; ++i) body(i, pmax);
  } else {
    for (int i = 0; i < n; ++i) body(i, pmax);
  }
  // Path bound: sum over steps of h max_i |c_i| >= max_i (sum over steps of h |c_i|), one sqrt
  // per step instead of one per particle (the fastest particle rarely changes between builds,
  // so the bound is barely looser; measured: the same list-build count at N = 471).
  max_path_ += h * std::sqrt(pmax);
  strain_since_build_ += std::abs(rate) * h;
  offset_ = off;
}

void DemSystem::step() {
  const double h = cfg_.dt_s;
  auto t0 = Clock::now();
  // Semi-implicit Euler: v_{n+1} = v_n + F(x_n, v_n)/m dt, x_{n+1} = x_n + v_{n+1} dt.
  // Velocity Verlet: v_{n+1/2} = v_n + F_n/(2m) dt, x_{n+1} = x_n + v_{n+1/2} dt, F_{n+1},
  // v_{n+1} = v_{n+1/2} + F_{n+1}/(2m) dt.
  kick_drift_wrap(cfg_.integrator == Integrator::SemiImplicitEuler ? h : 0.5 * h, h);
  time_ += h;
  ++step_;
  cost_.integration_s += seconds_since(t0);
  if (needs_rebuild()) build_neighbours();
  compute_forces();  // F(x_{n+1}, v): v_{n+1} (Euler) or v_{n+1/2} (Verlet, as LAMMPS)
  if (cfg_.integrator == Integrator::VelocityVerlet) {
    t0 = Clock::now();
    kick(0.5 * h);
    cost_.integration_s += seconds_since(t0);
  }
}

void DemSystem::run(std::int64_t n, ProgressSink* progress) {
  const std::int64_t every = std::max<std::int64_t>(1, n / 100);
  for (std::int64_t k = 0; k < n; ++k) {
    step();
    if (progress != nullptr && (k + 1) % every == 0)
      report_progress(progress, static_cast<double>(k + 1) / static_cast<double>(n), "dem");
  }
}

// ---------------------------------------------------------------------------------------------
// protocol

double DemSystem::rate_at(double t_s) const {
  const auto& p = cfg_.protocol;
  if (p.size() == 1) return p[0].rate_1_s;
  double cycle = 0.0;
  for (const auto& s : p) cycle += s.duration_s;
  double tau = t_s - cycle * std::floor(t_s / cycle);
  for (const auto& s : p) {
    if (tau < s.duration_s) return s.rate_1_s;
    tau -= s.duration_s;
  }
  return p.back().rate_1_s;
}

int DemSystem::protocol_step() const {
  const auto& p = cfg_.protocol;
  double cycle = 0.0;
  for (const auto& s : p) cycle += s.duration_s;
  double tau = time_ - cycle * std::floor(time_ / cycle);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (tau < p[k].duration_s) return static_cast<int>(k);
    tau -= p[k].duration_s;
  }
  return static_cast<int>(p.size()) - 1;
}

std::int64_t DemSystem::protocol_cycle() const {
  double cycle = 0.0;
  for (const auto& s : cfg_.protocol) cycle += s.duration_s;
  return static_cast<std::int64_t>(std::floor(time_ / cycle));
}

// ---------------------------------------------------------------------------------------------
// read-only observables

std::array<double, 3> DemSystem::displacement(int i, int j) const {
  int s = 0;
  return minimum_image(position(i), position(j), box_lengths(), offset_, s);
}

const std::vector<std::pair<int, int>>& DemSystem::bonded_pairs() const {
  if (!bonded_valid_) {
    bonded_.clear();
    for (int i = 0; i < size(); ++i)
      for (int e = nbr_start_[i]; e < nbr_start_[i + 1]; ++e)
        if (nbr_bond_[e] && nbr_j_[e] > i) bonded_.emplace_back(i, nbr_j_[e]);
    bonded_valid_ = true;
  }
  return bonded_;
}

std::vector<std::pair<int, int>> DemSystem::contact_pairs() const {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < size(); ++i)
    for (int e = nbr_start_[i]; e < nbr_start_[i + 1]; ++e)
      if (nbr_contact_[e] && nbr_j_[e] > i) out.emplace_back(i, nbr_j_[e]);
  return out;
}

double DemSystem::kinetic_energy() const {
  double k = 0.0;
  for (int i = 0; i < size(); ++i) k += 0.5 * mass_[i] * (vx_[i] * vx_[i] + vy_[i] * vy_[i] + vz_[i] * vz_[i]);
  return k;
}

double DemSystem::peculiar_kinetic_energy() const {
  double k = 0.0;
  for (int i = 0; i < size(); ++i) {
    const double cx = vx_[i] - streaming(y_[i]);
    k += 0.5 * mass_[i] * (cx * cx + vy_[i] * vy_[i] + vz_[i] * vz_[i]);
  }
  return k;
}

double DemSystem::elastic_energy() const {
  double u = 0.0;
  for (int i = 0; i < size(); ++i)
    for (int e = nbr_start_[i]; e < nbr_start_[i + 1]; ++e) {
      const int j = nbr_j_[e];
      if (j <= i) continue;
      const auto d = displacement(i, j);
      const double rsum = radius_[i] + radius_[j];
      const double delta = rsum - std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (delta > 0.0) u += pair_for(mass_[i], mass_[j], radius_[i], radius_[j]).elastic_energy(delta);
    }
  return u;
}

std::array<double, 3> DemSystem::momentum() const {
  std::array<double, 3> p{0.0, 0.0, 0.0};
  for (int i = 0; i < size(); ++i) {
    p[0] += mass_[i] * vx_[i];
    p[1] += mass_[i] * vy_[i];
    p[2] += mass_[i] * vz_[i];
  }
  return p;
}

void DemSystem::brute_force_forces(std::vector<double>& fx, std::vector<double>& fy, std::vector<double>& fz) const {
  // Direct sum over every particle and every periodic image (k_x, k_y, k_z in {-1, 0, 1}) of the
  // LE lattice: image of j at r_j + (k_x L + k_y offset, k_y L, k_z L) moving with
  // v_j + k_y gamma_dot L x_hat. No minimum-image convention, no lists.
  const int n = size();
  const double gl = rate_at(time_) * ly_;
  fx.assign(n, 0.0), fy.assign(n, 0.0), fz.assign(n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      for (int ky = -1; ky <= 1; ++ky)
        for (int kx = -2; kx <= 2; ++kx)
          for (int kz = -1; kz <= 1; ++kz) {
            const double jx = x_[j] + kx * lx_ + ky * offset_, jy = y_[j] + ky * ly_, jz = z_[j] + kz * lz_;
            const double dx = x_[i] - jx, dy = y_[i] - jy, dz = z_[i] - jz;
            const double rsum = radius_[i] + radius_[j];
            const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
            const double gap = dist - rsum;
            if (gap >= coh_range_) continue;
            const double nx = dx / dist, ny = dy / dist, nz = dz / dist;
            double fn = 0.0;
            if (gap < 0.0) {
              const double rvx = vx_[i] - (vx_[j] + ky * gl), rvy = vy_[i] - vy_[j], rvz = vz_[i] - vz_[j];
              const double vn = -(rvx * nx + rvy * ny + rvz * nz);
              fn = pair_for(mass_[i], mass_[j], radius_[i], radius_[j]).normal_force(-gap, vn);
            }
            if (cfg_.cohesion) fn -= cohesion_force(gap);  // same tabulated law as the pair loop
            fx[i] += fn * nx;
            fy[i] += fn * ny;
            fz[i] += fn * nz;
          }
    }
}

// ---------------------------------------------------------------------------------------------
// checkpoint / restart

DemState DemSystem::state() const {
  DemState s;
  s.id = id_;
  s.radius_m = radius_;
  s.mass_kg = mass_;
  s.x = x_, s.y = y_, s.z = z_;
  s.vx = vx_, s.vy = vy_, s.vz = vz_;
  s.offset_m = offset_;
  s.time_s = time_;
  s.step = step_;
  s.contact_onsets = onsets_total_;
  s.contacts = contact_pairs();
  s.fx = fx_, s.fy = fy_, s.fz = fz_;
  return s;
}

void DemSystem::set_state(const DemState& s) {
  const std::size_t n = x_.size();
  auto same = [n](std::size_t m) { return m == n; };
  require(same(s.id.size()) && same(s.x.size()) && same(s.y.size()) && same(s.z.size()) && same(s.vx.size()) &&
              same(s.vy.size()) && same(s.vz.size()) && same(s.radius_m.size()) && same(s.mass_kg.size()),
          "DemState", "sizes", "must match the system's particle count " + std::to_string(n));
  require(s.id == id_, "DemState.id", "(list)", "must equal the system's particle ids in order");
  require(s.radius_m == radius_ && s.mass_kg == mass_, "DemState.radius_m/mass_kg", "(list)",
          "must equal the system's radii and masses");
  x_ = s.x, y_ = s.y, z_ = s.z;
  vx_ = s.vx, vy_ = s.vy, vz_ = s.vz;
  offset_ = s.offset_m;
  time_ = s.time_s;
  step_ = s.step;
  // Fresh list (the uninterrupted run may hold a different, equally valid list: forces are
  // identical because every pair within range is in both). Contact flags come from the state.
  nbr_start_.clear();
  build_neighbours();
  for (const auto& [i, j] : s.contacts) {
    require(i >= 0 && j >= 0 && static_cast<std::size_t>(i) < n && static_cast<std::size_t>(j) < n,
            "DemState.contacts", std::to_string(i) + "," + std::to_string(j), "indices within the particle count");
    for (int a : {i, j}) {
      const int b = a == i ? j : i;
      for (int e = nbr_start_[a]; e < nbr_start_[a + 1]; ++e)
        if (nbr_j_[e] == b) nbr_contact_[e] = 1;
    }
  }
  compute_forces();
  onsets_total_ = s.contact_onsets;
  if (!s.fx.empty()) {
    require(same(s.fx.size()) && same(s.fy.size()) && same(s.fz.size()), "DemState.fx/fy/fz", "sizes",
            "empty or the particle count " + std::to_string(n));
    fx_ = s.fx, fy_ = s.fy, fz_ = s.fz;
  }
}

}  // namespace cohbench::dem
