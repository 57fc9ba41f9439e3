// cohbench dem — observers: the plain snapshot they read, Lees–Edwards minimum image, granular
// temperature, agglomerates (connected components of the bond graph) and the size distribution.
//
// Model card
//   Name: DEM observables of oscillating shear flow (Kellogg et al. 2023, Sec. 2.1.3).
//   References: [Kellogg2023] (Processes 11, 2553, doi:10.3390/pr11092553), Sec. 2.1.1–2.1.3;
//     Lees–Edwards boundaries [LeesEdwards1972, doi:10.1088/0022-3719/5/15/006].
//   Definitions (docs/conventions.md, section "DEM observables and events"):
//     - Streaming velocity u(y) = γ̇ (y − y_ref) x̂ with y_ref = L/2 (the box centre moves with zero
//       mean velocity); a particle at unwrapped y + kL moves with v_x + kγ̇L in the unwrapped frame.
//     - Particle granular temperature per unit mass θ = ⟨|v − u(y)|²⟩/3 [m²/s²] (average over
//       particles, unweighted) and in energy units T = ⟨m |v − u(y)|²⟩/3 [J], with u(y) the
//       instantaneous spatial average of the velocities (a linear profile fitted to the particles,
//       Sec. 2.1.3); θ about the imposed profile γ̇ (y − L/2) x̂ is reported beside it.
//     - Bond: the engine's bonded pair (surface gap below the capillary rupture distance, overlap
//       included). Agglomerate: a connected component of the bond graph (union-find).
//     - Agglomerate velocity: the centre-of-mass velocity of its members, computed in the
//       unwrapped frame (members joined across the sheared faces are unwrapped along bonds), and
//       its fluctuation C = V − u(Y) with Y the unwrapped centre-of-mass height.
//   Lees–Edwards convention: the image of the box at y + L is displaced by +offset in x (offset =
//     ∫γ̇ dt L, taken mod L); minimum image: k_y = round(dy/L), dx −= k_y·offset, dy −= k_y·L, then
//     x and z are wrapped normally.
//   Units: SI throughout (m, m/s, kg, s).
//   Observers only read a Snapshot; they never change the engine's state.
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace cohbench::dem {

using Vec3 = std::array<double, 3>;

/// What an observer sees of the engine at one sample. SI units.
struct Snapshot {
  double time_s = 0;                 ///< simulated time t [s]
  double box_length_m = 0;           ///< cubic box side L [m]
  double shear_rate_s = 0;           ///< current γ̇ [1/s] (x velocity sheared in y)
  double offset_m = 0;               ///< Lees–Edwards offset of the y+L image in x [m], in [0, L)
  std::vector<Vec3> position_m;      ///< wrapped positions r_p in [0, L)^3 [m]
  std::vector<Vec3> velocity_m_s;    ///< lab-frame velocities v_p [m/s]
  std::vector<double> mass_kg;       ///< m_p [kg]
  std::vector<double> radius_m;      ///< R_p [m]
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bonds;  ///< bonded pairs (p, q), p != q
  std::size_t size() const { return position_m.size(); }
};

/// Streaming velocity u_x(y) = γ̇ (y − L/2) [m/s] at height y [m] (box frame, y may be unwrapped).
inline double streaming_velocity_x(double shear_rate_s, double box_length_m, double y_m) {
  return shear_rate_s * (y_m - 0.5 * box_length_m);
}

/// Lees–Edwards minimum-image displacement r_a − r_b [m] (convention in the model card); calls the
/// engine's dem::minimum_image (one implementation). k_y: the y image shift of r_b (box units).
Vec3 le_minimum_image(const Vec3& ra, const Vec3& rb, double box_length_m, double offset_m, int* ky_out = nullptr);

/// True when key[p] is the same for every member p (members non-empty): the common "nothing
/// changed for this agglomerate" test of the per-sample observers.
template <class Key>
bool same_for_all(const std::vector<std::uint32_t>& members, const std::vector<Key>& key) {
  const Key k0 = key[members.front()];
  for (auto p : members)
    if (key[p] != k0) return false;
  return true;
}

/// Disjoint-set forest (union by size, path halving). Element ids 0..n-1.
class UnionFind {
 public:
  explicit UnionFind(std::size_t n = 0) { reset(n); }
  void reset(std::size_t n);
  std::uint32_t find(std::uint32_t a);
  /// Joins the sets of a and b; returns true if they were different.
  bool unite(std::uint32_t a, std::uint32_t b);
  std::size_t size() const { return parent_.size(); }

 private:
  std::vector<std::uint32_t> parent_, size_;
};

/// The agglomerates of one sample.
struct Agglomerates {
  /// component[p] = dense component index 0..count-1; components are numbered in order of their
  /// smallest member, so the labelling is a function of the partition only.
  std::vector<std::uint32_t> component;
  std::vector<std::vector<std::uint32_t>> members;  ///< members[c], ascending particle ids
  std::size_t count() const { return members.size(); }
};

/// Connected components of the bond graph over n particles (union-find). Bonds with an index
/// >= n are rejected with InvalidParameter.
Agglomerates find_agglomerates(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds);
/// The same into `out`, reusing its storage and the scratch forest `uf` (the per-sample path).
void find_agglomerates(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds,
                       Agglomerates& out, UnionFind& uf);

/// Persistent agglomerate labels. A component keeps the label of the previous-sample component
/// that gave it the largest number of members (ties: the smaller label); a label is given to
/// at most one component (the one inheriting most members); every other component gets a fresh
/// label. Labels are never reused.
class PersistentLabels {
 public:
  /// Returns label[c] for each component of `now`.
  const std::vector<std::uint64_t>& update(const Agglomerates& now);
  const std::vector<std::uint64_t>& labels() const { return labels_; }
  std::uint64_t next_label() const { return next_; }
  /// State for checkpoints.
  const std::vector<std::uint64_t>& particle_labels() const { return particle_label_; }
  void restore(std::vector<std::uint64_t> particle_labels, std::uint64_t next_label);

 private:
  std::vector<std::uint64_t> particle_label_;  // label of each particle's component at the last sample
  std::vector<std::uint64_t> labels_;
  std::uint64_t next_ = 0;
};

/// A streaming profile u(y) = (a + b (y − L/2), v_y, v_z) [m/s] about which fluctuations are taken.
struct StreamingProfile {
  double a_m_s = 0;    ///< x velocity at the box centre [m/s]
  double b_1_s = 0;    ///< shear rate du_x/dy [1/s]
  double vy_m_s = 0;   ///< uniform y velocity [m/s]
  double vz_m_s = 0;   ///< uniform z velocity [m/s]
  Vec3 at(double box_length_m, double y_m) const { return {a_m_s + b_1_s * (y_m - 0.5 * box_length_m), vy_m_s, vz_m_s}; }
};

/// The imposed profile u = γ̇ (y − L/2) x̂ (no drift).
StreamingProfile imposed_profile(const Snapshot& s);

/// The instantaneous spatial average of the particles' velocities, as a linear profile: u_x = a +
/// b (y − L/2) fitted by least squares to the v_x (Eigen QR), v_y and v_z their means. This is the
/// local mean of Sec. 2.1.3 ("instantaneous spatial average of velocities"); docs/conventions.md.
StreamingProfile measured_profile(const Snapshot& s);

/// Granular temperatures of one sample (docs/conventions.md "Granular temperature"): the paper's
/// θ is taken about the measured profile (measured_profile); θ about the imposed profile is kept
/// beside it (they differ by a drift the Lees–Edwards box does not damp, docs/theory-dem.md §5).
struct Temperatures {
  double theta_particle_m2_s2 = 0;   ///< θ = ⟨|v − u_meas(y)|²⟩/3 over particles [m²/s²] (the paper's)
  double T_particle_J = 0;           ///< T = ⟨m |v − u_meas(y)|²⟩/3 over particles [J]
  double theta_imposed_m2_s2 = 0;    ///< θ about the imposed profile γ̇ (y − L/2) x̂ [m²/s²]
  double T_imposed_J = 0;            ///< T about the imposed profile [J]
  /// θ_i over agglomerates of size i (centre-of-mass fluctuation about the measured profile),
  /// index i−1, i = 1..S; the last slot S collects nothing above S. count_by_size[i−1] = number
  /// of agglomerates of size i.
  std::vector<double> theta_by_size_m2_s2;
  std::vector<double> T_by_size_J;
  std::vector<double> theta_imposed_by_size_m2_s2;  ///< the same about the imposed profile
  std::vector<std::size_t> count_by_size;
  std::size_t particles_above_S = 0;  ///< particles in agglomerates larger than S
  /// θ about the measured profile (= theta_particle_m2_s2; kept under its earlier name) and the
  /// measured shear rate b [1/s].
  double theta_fit_m2_s2 = 0;
  double fitted_shear_rate_s = 0;
  double drift_x_m_s = 0;             ///< a: the measured profile's x velocity at the centre [m/s]
};

/// Least-squares linear streaming profile u_x = a + b (y − L/2) of the particles' x velocities
/// (Eigen QR), and θ about it (mean y and z velocities removed) [m/s], [1/s], [m²/s²].
void fitted_profile_temperature(const Snapshot& s, double& a_m_s, double& b_1_s, double& theta_m2_s2);

/// Particle-level θ and T about the imposed streaming profile [m²/s²], [J].
void particle_temperature(const Snapshot& s, double& theta_m2_s2, double& T_J);
/// Particle-level θ and T about a given profile [m²/s²], [J].
void particle_temperature(const Snapshot& s, const StreamingProfile& u, double& theta_m2_s2, double& T_J);

/// Agglomerate centre-of-mass fluctuation velocity C = V − u(Y) [m/s] for every component, with
/// members unwrapped along bonds (Lees–Edwards images included), about the imposed profile or a
/// given one. `agg` must come from s.bonds.
std::vector<Vec3> agglomerate_fluctuation_velocities(const Snapshot& s, const Agglomerates& agg);
std::vector<Vec3> agglomerate_fluctuation_velocities(const Snapshot& s, const Agglomerates& agg,
                                                     const StreamingProfile& u);

/// θ, T by size (sizes 1..max_size) and particle-level θ, T for one sample, about the measured
/// profile, and about the imposed one.
Temperatures measure_temperatures(const Snapshot& s, const Agglomerates& agg, int max_size);

}  // namespace cohbench::dem
