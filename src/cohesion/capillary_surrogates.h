// cohbench cohesion — fast surrogates of the capillary force F(D) for the DEM pair loop.
//
// MODEL CARD
//   Model:       a tabulated/fitted stand-in for the exact bridge force of capillary_bridge.h,
//                built once from it, with the same plateau (Eq. 3) and rupture cut-off.
//   References:  [Kellogg2023, Sec. 2.1.2] (the paper fitted a 5th-order polynomial to F(D));
//                [Trefethen2013] (Chebyshev interpolation, Clenshaw evaluation).
//   Kinds (scene key `cohesion.surrogate`):
//     polynomial5    — the paper's choice: least-squares polynomial of degree 5 in D on
//                      [D_min, D_r] (Eigen QR on 200 equally spaced samples; evaluated in the
//                      scaled variable t = (2D − D_min − D_r)/(D_r − D_min), the same polynomial
//                      space as monomials in D, but well conditioned). It cannot follow the
//                      √(D_r − D) fall of F at rupture: its error is measured, not hidden.
//     sqrt-chebyshev — Chebyshev interpolant of G(s) = F(D_r − s²) in s = √(D_r − D) ∈
//                      [0, √(D_r − D_min)], degree `cohesion.surrogate_order`. G is analytic in s
//                      (β − β_r is analytic in s at the fold of D(β)), so the error falls
//                      geometrically with the degree. Cost: one sqrt + `order` fused multiply-adds.
//     exact          — calls CapillaryBridge::force (a root solve per call; reference only).
//   The default is sqrt-chebyshev: see benchmarks/results/particle_capillary_surrogates.md for
//     the measured max relative error on [D_min, D_r], cohesive-energy error and ns/eval.
//   Sign convention and units: as capillary_bridge.h (F ≥ 0 attractive, D = surface separation,
//     SI).
//
// HOW THE DEM CALLS THIS:
//   // setup (once per run; the exact model is solved here):
//   const auto table = cohesion::CapillaryForceTable::from_scene(scene);   // or ::build(...)
//   const double d_cut = table.rupture_distance();  // neighbour-list cut-off beyond contact [m]
//   // pair loop (inline, no allocation, no virtual call; D = |r_ij| − R_i − R_j, may be < 0):
//   const double f_coh = table.force(D);            // [N] ≥ 0, ATTRACTIVE: on i along −n_ij
//   Total normal force on i along +n_ij: contact::HertzPair::normal_force(δ = −D, v_n) − f_coh.
//   table.enabled() is false when cohesion.enabled = false or the bridge ruptures below D_min
//   (then force() returns 0 everywhere).
#pragma once
#include <cmath>
#include <memory>
#include <string_view>
#include <vector>

#include "cohesion/capillary_bridge.h"

namespace cohbench::scene {
class Scene;
}

namespace cohbench::cohesion {

enum class SurrogateKind { Exact, Polynomial5, SqrtChebyshev };
SurrogateKind parse_surrogate_kind(std::string_view name);  ///< "exact" | "polynomial5" | "sqrt-chebyshev"
const char* surrogate_kind_name(SurrogateKind k);

/// Degree of the paper's polynomial fit.  [Kellogg2023, Sec. 2.1.2]
inline constexpr int kPaperPolynomialDegree = 5;
/// Samples of the least-squares fit (equally spaced in D, ends included).
inline constexpr int kPolynomialFitSamples = 200;
/// Default Chebyshev degree of sqrt-chebyshev (see the benchmark table for error vs degree).
inline constexpr int kDefaultChebyshevOrder = 12;

/// F(D) for the DEM: plateau below D_min, zero beyond D_r, a surrogate in between.
class CapillaryForceTable {
 public:
  CapillaryForceTable() = default;  ///< disabled: force() = 0

  /// Builds the surrogate `kind` from the exact model. order: Chebyshev degree (sqrt-chebyshev,
  /// in [2, 64]); ignored by the other kinds.  Throws InvalidParameter on a bad order.
  static CapillaryForceTable build(std::shared_ptr<const CapillaryBridge> exact, SurrogateKind kind,
                                   int order = kDefaultChebyshevOrder);
  /// From a scene: cohesion.enabled, cohesion.surrogate, cohesion.surrogate_order and the
  /// CapillaryParams keys (capillary_params()).
  static CapillaryForceTable from_scene(const scene::Scene& s);

  bool enabled() const { return enabled_; }
  SurrogateKind kind() const { return kind_; }
  int order() const { return static_cast<int>(coef_.size()) - 1; }
  double min_separation() const { return d_min_; }      ///< D_min [m]
  double rupture_distance() const { return d_rup_; }    ///< D_r [m] (0 if disabled)
  double plateau_force() const { return f_min_; }       ///< F(D_min) of this surrogate [N]
  const CapillaryBridge* exact() const { return exact_.get(); }

  /// Attractive force magnitude [N] at surface separation D [m] (any real D; NaN → 0).
  /// [Kellogg2023, Eqs. (2)-(3) via the surrogate]
  double force(double separation) const {
    if (!(separation <= d_rup_) || !enabled_) return 0.0;  // ruptured
    if (separation <= d_min_) return f_min_;               // Eq. (3) plateau
    return eval_inside(separation);
  }
  /// The surrogate on [D_min, D_r] without the plateau/cut-off logic [N].
  double eval_inside(double separation) const {
    switch (kind_) {
      case SurrogateKind::Polynomial5: {
        const double t = (separation - mid_) * inv_half_;
        double acc = coef_.back();
        for (int k = static_cast<int>(coef_.size()) - 2; k >= 0; --k) acc = acc * t + coef_[k];  // Horner
        return acc;
      }
      case SurrogateKind::SqrtChebyshev: {
        const double s = std::sqrt(std::max(0.0, d_rup_ - separation));  // clamp: rounding at D = D_r
        const double y = 2.0 * s * inv_smax_ - 1.0;
        double b1 = 0, b2 = 0;  // Clenshaw
        for (int k = static_cast<int>(coef_.size()) - 1; k >= 1; --k) {
          const double b0 = 2.0 * y * b1 - b2 + coef_[k];
          b2 = b1;
          b1 = b0;
        }
        return y * b1 - b2 + coef_[0];
      }
      case SurrogateKind::Exact:
      default:
        return exact_->force(separation);
    }
  }
  /// ∫_{D_min}^{D_r} F dD of the surrogate [J] (GSL QAG, with D = D_r − u²).
  double cohesive_energy() const;

 private:
  bool enabled_ = false;
  SurrogateKind kind_ = SurrogateKind::SqrtChebyshev;
  std::shared_ptr<const CapillaryBridge> exact_;
  std::vector<double> coef_;  ///< monomial (in t) or Chebyshev (in y) coefficients
  double d_min_ = 0, d_rup_ = 0, f_min_ = 0;
  double mid_ = 0, inv_half_ = 0, inv_smax_ = 0;
};

}  // namespace cohbench::cohesion
