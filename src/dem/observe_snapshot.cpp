// cohbench dem — observers: minimum image, union-find, agglomerates, temperatures.
// Definitions and references: observe_snapshot.h.
#include "dem/observe_snapshot.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "core/error.h"
#include "dem/system.h"

namespace cohbench::dem {

Vec3 le_minimum_image(const Vec3& ra, const Vec3& rb, double L, double offset, int* ky_out) {
  int shift = 0;  // the engine's one implementation (src/dem/system.h): shift of rb's image in y
  const Vec3 d = minimum_image(ra, rb, L, offset, shift);
  if (ky_out != nullptr) *ky_out = shift;
  return d;
}

void UnionFind::reset(std::size_t n) {
  parent_.resize(n);
  size_.assign(n, 1);
  for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
}

std::uint32_t UnionFind::find(std::uint32_t a) {
  while (parent_[a] != a) {
    parent_[a] = parent_[parent_[a]];  // path halving
    a = parent_[a];
  }
  return a;
}

bool UnionFind::unite(std::uint32_t a, std::uint32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (size_[a] < size_[b]) std::swap(a, b);
  parent_[b] = a;
  size_[a] += size_[b];
  return true;
}

Agglomerates find_agglomerates(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds) {
  Agglomerates a;
  UnionFind uf;
  find_agglomerates(n, bonds, a, uf);
  return a;
}

void find_agglomerates(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& bonds,
                       Agglomerates& a, UnionFind& uf) {
  uf.reset(n);
  for (const auto& [p, q] : bonds) {
    if (p >= n || q >= n)
      throw InvalidParameter("bond (" + std::to_string(p) + ", " + std::to_string(q) +
                             "): particle index must be < " + std::to_string(n));
    uf.unite(p, q);
  }
  // Two passes so that `a`'s member lists keep their storage from sample to sample (no per-sample
  // allocation of one vector per agglomerate, which dominated the observer's cost).
  a.component.assign(n, 0);
  constexpr std::uint32_t kUnset = 0xffffffffu;
  std::vector<std::uint32_t> root_to_comp(n, kUnset);
  std::uint32_t count = 0;
  for (std::uint32_t p = 0; p < n; ++p) {  // ascending p: components numbered by smallest member
    const std::uint32_t r = uf.find(p);
    if (root_to_comp[r] == kUnset) root_to_comp[r] = count++;
    a.component[p] = root_to_comp[r];
  }
  a.members.resize(count);
  for (auto& m : a.members) m.clear();
  for (std::uint32_t p = 0; p < n; ++p) a.members[a.component[p]].push_back(p);
}

const std::vector<std::uint64_t>& PersistentLabels::update(const Agglomerates& now) {
  const std::size_t n = now.component.size();
  const std::size_t nc = now.count();
  labels_.assign(nc, 0);
  if (particle_label_.size() != n) {  // first sample: fresh labels in component order
    particle_label_.assign(n, 0);
    for (std::size_t c = 0; c < nc; ++c) labels_[c] = next_++;
  } else {
    // For each component, the old label contributing most members (ties: smaller label).
    std::vector<std::pair<std::uint64_t, std::size_t>> best(nc, {0, 0});
    std::vector<std::uint64_t> labs;
    for (std::size_t c = 0; c < nc; ++c) {
      const auto& mem = now.members[c];
      if (same_for_all(mem, particle_label_)) {  // the common case (no merge or split since the last sample)
        best[c] = {particle_label_[mem.front()], mem.size()};
        continue;
      }
      labs.clear();
      for (auto p : mem) labs.push_back(particle_label_[p]);
      std::sort(labs.begin(), labs.end());
      for (std::size_t k = 0; k < labs.size();) {  // runs of equal labels, ascending: first max wins
        std::size_t e = k;
        while (e < labs.size() && labs[e] == labs[k]) ++e;
        if (e - k > best[c].second) best[c] = {labs[k], e - k};
        k = e;
      }
    }
    // An old label goes to the component inheriting most of its members (ties: smaller component).
    std::vector<std::pair<std::uint64_t, std::size_t>> owner;  // (label, component), sorted by label
    owner.reserve(nc);
    for (std::size_t c = 0; c < nc; ++c) owner.emplace_back(best[c].first, c);
    std::sort(owner.begin(), owner.end());
    std::vector<bool> has(nc, false);
    for (std::size_t k = 0; k < owner.size();) {
      std::size_t e = k, win = owner[k].second;  // ascending c within a label: strict > keeps the smaller
      for (; e < owner.size() && owner[e].first == owner[k].first; ++e)
        if (best[owner[e].second].second > best[win].second) win = owner[e].second;
      labels_[win] = owner[k].first;
      has[win] = true;
      k = e;
    }
    for (std::size_t c = 0; c < nc; ++c)
      if (!has[c]) labels_[c] = next_++;
  }
  for (std::size_t c = 0; c < nc; ++c)
    for (auto p : now.members[c]) particle_label_[p] = labels_[c];
  return labels_;
}

void PersistentLabels::restore(std::vector<std::uint64_t> particle_labels, std::uint64_t next_label) {
  particle_label_ = std::move(particle_labels);
  next_ = next_label;
  labels_.clear();
}

void particle_temperature(const Snapshot& s, double& theta, double& T) {
  const std::size_t n = s.size();
  double sum_c2 = 0, sum_mc2 = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const auto& v = s.velocity_m_s[p];
    const double cx = v[0] - streaming_velocity_x(s.shear_rate_s, s.box_length_m, s.position_m[p][1]);
    const double c2 = cx * cx + v[1] * v[1] + v[2] * v[2];
    sum_c2 += c2;
    sum_mc2 += s.mass_kg[p] * c2;
  }
  theta = n > 0 ? sum_c2 / (3.0 * static_cast<double>(n)) : 0.0;  // θ = <C·C>/3
  T = n > 0 ? sum_mc2 / (3.0 * static_cast<double>(n)) : 0.0;     // T = <m C·C>/3
}

