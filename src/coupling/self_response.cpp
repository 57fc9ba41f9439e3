// cohbench coupling — steady self-response of the coupled scheme (see self_response.h).
#include "coupling/self_response.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "core/validate.h"

namespace cohbench::coupling {

namespace {
double sinc(double x) { return x == 0.0 ? 1.0 : std::sin(x) / x; }
}  // namespace

SelfResponse::SelfResponse(const GridFilter& filter, const SelfResponseParams& p) : p_(p) {
  require_in_range("SelfResponseParams.viscosity_pa_s", p.viscosity_pa_s, Range::positive(), "Pa s");
  require_in_range("SelfResponseParams.density_kg_m3", p.density_kg_m3, Range::positive(), "kg/m^3");
  require_in_range("SelfResponseParams.gas_fraction", p.gas_fraction, Range::open_closed(0.0, 1.0), "-");
  require_in_range("SelfResponseParams.gas_share", p.gas_share, Range::closed(0.0, 1.0), "-");
  require_in_range("SelfResponseParams.max_slip_m_s", p.max_slip_m_s, Range::positive(), "m/s");
  require_in_range("SelfResponseParams.points", p.points, Range::at_least(2), "-");
  const double pi = constants::kPi;
  const auto& grid = filter.grid();
  const int n[3] = {grid.n(0), grid.n(1), grid.n(2)};
  const double h[3] = {grid.h(0), grid.h(1), grid.h(2)};
  const double vol = grid.length(0) * grid.length(1) * grid.length(2);
  std::array<std::vector<double>, 3> k1, t1, d1, c1;
  for (int a = 0; a < 3; ++a) {
    for (int m = 0; m < n[a]; ++m) {
      const int mm = m <= n[a] / 2 ? m : m - n[a];  // wavenumbers of the box's Brillouin zone
      const double k = 2.0 * pi * mm / grid.length(a);
      const double s = sinc(0.5 * k * h[a]);
      const double gh = filter.symbol(a, k);
      k1[static_cast<std::size_t>(a)].push_back(k);
      t1[static_cast<std::size_t>(a)].push_back(s * s * s * s * s * s * gh * gh);  // quadratic B-spline: sinc^3
      const double d = 2.0 * std::sin(0.5 * k * h[a]) / h[a];
      d1[static_cast<std::size_t>(a)].push_back(d * d);
      const double c = std::cos(0.5 * k * h[a]);
      c1[static_cast<std::size_t>(a)].push_back(c * c);
    }
  }
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int l = 0; l < n[2]; ++l) {
        if (i == 0 && j == 0 && l == 0) continue;  // the mean: the frame, not a disturbance
        const double w = t1[0][static_cast<std::size_t>(i)] * t1[1][static_cast<std::size_t>(j)] * t1[2][static_cast<std::size_t>(l)];
        if (w < 1e-300) continue;
        const double dd[3] = {d1[0][static_cast<std::size_t>(i)], d1[1][static_cast<std::size_t>(j)], d1[2][static_cast<std::size_t>(l)]};
        const double cc[3] = {c1[0][static_cast<std::size_t>(i)], c1[1][static_cast<std::size_t>(j)], c1[2][static_cast<std::size_t>(l)]};
        const double lam = dd[0] + dd[1] + dd[2];
        const double ky = k1[1][static_cast<std::size_t>(j)];
        lam_.push_back(lam);
        omega_.push_back(p.gas_share * std::sin(ky * h[1]) / h[1] + (1.0 - p.gas_share) * ky);
        for (int a = 0; a < 3; ++a) {
          amp_[static_cast<std::size_t>(a)].push_back(w * cc[a] * (1.0 - dd[a] / lam) / vol);
          kern_[static_cast<std::size_t>(a)].push_back(w * cc[a]);
        }
      }
  du_ = p.max_slip_m_s / (p.points - 1);
  table_.resize(static_cast<std::size_t>(p.points));
  for (int q = 0; q < p.points; ++q) table_[static_cast<std::size_t>(q)] = exact(q * du_);
}

std::array<double, 3> SelfResponse::exact(double u) const {
  const double e = p_.gas_fraction, mu = p_.viscosity_pa_s, rho = p_.density_kg_m3;
  const double nb = p_.screening ? p_.screening(u) : 0.0;
  std::array<double, 3> m{0.0, 0.0, 0.0};
  for (std::size_t q = 0; q < lam_.size(); ++q) {
    const double b = e * rho * u * omega_[q];
    for (int c = 0; c < 3; ++c) {
      const double a = e * mu * lam_[q] + nb * kern_[static_cast<std::size_t>(c)][q];
      m[static_cast<std::size_t>(c)] += amp_[static_cast<std::size_t>(c)][q] * a / (a * a + b * b);
    }
  }
  return m;
}

std::array<double, 3> SelfResponse::at(double u) const {
  u = std::abs(u);
  const double x = std::min(u / du_, static_cast<double>(table_.size() - 1));
  std::size_t k = static_cast<std::size_t>(x);
  if (k >= table_.size() - 1) k = table_.size() - 2;
  const double w = x - static_cast<double>(k);
  std::array<double, 3> m{};
  for (int c = 0; c < 3; ++c)
    m[static_cast<std::size_t>(c)] = table_[k][static_cast<std::size_t>(c)] +
                                     w * (table_[k + 1][static_cast<std::size_t>(c)] - table_[k][static_cast<std::size_t>(c)]);
  return m;
}

}  // namespace cohbench::coupling
