#include "kinetic/radial_distribution.h"

#include <string>

#include "core/validate.h"

namespace cohbench::kinetic {

double carnahan_starling_g0(double phi) {
  require_in_range("phi", phi, Range::closed_open(0.0, 1.0));
  const double one_m = 1.0 - phi;
  return (1.0 - 0.5 * phi) / (one_m * one_m * one_m);  // [CarnahanStarling1969]
}

namespace {
void check_mixture(const std::vector<double>& d, const std::vector<double>& eps) {
  require(d.size() == eps.size() && !d.empty(), "Lebowitz g0 sizes", std::to_string(d.size()) + " vs " + std::to_string(eps.size()),
          "diameters and volume fractions must be non-empty and of equal length");
  double sum = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    require_in_range("d[" + std::to_string(k) + "]", d[k], Range::positive(), "m");
    require_in_range("eps[" + std::to_string(k) + "]", eps[k], Range::closed_open(0.0, 1.0));
    sum += eps[k];
  }
  require_in_range("sum of eps_k", sum, Range::closed_open(0.0, 1.0));
}

double lebowitz_unchecked(const std::vector<double>& d, double eps_g, double xi, std::size_t i, std::size_t j) {
  // [Kellogg2023, App. B]: g_ij = (d_j g_ii + d_i g_jj)/(2 d_ij), g_ii = 1/eps_g + 3 d_i xi/(2 eps_g^2),
  // eps_g = 1 - sum_k eps_k (ERRATA). Written in the equivalent symmetric form.
  return 1.0 / eps_g + 3.0 * d[i] * d[j] * xi / (eps_g * eps_g * (d[i] + d[j]));
}
}  // namespace

double lebowitz_g0(const std::vector<double>& d, const std::vector<double>& eps, int i, int j) {
  check_mixture(d, eps);
  const double n = static_cast<double>(d.size());
  require_in_range("size index i", i, Range::closed_open(0, n));
  require_in_range("size index j", j, Range::closed_open(0, n));
  double eps_s = 0, xi = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    eps_s += eps[k];
    xi += eps[k] / d[k];
  }
  return lebowitz_unchecked(d, 1.0 - eps_s, xi, static_cast<std::size_t>(i), static_cast<std::size_t>(j));
}

std::vector<std::vector<double>> lebowitz_g0_matrix(const std::vector<double>& d, const std::vector<double>& eps) {
  check_mixture(d, eps);
  double eps_s = 0, xi = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    eps_s += eps[k];
    xi += eps[k] / d[k];
  }
  std::vector<std::vector<double>> g(d.size(), std::vector<double>(d.size()));
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = 0; j < d.size(); ++j) g[i][j] = lebowitz_unchecked(d, 1.0 - eps_s, xi, i, j);
  return g;
}

}  // namespace cohbench::kinetic
