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

StreamingProfile imposed_profile(const Snapshot& s) {
  StreamingProfile u;
  u.b_1_s = s.shear_rate_s;  // u_x = γ̇ (y − L/2): a = 0
  return u;
}

StreamingProfile measured_profile(const Snapshot& s) {
  // Sec. 2.1.3: "the instantaneous spatial average of velocities", as a linear profile in y. Least
  // squares v_x ≈ a + b (y − L/2) through its 2×2 normal equations (one pass, no allocation; the
  // centred column keeps them well conditioned), solved by Eigen's LDLT.
  StreamingProfile u;
  const std::size_t n = s.size();
  if (n < 3) return imposed_profile(s);  // (no fit with fewer than three particles)
  double sy = 0, syy = 0, sv = 0, syv = 0, my = 0, mz = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const double y = s.position_m[p][1] - 0.5 * s.box_length_m, vx = s.velocity_m_s[p][0];
    sy += y;
    syy += y * y;
    sv += vx;
    syv += y * vx;
    my += s.velocity_m_s[p][1];
    mz += s.velocity_m_s[p][2];
  }
  Eigen::Matrix2d AtA;
  AtA << static_cast<double>(n), sy, sy, syy;
  const Eigen::Vector2d c = AtA.ldlt().solve(Eigen::Vector2d(sv, syv));
  u.a_m_s = c(0);
  u.b_1_s = c(1);
  u.vy_m_s = my / static_cast<double>(n);
  u.vz_m_s = mz / static_cast<double>(n);
  return u;
}

void particle_temperature(const Snapshot& s, const StreamingProfile& u, double& theta, double& T) {
  const std::size_t n = s.size();
  double sum_c2 = 0, sum_mc2 = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const auto& v = s.velocity_m_s[p];
    const double cx = v[0] - u.a_m_s - u.b_1_s * (s.position_m[p][1] - 0.5 * s.box_length_m);
    const double cy = v[1] - u.vy_m_s, cz = v[2] - u.vz_m_s;
    const double c2 = cx * cx + cy * cy + cz * cz;
    sum_c2 += c2;
    sum_mc2 += s.mass_kg[p] * c2;
  }
  theta = n > 0 ? sum_c2 / (3.0 * static_cast<double>(n)) : 0.0;  // θ = <C·C>/3
  T = n > 0 ? sum_mc2 / (3.0 * static_cast<double>(n)) : 0.0;     // T = <m C·C>/3
}

void particle_temperature(const Snapshot& s, double& theta, double& T) {
  particle_temperature(s, imposed_profile(s), theta, T);
}

void fitted_profile_temperature(const Snapshot& s, double& a, double& b, double& theta) {
  a = b = theta = 0;
  if (s.size() < 3) return;
  const StreamingProfile u = measured_profile(s);
  a = u.a_m_s;
  b = u.b_1_s;
  double T = 0;
  particle_temperature(s, u, theta, T);
}

namespace {
/// Centre-of-mass velocity V (unwrapped frame) and height Y of every agglomerate.
void agglomerate_centres(const Snapshot& s, const Agglomerates& agg, std::vector<Vec3>& V_out,
                         std::vector<double>& Y_out) {
  const std::size_t n = s.size();
  const double L = s.box_length_m;
  V_out.resize(agg.count());
  Y_out.resize(agg.count());
  bool all_singlets = true;
  for (std::size_t c = 0; c < agg.count(); ++c) {
    const auto& mem = agg.members[c];
    if (mem.size() == 1) {  // a singlet: its own velocity and height (the common case)
      V_out[c] = s.velocity_m_s[mem.front()];
      Y_out[c] = s.position_m[mem.front()][1];
    } else {
      all_singlets = false;
    }
  }
  if (all_singlets) return;
  // Bond adjacency (CSR), for unwrapping the members of multi-particle agglomerates.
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
  for (std::size_t c = 0; c < agg.count(); ++c) {
    const auto& mem = agg.members[c];
    if (mem.size() == 1) continue;
    const auto root = mem.front();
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
    for (auto p : mem) {
      const double m = s.mass_kg[p];
      M += m;
      Y += m * unwrapped[p][1];
      V[0] += m * vx_unwrapped[p];
      V[1] += m * s.velocity_m_s[p][1];
      V[2] += m * s.velocity_m_s[p][2];
    }
    for (auto& x : V) x /= M;
    V_out[c] = V;
    Y_out[c] = Y / M;
  }
}

Vec3 fluctuation(const Vec3& V, double Y, const StreamingProfile& u, double L) {
  const Vec3 m = u.at(L, Y);
  return {V[0] - m[0], V[1] - m[1], V[2] - m[2]};
}
}  // namespace

