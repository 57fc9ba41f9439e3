// cohbench cohesion — capillary (liquid) bridge force between asperity tips, exact solution.
//
// MODEL CARD
//   Model:       pendular bridge at an asperity contact in equilibrium with humid air (Kelvin
//                equation), toroidal meniscus, force = surface tension on the neck + Laplace
//                pressure over the neck area.  [Kellogg2023, Eqs. (2)-(7), Table 1, Table 2];
//                [LaMarche2017] (ref. [51] of the paper: asperity radius r_s, Table 1 values).
//   Equations (as implemented, SI):
//     Δp_l = −ρ̄_l R_g T ln(RH)                                       (4)
//     Δp_l = σ (1/a1 − 1/a2)                                          (5)
//     a1 = R_o [ (1 + D/(2 r_s)) sec β − 1 ]                           (6)
//     a2 = R_o [ (1 + D/(2 r_s)) tan β − (1 + D/(2 r_s)) sec β + 1 ]   (7)
//     F  = 2π a2 σ + π a2² Δp_l            for D_min < D ≤ D_r          (2)
//     F  = F(D_min)                        for D ≤ D_min (overlap too)  (3)
//     F  = 0                               for D > D_r  (bridge ruptured)
//     r_s = λ_s² / (32 k1 rms_s)                                        (Table 2)
//   Reading of R (ERRATA): R_o = r_s, the asperity radius (default, `cohesion.radius_reading =
//     asperity`). `particle` sets R_o = particle radius outside the brackets (r_s stays inside):
//     a labelled comparison only — the bridge then ruptures below D_min and there is no cohesion.
//   Solution method: for fixed β, Eq. (5) with (6)-(7) is a quadratic in x = D/(2 r_s)
//     (derivation and the cancellation-free coefficients in docs/theory-capillary.md); its smaller
//     root is the physical one (a1 > 0, a2 > 0). D(β) rises from 0⁻ to a maximum D_r (rupture,
//     found with a GSL Brent minimiser) and falls again; for D_min ≤ D < D_r the physical
//     geometry is the large-β branch β > β_r, found with a GSL Brent root finder.
//   Cohesive energy W = ∫_{D_min}^{D_r} F dD by GSL QAG after the substitution D = D_r − u²,
//     which removes the √(D_r − D) behaviour of F at rupture (the integrand 2u F(D_r − u²) is
//     smooth in u).
//   Sign convention: F ≥ 0 is the magnitude of an ATTRACTIVE force: on body i it acts along −n_ij
//     (n_ij from j to i). D = |r_ij| − R_i − R_j is the surface separation (D = −δ).
//   Validity (validate()): RH in [kRelativeHumidityMin, kRelativeHumidityMax]; all other inputs
//     positive and finite; the solved meniscus must have a1, a2 > 0 and β < π/2. See
//     docs/theory-capillary.md for why these bounds.
//   Units: SI (m, N, J, Pa, K, mol).
//
// HOW THE DEM CALLS THIS: not directly in the pair loop (each exact evaluation is a root solve,
//   ~µs). Build a cohesion::CapillaryForceTable (capillary_surrogates.h) once from this model and
//   call its inline force(D) per pair per step.
#pragma once
#include <string_view>

namespace cohbench::scene {
class Scene;
}

