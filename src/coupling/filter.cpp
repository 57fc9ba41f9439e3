// cohbench coupling — cloud-in-cell + Gaussian transfer (see filter.h for the model card).
#include "coupling/filter.h"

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
      if (c[static_cast<std::size_t>(m)] != 0.0) nz_[static_cast<std::size_t>(a)].emplace_back(m, c[static_cast<std::size_t>(m)]);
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

void GridFilter::apply(std::vector<double>& f) const {
  if (sigma_ == 0.0) return;
  // out(i) = sum over the circulant's nonzero offsets m, in their stored order, of c_m f(i + m mod n):
  // the loops run over i innermost (contiguous, so the compiler vectorises them) and every output
  // is the same sequence of additions in every layout, so the result does not depend on how the
  // loops are arranged.
  const int n[3] = {grid_->n(0), grid_->n(1), grid_->n(2)};
  const std::size_t total = grid_->size();
  out_.resize(total);
  double* dst_all = out_.data();
  // x: lines of nx contiguous values; the offset m splits each line into i < nx - m and the wrap
  {
    const int na = n[0];
    for (std::size_t base = 0; base < total; base += static_cast<std::size_t>(na)) {
      const double* src = f.data() + base;
      double* dst = dst_all + base;
      for (int i = 0; i < na; ++i) dst[i] = 0.0;
      for (const auto& [m, cm] : nz_[0]) {
        const int split = na - m;
        for (int i = 0; i < split; ++i) dst[i] += cm * src[i + m];
        for (int i = split; i < na; ++i) dst[i] += cm * src[i + m - na];
      }
    }
    f.swap(out_);
  }
  // y and z: each output plane of `stride` values (the axes below) is a sum of whole input planes
  for (int a = 1; a < 3; ++a) {
    const int na = n[a];
    const std::size_t stride = a == 1 ? static_cast<std::size_t>(n[0]) : static_cast<std::size_t>(n[0]) * n[1];
    const std::size_t block = stride * static_cast<std::size_t>(na);
    dst_all = out_.data();
    for (std::size_t base = 0; base < total; base += block)
      for (int i = 0; i < na; ++i) {
        double* dst = dst_all + base + static_cast<std::size_t>(i) * stride;
        for (std::size_t l = 0; l < stride; ++l) dst[l] = 0.0;
        for (const auto& [m, cm] : nz_[static_cast<std::size_t>(a)]) {
          int k = i + m;
          if (k >= na) k -= na;
          const double* src = f.data() + base + static_cast<std::size_t>(k) * stride;
          for (std::size_t l = 0; l < stride; ++l) dst[l] += cm * src[l];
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

void Transfer::gather(const std::vector<double>& f, std::vector<double>& out) const {
  work_ = f;
  filter_.apply(work_);
  out.resize(st_.size());
  for (std::size_t i = 0; i < st_.size(); ++i) {
    double s = 0.0;
    for (int k = 0; k < 27; ++k) s += st_[i].weight[static_cast<std::size_t>(k)] * work_[st_[i].index[static_cast<std::size_t>(k)]];
    out[i] = s;
  }
}

void Transfer::gather_face(const std::vector<double>& u, int axis, std::vector<double>& out) const {
  // A_cf: the cell value is the mean of its lower face (index c) and upper face (the lower face
  // of the cell above, plus(c, axis)).
  work2_.resize(grid_->size());
  for (std::size_t c = 0; c < grid_->size(); ++c) work2_[c] = 0.5 * (u[c] + u[grid_->plus(c, axis)]);
  gather(work2_, out);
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