std::vector<Vec3> agglomerate_fluctuation_velocities(const Snapshot& s, const Agglomerates& agg,
                                                     const StreamingProfile& u) {
  std::vector<Vec3> V;
  std::vector<double> Y;
  agglomerate_centres(s, agg, V, Y);
  std::vector<Vec3> out(agg.count());
  for (std::size_t c = 0; c < agg.count(); ++c) out[c] = fluctuation(V[c], Y[c], u, s.box_length_m);
  return out;
}

std::vector<Vec3> agglomerate_fluctuation_velocities(const Snapshot& s, const Agglomerates& agg) {
  return agglomerate_fluctuation_velocities(s, agg, imposed_profile(s));
}

Temperatures measure_temperatures(const Snapshot& s, const Agglomerates& agg, int max_size) {
  Temperatures t;
  const StreamingProfile meas = measured_profile(s), imp = imposed_profile(s);
  {  // both frames in one pass: the paper's (Sec. 2.1.3) and the imposed one
    const std::size_t n = s.size();
    const double half = 0.5 * s.box_length_m;
    double c2m = 0, mc2m = 0, c2i = 0, mc2i = 0;
    for (std::size_t p = 0; p < n; ++p) {
      const auto& v = s.velocity_m_s[p];
      const double y = s.position_m[p][1] - half, m = s.mass_kg[p];
      const double cx = v[0] - meas.a_m_s - meas.b_1_s * y, cy = v[1] - meas.vy_m_s, cz = v[2] - meas.vz_m_s;
      const double ix = v[0] - imp.b_1_s * y;
      const double a2 = cx * cx + cy * cy + cz * cz, i2 = ix * ix + v[1] * v[1] + v[2] * v[2];
      c2m += a2;
      mc2m += m * a2;
      c2i += i2;
      mc2i += m * i2;
    }
    const double k = n > 0 ? 1.0 / (3.0 * static_cast<double>(n)) : 0.0;  // θ = <C·C>/3, T = <m C·C>/3
    t.theta_particle_m2_s2 = c2m * k;
    t.T_particle_J = mc2m * k;
    t.theta_imposed_m2_s2 = c2i * k;
    t.T_imposed_J = mc2i * k;
  }
  t.theta_fit_m2_s2 = t.theta_particle_m2_s2;
  t.fitted_shear_rate_s = meas.b_1_s;
  t.drift_x_m_s = meas.a_m_s;
  const auto S = static_cast<std::size_t>(max_size);
  t.theta_by_size_m2_s2.assign(S, 0.0);
  t.T_by_size_J.assign(S, 0.0);
  t.theta_imposed_by_size_m2_s2.assign(S, 0.0);
  t.count_by_size.assign(S, 0);
  std::vector<Vec3> V;
  std::vector<double> Y;
  agglomerate_centres(s, agg, V, Y);
  auto sq = [](const Vec3& c) { return c[0] * c[0] + c[1] * c[1] + c[2] * c[2]; };
  for (std::size_t c = 0; c < agg.count(); ++c) {
    const std::size_t size = agg.members[c].size();
    if (size > S) {
      t.particles_above_S += size;
      continue;
    }
    double M = 0;
    for (auto p : agg.members[c]) M += s.mass_kg[p];
    const double c2 = sq(fluctuation(V[c], Y[c], meas, s.box_length_m));
    t.theta_by_size_m2_s2[size - 1] += c2 / 3.0;
    t.T_by_size_J[size - 1] += M * c2 / 3.0;
    t.theta_imposed_by_size_m2_s2[size - 1] += sq(fluctuation(V[c], Y[c], imp, s.box_length_m)) / 3.0;
    ++t.count_by_size[size - 1];
  }
  for (std::size_t i = 0; i < S; ++i) {
    if (t.count_by_size[i] == 0) {
      t.theta_by_size_m2_s2[i] = t.T_by_size_J[i] = t.theta_imposed_by_size_m2_s2[i] = std::nan("");
    } else {
      const double k = static_cast<double>(t.count_by_size[i]);
      t.theta_by_size_m2_s2[i] /= k;
      t.T_by_size_J[i] /= k;
      t.theta_imposed_by_size_m2_s2[i] /= k;
    }
  }
  return t;
}

}  // namespace cohbench::dem