namespace cohbench::cohesion {

/// Which radius multiplies the brackets of Eqs. (6)-(7) (ERRATA: the asperity radius).
enum class RadiusReading { Asperity, Particle };
RadiusReading parse_radius_reading(std::string_view name);  ///< "asperity" | "particle"
const char* radius_reading_name(RadiusReading r);

/// Validity bounds on the relative humidity (see docs/theory-capillary.md): below 1e-6 the
/// Kelvin radius falls far below a molecular size and the quadratic's coefficients approach
/// the limits of double precision; above 0.99 the Kelvin radius exceeds ~5% of the asperity
/// radius, where the bridge is no longer a small meniscus at an asperity tip.
inline constexpr double kRelativeHumidityMin = 1e-6;
inline constexpr double kRelativeHumidityMax = 0.99;

/// Inputs of Eqs. (2)-(7). SI units. Defaults are the paper's Table 1.
struct CapillaryParams {
  double surface_tension = 72e-3;        ///< σ [N/m], > 0
  double relative_humidity = 0.1;        ///< RH [-], [kRelativeHumidityMin, kRelativeHumidityMax]
  double temperature = 300.0;            ///< T [K], > 0
  double liquid_molar_density = 5.56e4;  ///< ρ̄_l [mol/m³], > 0
  double gas_constant = 8.314;           ///< R_g [J/(mol K)], > 0
  double asperity_wavelength = 369e-9;   ///< λ_s [m], > 0
  double asperity_rms = 2.411e-9;        ///< rms_s [m], > 0
  double asperity_constant = 1.817;      ///< k1 [-], > 0
  double min_separation = 0.15e-9;       ///< D_min [m], > 0
  double particle_radius = 32e-6;        ///< R_p [m], > 0 (used only by RadiusReading::Particle)
  RadiusReading radius_reading = RadiusReading::Asperity;
};
/// Reads the cohesion.* keys and particle.diameter of a scene, then validate().
CapillaryParams capillary_params(const scene::Scene& s);
/// Throws InvalidParameter "CapillaryParams.<field> = <value>: must be in <range> <unit>".
void validate(const CapillaryParams& p);

/// r_s = λ_s² / (32 k1 rms_s) [m].  [Kellogg2023, Table 2]
double asperity_radius(const CapillaryParams& p);
/// Δp_l = −ρ̄_l R_g T ln(RH) [Pa] (> 0 for RH < 1).  [Kellogg2023, Eq. (4)]
double laplace_pressure(const CapillaryParams& p);
/// σ/Δp_l [m], the Kelvin radius.  [Kellogg2023, Eqs. (4)-(5)]
double kelvin_radius(const CapillaryParams& p);

/// One solved meniscus.
struct BridgeGeometry {
  double beta = 0;        ///< β, half-filling angle [rad]
  double separation = 0;  ///< D [m]
  double a1 = 0;          ///< meniscus curvature radius [m]  (Eq. 6)
  double a2 = 0;          ///< neck radius ("bridge thickness") [m]  (Eq. 7)
  double force = 0;       ///< F = 2π a2 σ + π a2² Δp_l [N], attractive  (Eq. 2)
};

/// The exact model: rupture geometry solved once at construction; force(D) solves β each call.
class CapillaryBridge {
 public:
  /// Validates p and solves the rupture geometry. Throws InvalidParameter / NumericalFailure.
  explicit CapillaryBridge(const CapillaryParams& p);

  const CapillaryParams& params() const { return p_; }
  double laplace_pressure() const { return dp_; }     ///< Δp_l [Pa]  (Eq. 4)
  double asperity_radius() const { return rs_; }      ///< r_s [m]  (Table 2)
  double outer_radius() const { return ro_; }         ///< R_o multiplying Eqs. (6)-(7) [m]
  double min_separation() const { return p_.min_separation; }  ///< D_min [m]
  /// D_r, the largest separation at which a meniscus exists (maximum of D(β)) [m].
  double rupture_distance() const { return rupture_.separation; }
  const BridgeGeometry& rupture_geometry() const { return rupture_; }
  /// True when D_r > D_min, i.e. the model gives any cohesion at all.
  bool cohesive() const { return rupture_.separation > p_.min_separation; }

  /// The meniscus at half-filling angle β ∈ (0, π/2), on the physical (smaller) root of the
  /// quadratic. separation may be ≤ 0 for large β.  [Kellogg2023, Eqs. (5)-(7), rearranged]
  BridgeGeometry at_angle(double beta) const;
  /// The physical (large-β branch) meniscus at separation D ∈ [D_min, D_r] [m]; at D = D_r the
  /// rupture geometry. Throws InvalidParameter outside that interval.  [Eqs. (2), (4)-(7)]
  BridgeGeometry solve(double separation) const;
  /// F(D) [N] ≥ 0 (attractive) for any real D: F(D_min) for D ≤ D_min (Eq. 3), 0 for D > D_r
  /// or when !cohesive(), else Eq. (2) at the solved geometry. Never NaN.  [Eqs. (2), (3)]
  double force(double separation) const;
  /// W = ∫_{D_min}^{D_r} F dD [J] (0 if !cohesive()): work to pull a bridge from D_min to
  /// rupture.  [Kellogg2023, Eq. (2) integrated; GSL QAG with D = D_r − u²]
  double cohesive_energy() const;
  /// Eq. (4) − Eq. (5) at a geometry, relative to Δp_l: (Δp_l − σ(1/a1 − 1/a2))/Δp_l [-].
  double eq5_residual(const BridgeGeometry& g) const;

 private:
  CapillaryParams p_;
  double dp_ = 0, rs_ = 0, ro_ = 0, kelvin_ratio_ = 0;
  BridgeGeometry rupture_;
  double beta_far_ = 0;  ///< a β on the large branch with D(β) < D_min (root bracket end)
};

}  // namespace cohbench::cohesion
