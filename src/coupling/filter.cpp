// cohbench coupling — cloud-in-cell + Gaussian transfer (see filter.h for the model card).
#include "coupling/filter.h"

#include <algorithm>
#include <cmath>

#include "core/validate.h"

namespace cohbench::coupling {

GridFilter::GridFilter(const gas::PeriodicGrid& grid, double sigma_m) : grid_(&grid), sigma_(sigma_m) {
  require_in_range("coupling filter width sigma", sigma_m, Range::non_negative(), "m");
  for (int a = 0; a < 3; ++a) {
    const double h = grid.h(a);
    auto& w = w_[static_cast<std::size_t>(a)];
    if (sigma_m == 0.0) {
      w = {1.0};
    } else {
      const int m_max = static_cast<int>(std::ceil(3.0 * sigma_m / h));
      w.resize(static_cast<std::size_t>(m_max) + 1);
      double sum = 0.0;
      for (int m = 0; m <= m_max; ++m) {
        w[static_cast<std::size_t>(m)] = std::exp(-0.5 * (m * h) * (m * h) / (sigma_m * sigma_m));
        sum += (m == 0 ? 1.0 : 2.0) * w[static_cast<std::size_t>(m)];
      }
      for (auto& v : w) v /= sum;
    }
    const int n = grid.n(a);
    auto& c = circ_[static_cast<std::size_t>(a)];
    c.assign(static_cast<std::size_t>(n), 0.0);
    const int m_max = static_cast<int>(w.size()) - 1;
    for (int m = -m_max; m <= m_max; ++m)
      c[static_cast<std::size_t>(((m % n) + n) % n)] += w[static_cast<std::size_t>(std::abs(m))];
    auto& c2 = circ2_[static_cast<std::size_t>(a)];
    c2.assign(static_cast<std::size_t>(n), 0.0);
    for (int p = 0; p < n; ++p)
      for (int q = 0; q < n; ++q) c2[static_cast<std::size_t>((p + q) % n)] += c[static_cast<std::size_t>(p)] * c[static_cast<std::size_t>(q)];
    for (int m = 0; m < n; ++m)  // the nonzero circulant offsets (all of them when the kernel wraps the box)
      if (c[static_cast<std::size_t>(m)] != 0.0) {
        offset_[static_cast<std::size_t>(a)].push_back(m);
        coef_[static_cast<std::size_t>(a)].push_back(c[static_cast<std::size_t>(m)]);
      }
  }
}

double GridFilter::entry(int axis, int offset) const {
  const auto& c = circ_[static_cast<std::size_t>(axis)];
  const int n = static_cast<int>(c.size());
  return c[static_cast<std::size_t>(((offset % n) + n) % n)];
}

double GridFilter::entry2(int axis, int offset) const {
  const auto& c = circ2_[static_cast<std::size_t>(axis)];
  const int n = static_cast<int>(c.size());
  return c[static_cast<std::size_t>(((offset % n) + n) % n)];
}

double GridFilter::symbol(int axis, double k) const {
  const auto& w = w_[static_cast<std::size_t>(axis)];
  const double h = grid_->h(axis);
  double s = w[0];
  for (std::size_t m = 1; m < w.size(); ++m) s += 2.0 * w[m] * std::cos(k * static_cast<double>(m) * h);
  return s;
}

namespace {
// dst[l] = (((0 + c_0 s_0[l]) + c_1 s_1[l]) + ...) + c_{nt-1} s_{nt-1}[l] for l < len: for every
// output the same additions in the same order as adding one tap at a time over the whole of dst,
// with the taps taken four per pass, so that dst is read and written a quarter as often (the loop
// is memory-bound). dst must not overlap a source.
void sum_taps(double* __restrict dst, const double* const* src, const double* c, std::size_t nt, std::size_t len) {
  for (std::size_t l = 0; l < len; ++l) dst[l] = 0.0;
  std::size_t t = 0;
  for (; t + 4 <= nt; t += 4) {
    const double *__restrict s0 = src[t], *__restrict s1 = src[t + 1], *__restrict s2 = src[t + 2],
                 *__restrict s3 = src[t + 3];
    const double c0 = c[t], c1 = c[t + 1], c2 = c[t + 2], c3 = c[t + 3];
    for (std::size_t l = 0; l < len; ++l) {
      double v = dst[l];
      v += c0 * s0[l];
      v += c1 * s1[l];
      v += c2 * s2[l];
      v += c3 * s3[l];
      dst[l] = v;
    }
  }
  for (; t < nt; ++t) {
    const double* __restrict s0 = src[t];
    const double c0 = c[t];
    for (std::size_t l = 0; l < len; ++l) dst[l] += c0 * s0[l];
  }
}
}  // namespace

void GridFilter::apply(std::vector<double>& f) const {
  if (sigma_ == 0.0) return;
  // out(i) = sum over the circulant's nonzero offsets m, in their stored order, of c_m f(i + m mod n),
  // one axis after the other. Every output is that sequence of additions whatever the loop layout
  // (sum_taps), so the result does not depend on it. The periodic wrap of x and y is taken by a
  // halo copy (the line or the x-y slab twice over: index i + m < 2n needs no test), which makes
  // the inner loops run over whole lines or slabs; z takes whole planes.
  const int n[3] = {grid_->n(0), grid_->n(1), grid_->n(2)};
  const std::size_t total = grid_->size();
  out_.resize(total);
  const std::size_t nx = static_cast<std::size_t>(n[0]), slab = nx * static_cast<std::size_t>(n[1]);
  halo_.resize(2 * slab);
  for (int a = 0; a < 3; ++a) {
    const auto& taps = offset_[static_cast<std::size_t>(a)];
    const auto& coef = coef_[static_cast<std::size_t>(a)];
    src_.resize(taps.size());
    const double* in = f.data();
    double* out = out_.data();
    double* halo = halo_.data();
    if (a < 2) {
      // x: lines of nx values; y: slabs of nx * ny values, the taps shifted by whole lines
      const std::size_t len = a == 0 ? nx : slab, shift = a == 0 ? 1 : nx;
      for (std::size_t base = 0; base < total; base += len) {
        std::copy(in + base, in + base + len, halo);
        std::copy(in + base, in + base + len, halo + len);
        for (std::size_t t = 0; t < taps.size(); ++t) src_[t] = halo + static_cast<std::size_t>(taps[t]) * shift;
        sum_taps(out + base, src_.data(), coef.data(), taps.size(), len);
      }
    } else {
      const int nz = n[2];
      for (int i = 0; i < nz; ++i) {
        for (std::size_t t = 0; t < taps.size(); ++t) {
          int k = i + taps[t];
          if (k >= nz) k -= nz;
          src_[t] = in + static_cast<std::size_t>(k) * slab;
        }
        sum_taps(out + static_cast<std::size_t>(i) * slab, src_.data(), coef.data(), taps.size(), slab);
      }
    }
    f.swap(out_);
  }
}

Transfer::Transfer(const gas::PeriodicGrid& grid, double sigma_m) : grid_(&grid), filter_(grid, sigma_m) {
  for (int a = 0; a < 3; ++a)
    for (int m = -2; m <= 2; ++m) g2_[static_cast<std::size_t>(a)][static_cast<std::size_t>(m + 2)] = filter_.entry2(a, m);
}

Transfer::Stencil Transfer::stencil(double x, double y, double z) const {
  Stencil s;
  const double p[3] = {x, y, z};
  int base[3];
  double w[3][3];
  for (int a = 0; a < 3; ++a) {
    const int n = grid_->n(a);
    const double u = p[a] / grid_->h(a) - 0.5;  // in units of cells from the first centre
    const double i0 = std::floor(u + 0.5);      // nearest centre
    const double d = u - i0;                    // in [-1/2, 1/2)
    w[a][0] = 0.5 * (0.5 - d) * (0.5 - d);      // quadratic B-spline
    w[a][1] = 0.75 - d * d;
    w[a][2] = 0.5 * (0.5 + d) * (0.5 + d);
    long b = static_cast<long>(i0) - 1;
    b %= n;
    if (b < 0) b += n;
    base[a] = static_cast<int>(b);
  }
  for (int a = 0; a < 3; ++a)
    for (int q = 0; q < 3; ++q) s.axis_weight[static_cast<std::size_t>(a)][static_cast<std::size_t>(q)] = w[a][q];
  int k = 0;
  for (int c = 0; c < 3; ++c)
    for (int bj = 0; bj < 3; ++bj)
      for (int ai = 0; ai < 3; ++ai, ++k) {
        const int i = (base[0] + ai) % grid_->n(0), j = (base[1] + bj) % grid_->n(1), l = (base[2] + c) % grid_->n(2);
        s.index[static_cast<std::size_t>(k)] = grid_->index(i, j, l);
        s.weight[static_cast<std::size_t>(k)] = w[0][ai] * w[1][bj] * w[2][c];
      }
  return s;
}

void Transfer::set_positions(const double* x, const double* y, const double* z, std::size_t n) {
  st_.resize(n);
  for (std::size_t i = 0; i < n; ++i) st_[i] = stencil(x[i], y[i], z[i]);
}

void Transfer::deposit(const std::vector<double>& q, std::vector<double>& field) const {
  field.assign(grid_->size(), 0.0);
  const double inv_v = 1.0 / grid_->cell_volume();
  for (std::size_t i = 0; i < st_.size(); ++i)
    for (int k = 0; k < 27; ++k) field[st_[i].index[static_cast<std::size_t>(k)]] += q[i] * st_[i].weight[static_cast<std::size_t>(k)] * inv_v;
  filter_.apply(field);
}

void Transfer::filter_cells(const std::vector<double>& f, std::vector<double>& g) const {
  g = f;
  filter_.apply(g);
}

void Transfer::filter_faces(const std::vector<double>& u, int axis, std::vector<double>& g) const {
  // A_cf: the cell value is the mean of its lower face (index c) and upper face (the lower face
  // of the cell above, plus(c, axis)).
  g.resize(grid_->size());
  for (std::size_t c = 0; c < grid_->size(); ++c) g[c] = 0.5 * (u[c] + u[grid_->plus(c, axis)]);
  filter_.apply(g);
}

void Transfer::interpolate(const std::vector<double>& g, std::vector<double>& out) const {
  out.resize(st_.size());
  for (std::size_t i = 0; i < st_.size(); ++i) {
    double s = 0.0;
    for (int k = 0; k < 27; ++k) s += st_[i].weight[static_cast<std::size_t>(k)] * g[st_[i].index[static_cast<std::size_t>(k)]];
    out[i] = s;
  }
}

void Transfer::gather(const std::vector<double>& f, std::vector<double>& out) const {
  filter_cells(f, work_);
  interpolate(work_, out);
}

void Transfer::gather_face(const std::vector<double>& u, int axis, std::vector<double>& out) const {
  filter_faces(u, axis, work_);
  interpolate(work_, out);
}

void Transfer::deposit_face(const std::vector<double>& f, int axis, std::vector<double>& s) const {
  deposit(f, work2_);
  // A_fc = A_cf^T: the a-face c lies between cells c and minus(c, a).
  for (std::size_t c = 0; c < grid_->size(); ++c) s[c] += 0.5 * (work2_[c] + work2_[grid_->minus(c, axis)]);
}

void Transfer::self_weight(std::vector<double>& out) const {
  out.resize(st_.size());
  const double inv_v = 1.0 / grid_->cell_volume();
  for (std::size_t i = 0; i < st_.size(); ++i) {
    // Stencil and filter are separable: sum_{k,l} w_k w_l G2(k - l) = prod over axes of
    // sum_{p,q} w_a[p] w_a[q] G2_a(p - q), offsets -2..2 only.
    const auto& s = st_[i];
    double prod = inv_v;
    for (int a = 0; a < 3; ++a) {
      const auto& w = s.axis_weight[static_cast<std::size_t>(a)];
      double sa = 0.0;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) sa += w[static_cast<std::size_t>(p)] * w[static_cast<std::size_t>(q)] * g2_[static_cast<std::size_t>(a)][static_cast<std::size_t>(p - q + 2)];
      prod *= sa;
    }
    out[i] = prod;
  }
}

}  // namespace cohbench::coupling
