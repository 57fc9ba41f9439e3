// cohbench gas — the fully periodic staggered (MAC) grid of the riser's gas phase.
//
// Model card
//   Name: periodic Eulerian grid for the gas of the DEM riser (Kellogg et al. 2023, Sec. 2.2.1 and
//     2.2.3, Eqs. 30-31, Table 3: box W x H x W, cell size dx = 2 d_1), staggered as in the
//     marker-and-cell method [Harlow1965].
//   References: [Kellogg2023] Sec. 2.2.1, Table 3; [Harlow1965].
//   Layout: nx x ny x nz cells of size hx x hy x hz [m] on the box [0, Lx) x [0, Ly) x [0, Lz),
//     periodic in every direction. Cell (i, j, k) has its centre at ((i+1/2) hx, (j+1/2) hy,
//     (k+1/2) hz): eps_g, pressure and d(eps_g)/dt live there. The a-face of cell (i, j, k) is its
//     LOWER face normal to axis a (a = 0: x at i hx, 1: y at j hy, 2: z at k hz); the a-component
//     of the gas velocity and of the momentum source live there. Every field is one array of
//     nx*ny*nz values indexed by cell(i, j, k) = i + nx (j + ny k) (faces share their cell's index).
//   Kernel: trilinear (cloud-in-cell) interpolation between the 8 nodes of one staggered lattice,
//     periodic: a point is wrapped into the box and node indices are taken modulo n, so the
//     interpolant is continuous everywhere, across the periodic faces included. The same stencil
//     (indices and weights, summing to 1) is what a coupling must use to deposit onto that lattice.
//   Units: SI, lengths in metres.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

namespace cohbench::gas {

using Vec3 = std::array<double, 3>;  ///< (x, y, z) components [SI unit of the quantity]

/// Where the nodes of a field sit in a cell: the cell centre or one of the three lower faces.
enum class Location { Centre, FaceX, FaceY, FaceZ };
/// The face location normal to axis a (0, 1, 2).
Location face_location(int axis);

/// Box and cell counts. Lengths [m] > 0, counts >= kMinCells.
struct GridSpec {
  std::array<double, 3> length_m{};  ///< Lx, Ly, Lz [m], > 0 (riser: W, H, W; Table 3)
  std::array<int, 3> cells{};        ///< nx, ny, nz [-], in [kMinCells, kMaxCells]
};
inline constexpr int kMinCells = 3;      ///< the central stencils reach one cell either side
inline constexpr int kMaxCells = 4096;   ///< keeps nx*ny*nz and indices in range
void validate(const GridSpec& g);        // throws InvalidParameter

/// The grid for a box of the given lengths with cells as close as possible to cell_size_m:
/// n_a = max(kMinCells, round(L_a / cell_size_m)); the actual cell size is L_a / n_a (riser:
/// 0.3234375 cm x 1.4375 cm x 0.3234375 cm with 128 um gives 25 x 112 x 25 cells).
/// [Kellogg2023, Table 3] (dx/d_1 = 2)
GridSpec grid_for_box(const std::array<double, 3>& length_m, double cell_size_m);

/// Eight node indices and trilinear weights (sum 1) of one lattice around a point.
struct Stencil {
  std::array<std::size_t, 8> index{};
  std::array<double, 8> weight{};
};

/// Index arithmetic, geometry and the periodic trilinear kernel of one grid.
class PeriodicGrid {
 public:
  explicit PeriodicGrid(const GridSpec& spec);  // validates

  const GridSpec& spec() const { return spec_; }
  int n(int axis) const { return spec_.cells[static_cast<std::size_t>(axis)]; }
  double h(int axis) const { return h_[static_cast<std::size_t>(axis)]; }   ///< cell size [m]
  double length(int axis) const { return spec_.length_m[static_cast<std::size_t>(axis)]; }  ///< [m]
  std::size_t size() const { return size_; }              ///< number of cells (= faces per axis)
  double cell_volume() const { return h_[0] * h_[1] * h_[2]; }  ///< [m^3]

  std::size_t index(int i, int j, int k) const {  ///< i, j, k already in [0, n)
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(spec_.cells[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(spec_.cells[1]) * static_cast<std::size_t>(k));
  }
  /// Index of the cell at (i, j, k) + offset along axis, periodic (offset in [-n, n]).
  std::size_t neighbour(std::size_t c, int axis, int offset) const;
  /// The neighbours at +1 and -1 along axis (tabulated, for the stencil loops).
  std::size_t plus(std::size_t c, int axis) const { return plus_[static_cast<std::size_t>(axis)][c]; }
  std::size_t minus(std::size_t c, int axis) const { return minus_[static_cast<std::size_t>(axis)][c]; }
  std::array<int, 3> ijk(std::size_t c) const;
  /// Calls f(c, up, down) for every cell c in index order, with up[a] / down[a] the index offsets
  /// of its periodic neighbours along axis a (plus(c, a) = c + up[a], minus(c, a) = c + down[a]).
  /// Computed from (i, j, k) in registers: the stencil loops' fast path (no table loads). Each
  /// x-line is walked as its first cell, its interior (x offsets +1 and -1, loop-invariant, so that
  /// the compiler can vectorise the kernel) and its last cell; every cell sees the same offsets,
  /// hence the same arithmetic, in any split.
  template <class F>
  void for_each_cell(F&& f) const {
    const int nx = spec_.cells[0], ny = spec_.cells[1], nz = spec_.cells[2];
    const std::ptrdiff_t sy = nx, sz = static_cast<std::ptrdiff_t>(nx) * ny;
    std::size_t c = 0;
    std::array<std::ptrdiff_t, 3> up{}, down{};
    for (int k = 0; k < nz; ++k) {
      up[2] = k + 1 < nz ? sz : -(nz - 1) * sz;
      down[2] = k > 0 ? -sz : (nz - 1) * sz;
      for (int j = 0; j < ny; ++j) {
        up[1] = j + 1 < ny ? sy : -(ny - 1) * sy;
        down[1] = j > 0 ? -sy : (ny - 1) * sy;
        // i = 0 (nx >= kMinCells = 3, so the interior is never empty)
        up[0] = 1;
        down[0] = nx - 1;
        f(c, up, down);
        ++c;
        const std::array<std::ptrdiff_t, 3> iu{1, up[1], up[2]}, id{-1, down[1], down[2]};
        // a signed index from the line's start: GCC 12 vectorises this form, not "c < end"
        const std::ptrdiff_t c0 = static_cast<std::ptrdiff_t>(c), m = nx - 2;
        for (std::ptrdiff_t i = 0; i < m; ++i) f(static_cast<std::size_t>(c0 + i), iu, id);
        c += static_cast<std::size_t>(m);
        up[0] = -(nx - 1);  // i = nx - 1
        down[0] = -1;
        f(c, up, down);
        ++c;
      }
    }
  }

  /// Position [m] of node c of a lattice.
  Vec3 node_position(std::size_t c, Location loc) const;
  /// The point wrapped into [0, L_a) on every axis.
  Vec3 wrap(const Vec3& x_m) const;
  /// Trilinear stencil of the lattice loc around x_m (any point; wrapped periodically).
  Stencil stencil(const Vec3& x_m, Location loc) const;
  /// Trilinear interpolation of a field stored on lattice loc at the point x_m.
  double interpolate(const double* field, Location loc, const Vec3& x_m) const;

 private:
  GridSpec spec_;
  std::array<double, 3> h_{};
  std::size_t size_ = 0;
  std::array<std::vector<std::size_t>, 3> plus_, minus_;
};

}  // namespace cohbench::gas
