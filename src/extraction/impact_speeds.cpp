// cohbench extraction — the DEM's singlet-singlet impact speeds against Eq. (26) at the measured
// θ_1 (the distribution that Eqs. 18-19 assume). See ImpactSpeedComparison in continuum_inputs.h.
#include "extraction/continuum_inputs.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "core/validate.h"

namespace cohbench::extraction {

double ImpactSpeedComparison::dem_fraction_below(double v) const {
  double total = 0, below = 0;
  for (std::size_t k = 0; k < dem_pdf_s_m.size(); ++k) {
    const double mass = dem_pdf_s_m[k] * bin_m_s;
    total += mass;
    const double lo = static_cast<double>(k) * bin_m_s;
    if (v >= lo + bin_m_s)
      below += mass;
    else if (v > lo)
      below += mass * (v - lo) / bin_m_s;
  }
  return total > 0 ? below / total : NAN;
}

double ImpactSpeedComparison::eq26_fraction_below(double v) const {
  return -std::expm1(-v * v / (2.0 * sigma_m_s * sigma_m_s));  // [Kellogg2023, Eqs. (18), (26)]
}

std::vector<ImpactSpeedComparison> impact_speed_comparison(const std::vector<ReplicateStats>& reps,
                                                           int discard_intervals) {
  std::map<double, std::vector<const IntervalStats*>> by_rate;
  for (const auto& r : reps)
    for (std::size_t k = 0; k < r.intervals.size(); ++k) {
      const auto& iv = r.intervals[k];
      if (static_cast<int>(k) < discard_intervals || iv.impact_11_counts.empty()) continue;
      by_rate[iv.shear_rate_s].push_back(&iv);
    }
  std::vector<ImpactSpeedComparison> out;
  for (const auto& [rate, ivs] : by_rate) {
    ImpactSpeedComparison c;
    c.shear_rate_1_s = rate;
    c.bin_m_s = ivs.front()->impact_bin_m_s;
    std::size_t bins = 0;
    for (const auto* iv : ivs) {
      if (iv->impact_bin_m_s != c.bin_m_s)
        throw InvalidParameter("impact_speed_11.bin_width_m_s differs between replicates (" +
                               format_number(iv->impact_bin_m_s) + " vs " + format_number(c.bin_m_s) + " m/s)");
      bins = std::max(bins, iv->impact_11_counts.size());
    }
    std::vector<double> counts(bins, 0.0);
    double sEn = 0, sEnt = 0;
    for (const auto* iv : ivs) {
      for (std::size_t k = 0; k < iv->impact_11_counts.size(); ++k) counts[k] += iv->impact_11_counts[k];
      const double n1 = iv->number_density_m3.empty() ? 0.0 : iv->number_density_m3[0];
      const double th = iv->theta_by_size_m2_s2.empty() ? NAN : iv->theta_by_size_m2_s2[0];
      if (n1 > 0 && std::isfinite(th)) {
        sEn += iv->exposure_m3_s * n1;
        sEnt += iv->exposure_m3_s * n1 * th;
      }
    }
    for (double x : counts) c.collisions += x;
    if (!(c.collisions > 0) || !(sEn > 0)) continue;
    c.theta_1_m2_s2 = sEnt / sEn;
    c.sigma_m_s = std::sqrt(2.0 * c.theta_1_m2_s2);  // σ² = θ_1 + θ_1 (dof 3, Eq. 26)
    c.eq26_mean_m_s = c.sigma_m_s * std::sqrt(0.5 * M_PI);
    double m = 0;
    for (std::size_t k = 0; k < bins; ++k) {
      const double lo = static_cast<double>(k) * c.bin_m_s, hi = lo + c.bin_m_s;
      m += counts[k] * (lo + 0.5 * c.bin_m_s);
      c.dem_pdf_s_m.push_back(counts[k] / (c.collisions * c.bin_m_s));
      // bin average of f: (F(hi) - F(lo)) / bin, F = 1 - exp(-v^2 / 2 sigma^2)
      c.eq26_pdf_s_m.push_back((c.eq26_fraction_below(hi) - c.eq26_fraction_below(lo)) / c.bin_m_s);
    }
    c.dem_mean_m_s = m / c.collisions;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace cohbench::extraction
