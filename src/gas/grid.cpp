// cohbench gas — periodic MAC grid (see grid.h).
#include "gas/grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/validate.h"

namespace cohbench::gas {

namespace {
const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }
}  // namespace

Location face_location(int axis) {
  switch (axis) {
    case 0: return Location::FaceX;
    case 1: return Location::FaceY;
    case 2: return Location::FaceZ;
    default: throw InvalidParameter("gas::face_location: axis = " + std::to_string(axis) + ", must be 0, 1 or 2");
  }
}

void validate(const GridSpec& g) {
  for (int a = 0; a < 3; ++a) {
    const auto s = static_cast<std::size_t>(a);
    require_in_range(std::string("GridSpec.length_m.") + axis_name(a), g.length_m[s], Range::positive(), "m");
    require_in_range(std::string("GridSpec.cells.") + axis_name(a), g.cells[s], Range::closed(kMinCells, kMaxCells), "");
  }
}

GridSpec grid_for_box(const std::array<double, 3>& length_m, double cell_size_m) {
  require_in_range("grid_for_box.cell_size_m", cell_size_m, Range::positive(), "m");
  GridSpec g;
  g.length_m = length_m;
  for (std::size_t a = 0; a < 3; ++a) {
    require_in_range(std::string("grid_for_box.length_m.") + axis_name(static_cast<int>(a)), length_m[a], Range::positive(), "m");
    const double n = std::round(length_m[a] / cell_size_m);
    require_in_range(std::string("grid_for_box: cells along ") + axis_name(static_cast<int>(a)) + " (L/cell_size)", n,
                     Range::closed(0, kMaxCells), "");
    g.cells[a] = std::max(kMinCells, static_cast<int>(n));
  }
  validate(g);
  return g;
}

PeriodicGrid::PeriodicGrid(const GridSpec& spec) : spec_(spec) {
  validate(spec_);
  for (std::size_t a = 0; a < 3; ++a) h_[a] = spec_.length_m[a] / spec_.cells[a];
  size_ = static_cast<std::size_t>(spec_.cells[0]) * static_cast<std::size_t>(spec_.cells[1]) *
          static_cast<std::size_t>(spec_.cells[2]);
  for (int a = 0; a < 3; ++a) {
    auto& pl = plus_[static_cast<std::size_t>(a)];
    auto& mi = minus_[static_cast<std::size_t>(a)];
    pl.resize(size_);
    mi.resize(size_);
    for (std::size_t c = 0; c < size_; ++c) {
      pl[c] = neighbour(c, a, 1);
      mi[c] = neighbour(c, a, -1);
    }
  }
}

std::array<int, 3> PeriodicGrid::ijk(std::size_t c) const {
  const auto nx = static_cast<std::size_t>(spec_.cells[0]), ny = static_cast<std::size_t>(spec_.cells[1]);
  return {static_cast<int>(c % nx), static_cast<int>((c / nx) % ny), static_cast<int>(c / (nx * ny))};
}

std::size_t PeriodicGrid::neighbour(std::size_t c, int axis, int offset) const {
  auto p = ijk(c);
  const int n = spec_.cells[static_cast<std::size_t>(axis)];
  int& q = p[static_cast<std::size_t>(axis)];
  q = (q + offset % n + n) % n;
  return index(p[0], p[1], p[2]);
}

Vec3 PeriodicGrid::node_position(std::size_t c, Location loc) const {
  const auto p = ijk(c);
  Vec3 x{};
  for (std::size_t a = 0; a < 3; ++a) {
    const bool on_face = (loc == Location::FaceX && a == 0) || (loc == Location::FaceY && a == 1) ||
                         (loc == Location::FaceZ && a == 2);
    x[a] = (p[a] + (on_face ? 0.0 : 0.5)) * h_[a];
  }
  return x;
}

Vec3 PeriodicGrid::wrap(const Vec3& x_m) const {
  Vec3 w{};
  for (std::size_t a = 0; a < 3; ++a) {
    const double L = spec_.length_m[a];
    double v = std::fmod(x_m[a], L);
    if (v < 0) v += L;
    if (v >= L) v -= L;  // fmod of a tiny negative number plus L can round to L
    w[a] = v;
  }
  return w;
}

Stencil PeriodicGrid::stencil(const Vec3& x_m, Location loc) const {
  const Vec3 x = wrap(x_m);
  std::array<int, 3> lo{};
  std::array<double, 3> f{};
  for (std::size_t a = 0; a < 3; ++a) {
    const bool on_face = (loc == Location::FaceX && a == 0) || (loc == Location::FaceY && a == 1) ||
                         (loc == Location::FaceZ && a == 2);
    // Node m of this lattice sits at (m + off) h; s is the point's coordinate in node units.
    const double s = x[a] / h_[a] - (on_face ? 0.0 : 0.5);
    const double fl = std::floor(s);
    f[a] = s - fl;
    const int n = spec_.cells[a];
    lo[a] = ((static_cast<int>(fl) % n) + n) % n;  // s in [-0.5, n): fl = -1 wraps to n - 1
  }
  Stencil st;
  int m = 0;
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di, ++m) {
        const int i = (lo[0] + di) % spec_.cells[0], j = (lo[1] + dj) % spec_.cells[1], k = (lo[2] + dk) % spec_.cells[2];
        st.index[static_cast<std::size_t>(m)] = index(i, j, k);
        st.weight[static_cast<std::size_t>(m)] =
            (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
      }
  return st;
}

double PeriodicGrid::interpolate(const double* field, Location loc, const Vec3& x_m) const {
  const Stencil st = stencil(x_m, loc);
  double v = 0;
  for (std::size_t m = 0; m < 8; ++m) v += st.weight[m] * field[st.index[m]];
  return v;
}

}  // namespace cohbench::gas