void fitted_profile_temperature(const Snapshot& s, double& a, double& b, double& theta) {
  const auto n = static_cast<Eigen::Index>(s.size());
  a = b = theta = 0;
  if (n < 3) return;
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd vx(n);
  double my = 0, mz = 0;
  for (Eigen::Index p = 0; p < n; ++p) {
    A(p, 0) = 1.0;
    A(p, 1) = s.position_m[p][1] - 0.5 * s.box_length_m;
    vx(p) = s.velocity_m_s[p][0];
    my += s.velocity_m_s[p][1];
    mz += s.velocity_m_s[p][2];
  }
  my /= static_cast<double>(n);
  mz /= static_cast<double>(n);
  const Eigen::Vector2d c = A.colPivHouseholderQr().solve(vx);  // least squares
  a = c(0);
  b = c(1);
  double sum = 0;
  for (Eigen::Index p = 0; p < n; ++p) {
    const double cx = vx(p) - a - b * A(p, 1);
    const double cy = s.velocity_m_s[p][1] - my, cz = s.velocity_m_s[p][2] - mz;
    sum += cx * cx + cy * cy + cz * cz;
  }
  theta = sum / (3.0 * static_cast<double>(n));
}

std::vector<Vec3> agglomerate_fluctuation_velocities(const Snapshot& s, const Agglomerates& agg) {
  const std::size_t n = s.size();
  const double L = s.box_length_m;
  // Bond adjacency (CSR).
  std::vector<std::uint32_t> start(n + 1, 0), adj;
  for (const auto& [p, q] : s.bonds) {
    ++start[p + 1];
    ++start[q + 1];
  }
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  adj.resize(start[n]);
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const auto& [p, q] : s.bonds) {
    adj[fill[p]++] = q;
    adj[fill[q]++] = p;
  }
  std::vector<Vec3> unwrapped(n);
  std::vector<double> vx_unwrapped(n);
  std::vector<bool> seen(n, false);
  std::vector<std::uint32_t> stack;
  std::vector<Vec3> out(agg.count());
  for (std::size_t c = 0; c < agg.count(); ++c) {
    const auto root = agg.members[c].front();
    unwrapped[root] = s.position_m[root];
    vx_unwrapped[root] = s.velocity_m_s[root][0];
    seen[root] = true;
    stack.assign(1, root);
    while (!stack.empty()) {
      const auto p = stack.back();
      stack.pop_back();
      for (auto k = start[p]; k < start[p + 1]; ++k) {
        const auto q = adj[k];
        if (seen[q]) continue;
        seen[q] = true;
        const Vec3 d = le_minimum_image(s.position_m[q], s.position_m[p], L, s.offset_m);
        for (int a = 0; a < 3; ++a) unwrapped[q][a] = unwrapped[p][a] + d[a];
        // q sits ky boxes up from its wrapped copy: in the unwrapped frame it moves ky γ̇ L faster in x.
        const double ky = std::nearbyint((unwrapped[q][1] - s.position_m[q][1]) / L);
        vx_unwrapped[q] = s.velocity_m_s[q][0] + ky * s.shear_rate_s * L;
        stack.push_back(q);
      }
    }
    double M = 0, Y = 0;
    Vec3 V{0, 0, 0};
    for (auto p : agg.members[c]) {
      const double m = s.mass_kg[p];
      M += m;
      Y += m * unwrapped[p][1];
      V[0] += m * vx_unwrapped[p];
      V[1] += m * s.velocity_m_s[p][1];
      V[2] += m * s.velocity_m_s[p][2];
    }
    Y /= M;
    for (auto& x : V) x /= M;
    out[c] = {V[0] - streaming_velocity_x(s.shear_rate_s, L, Y), V[1], V[2]};
  }
  return out;
}

Temperatures measure_temperatures(const Snapshot& s, const Agglomerates& agg, int max_size) {
  Temperatures t;
  particle_temperature(s, t.theta_particle_m2_s2, t.T_particle_J);
  double a_fit = 0;
  fitted_profile_temperature(s, a_fit, t.fitted_shear_rate_s, t.theta_fit_m2_s2);
  const auto S = static_cast<std::size_t>(max_size);
  t.theta_by_size_m2_s2.assign(S, 0.0);
  t.T_by_size_J.assign(S, 0.0);
  t.count_by_size.assign(S, 0);
  const auto C = agglomerate_fluctuation_velocities(s, agg);
  for (std::size_t c = 0; c < agg.count(); ++c) {
    const std::size_t size = agg.members[c].size();
    if (size > S) {
      t.particles_above_S += size;
      continue;
    }
    double M = 0;
    for (auto p : agg.members[c]) M += s.mass_kg[p];
    const double c2 = C[c][0] * C[c][0] + C[c][1] * C[c][1] + C[c][2] * C[c][2];
    t.theta_by_size_m2_s2[size - 1] += c2 / 3.0;
    t.T_by_size_J[size - 1] += M * c2 / 3.0;
    ++t.count_by_size[size - 1];
  }
  for (std::size_t i = 0; i < S; ++i) {
    if (t.count_by_size[i] == 0) {
      t.theta_by_size_m2_s2[i] = std::nan("");
      t.T_by_size_J[i] = std::nan("");
    } else {
      t.theta_by_size_m2_s2[i] /= static_cast<double>(t.count_by_size[i]);
      t.T_by_size_J[i] /= static_cast<double>(t.count_by_size[i]);
    }
  }
  return t;
}

}  // namespace cohbench::dem
