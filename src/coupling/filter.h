// cohbench coupling — the particle <-> grid transfer of the DEM riser: cloud-in-cell stencils plus
// a periodic Gaussian filter, built so that gathering is the exact transpose of depositing.
//
// Model card
//   Name: two-way coupling kernel of the CFD-DEM riser (Kellogg et al. 2023, Sec. 2.2.3: the
//     solids fraction of Eq. 30 and the drag reaction of Eq. 31 on the gas grid; the gas velocity
//     and pressure gradient at the particles of Eq. 29).
//   Operators (docs/theory-riser-dem.md, "Coupling kernel"): T is the triangular-shaped-cloud
//     stencil (the quadratic B-spline, 3 x 3 x 3 cell centres) of a particle, G the separable periodic
//     discrete Gaussian filter of standard deviation sigma (weights exp(-m^2 h^2 / (2 sigma^2)),
//     |m| <= ceil(3 sigma / h), normalised to sum 1 per axis: a symmetric circulant, so G^T = G
//     and every column sums to 1), A_cf the face-to-cell average, A_fc = A_cf^T the cell-to-face
//     average. Deposit of a per-particle quantity q: G T^T q / V_cell; gather of a cell field f:
//     T G f. Face fields (gas velocity, pressure gradient) are gathered as T G A_cf u and face
//     sources deposited as A_fc G T^T F / V_cell, so that
//       sum over faces of the deposited source x V_cell = sum of the particle forces (momentum),
//       sum over cells of the deposited solids fraction x V_cell = sum of particle volumes,
//       <gathered u, F> = <u, deposited F> V_cell (the drag work seen by both phases agrees),
//     each to round-off (tests/coupling_test.cpp).
//   Why a filter: with cells of 2 d a particle fills 6.5 % of its cell; deposited into one cell
//     it would see phi ~ 0.065 and a gas that it has slowed itself (V-RDEM-001: without the
//     correction a lone particle settles 1.9 % fast). The filter spreads it over ~(2.5 sigma)^3;
//     what remains of its own disturbance is removed by the self-response correction (self_response.h).
//   Translation invariance: a quadratic B-spline reproduces the zeroth, first and second moments
//     exactly wherever the particle sits (Strang-Fix), so the spread of the combined kernel is
//     sigma^2 + h^2/4 per axis at every position; cloud-in-cell would give sigma^2 + f(1-f) h^2
//     (f the fractional position) and a self-weight that varies by 20 % across a cell
//     (measured, tests/coupling_test.cpp). What remains varies at the fourth moment: 0.46 % in the
//     self-weight at sigma = 1.5 h (measured).
//   Units: SI (m, m^3); fields are per unit volume where stated.
#pragma once
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "gas/grid.h"

namespace cohbench::coupling {

/// Periodic separable discrete Gaussian filter on one grid (any lattice: cells or faces share the
/// index layout, and the filter is translation invariant).
class GridFilter {
 public:
  /// sigma_m >= 0 [m]; 0 = identity. Throws InvalidParameter if negative or not finite.
  GridFilter(const gas::PeriodicGrid& grid, double sigma_m);
  double sigma() const { return sigma_; }
  const gas::PeriodicGrid& grid() const { return *grid_; }
  int half_width(int axis) const { return static_cast<int>(w_[static_cast<std::size_t>(axis)].size()) - 1; }
  /// Applies G in place (grid.size() values).
  void apply(std::vector<double>& field) const;
  /// The 1-D kernel's symbol sum_m g_m cos(k m h_a) at wavenumber k [1/m] on axis a.
  double symbol(int axis, double k_1_m) const;
  /// The circulant entry G_a(offset) on axis a, offset taken modulo n_a (periodic images summed).
  double entry(int axis, int offset) const;
  /// The same for G^2 (the filter applied twice: what a gathered deposit sees).
  double entry2(int axis, int offset) const;

 private:
  const gas::PeriodicGrid* grid_;
  double sigma_;
  std::array<std::vector<double>, 3> w_;  // w_[a][m], m = 0..M (symmetric)
  std::array<std::vector<double>, 3> circ_, circ2_;  // circ_[a][m], m = 0..n_a-1; circ2_ = circ_ * circ_
  // the nonzero entries of circ_ in increasing offset: offset_[a][t] and its weight coef_[a][t]
  std::array<std::vector<int>, 3> offset_;
  std::array<std::vector<double>, 3> coef_;
  mutable std::vector<double> out_;  // the pass's output, swapped with the field
  mutable std::vector<double> halo_;  // a line or x-y slab, twice over (apply's periodic wrap)
  mutable std::vector<const double*> src_;  // the taps' source pointers of one pass
};

/// The per-particle stencils of one configuration and the transfer operators built on them.
class Transfer {
 public:
  /// 27 cell-centre indices and quadratic B-spline weights (sum 1) of one particle.
  struct Stencil {
    std::array<std::size_t, 27> index{};
    std::array<double, 27> weight{};
    std::array<std::array<double, 3>, 3> axis_weight{};  ///< [axis][0..2]: the 1-D factors
  };
  /// The stencil of a point [m] (any point; periodic).
  Stencil stencil(double x, double y, double z) const;

  Transfer(const gas::PeriodicGrid& grid, double sigma_m);
  const gas::PeriodicGrid& grid() const { return *grid_; }
  const GridFilter& filter() const { return filter_; }

  /// Quadratic B-spline stencils (cell-centre lattice) of n particles at x, y, z [m].
  void set_positions(const double* x, const double* y, const double* z, std::size_t n);
  std::size_t particles() const { return st_.size(); }

  /// field = G T^T q / V_cell (q per particle; field per unit volume). Overwrites field.
  void deposit(const std::vector<double>& q, std::vector<double>& field) const;
  /// out_i = (T G f)_i (f a cell field). Overwrites out (resized). The same as filter_cells then
  /// interpolate, bit for bit.
  void gather(const std::vector<double>& f, std::vector<double>& out) const;
  /// Face field u (one axis) -> per particle: T G A_cf u (filter_faces then interpolate).
  void gather_face(const std::vector<double>& u_face, int axis, std::vector<double>& out) const;
  /// The two halves of a gather, for a field gathered at several sets of positions (the riser's
  /// coupling intervals within one gas step): g = G f (f a cell field) and g = G A_cf u (u a face
  /// field of one axis), overwriting g; then out_i = (T g)_i at the current positions.
  void filter_cells(const std::vector<double>& f, std::vector<double>& g) const;
  void filter_faces(const std::vector<double>& u_face, int axis, std::vector<double>& g) const;
  void interpolate(const std::vector<double>& g, std::vector<double>& out) const;
  /// Per-particle force component F [N] -> face source [N/m^3]: A_fc G T^T F / V_cell; adds to s.
  void deposit_face(const std::vector<double>& f, int axis, std::vector<double>& s) const;
  /// sum_c (T^T e_i)_c (G T^T e_i)_c / V_cell for each particle [1/m^3]: the particle's own
  /// contribution to its gathered deposit (phi_self = V_p times this). Overwrites out.
  void self_weight(std::vector<double>& out) const;

 private:
  const gas::PeriodicGrid* grid_;
  GridFilter filter_;
  std::vector<Stencil> st_;
  std::array<std::array<double, 5>, 3> g2_{};  // G^2 entries at offsets -2..2 per axis
  mutable std::vector<double> work_, work2_;
};

}  // namespace cohbench::coupling
