#include "kinetic/drag_bso.h"

#include <cmath>
#include <limits>

#include "core/constants.h"
#include "core/error.h"
#include "core/validate.h"

namespace cohbench::kinetic {

namespace {
// [Benyahia2006] / [Kellogg2023, App. A] coefficients (ERRATA: F1 = sqrt(2/phi)/40, F2 17.89).
constexpr double kDiluteLimit = kBsoDiluteLimit;  // phi threshold between dilute and dense branches (drag_bso.h)
constexpr double kDenseLimit = 0.4;          // phi above which F0 = F2 = 10 phi/(1-phi)^3
constexpr double kF1Switch = 0.1;            // F1 branch switch
constexpr double kF3Switch = 0.0953;         // F3 branch switch
constexpr double kWeightRate = 10.0;         // w = exp(-10 (0.4 - phi)/phi)
constexpr double kSqrtHalfCoef = 3.0;        // 3 sqrt(phi/2)
constexpr double kLogCoef = 135.0 / 64.0;    // (135/64) phi ln phi
constexpr double kF0Lin = 17.14, kF2Lin = 17.89;
constexpr double kF0D1 = 0.681, kF0D2 = -8.48, kF0D3 = 8.16;
constexpr double kF2D1 = 0.681, kF2D2 = -11.03, kF2D3 = 15.41;
constexpr double kF1DiluteDen = 40.0;
constexpr double kF1DenseA = 0.11, kF1DenseB = 0.00051, kF1DenseC = 11.6;
constexpr double kF3LoA = 0.9351, kF3LoB = 0.03667;
constexpr double kF3HiA = 0.0673, kF3HiB = 0.212, kF3HiC = 0.0232;
constexpr double kOseen = 3.0 / 8.0;         // 1 + (3/8) Re
constexpr double kDenseLimitCoef = 10.0;     // 10 phi/(1-phi)^3
constexpr double kStokesVolumetric = 18.0;   // 18 mu (1-phi)^2 eps F / d^2
constexpr double kStokesParticle = 3.0;      // 3 pi mu d (1-phi)^2 F

double dense_limit(double phi) { return kDenseLimitCoef * phi / std::pow(1.0 - phi, 3); }
}  // namespace

const char* to_string(BsoBranch b) {
  switch (b) {
    case BsoBranch::DiluteLow: return "dilute: 1 + 3Re/8";
    case BsoBranch::DiluteHigh: return "dilute: F2 + F3 Re";
    case BsoBranch::DenseLow: return "dense: F0 + F1 Re^2";
    case BsoBranch::DenseHigh: return "dense: F2 + F3 Re";
  }
  throw InvalidParameter("BsoBranch: unknown value");
}

double bso_reynolds(double rho_g, double mu_g, double phi, double slip, double d) {
  require_in_range("gas density", rho_g, Range::positive(), "kg/m^3");
  require_in_range("gas viscosity", mu_g, Range::positive(), "Pa s");
  require_in_range("phi (total solids fraction)", phi, Range::closed_open(0.0, 1.0));
  require_in_range("slip |u_g - u_i|", std::abs(slip), Range::non_negative(), "m/s");
  require_in_range("d", d, Range::positive(), "m");
  return rho_g * (1.0 - phi) * std::abs(slip) * d / (2.0 * mu_g);  // [Kellogg2023, App. A] (ERRATA)
}

BsoDrag bso_drag(double phi, double re) {
  require_in_range("phi (total solids fraction)", phi, Range::closed_open(0.0, 1.0));
  require_in_range("Re", re, Range::non_negative());
  BsoDrag r;
  // [Kellogg2023, App. A] w = exp(-10 (0.4 - phi)/phi); -> 0 as phi -> 0.
  r.w = phi > 0.0 ? std::exp(-kWeightRate * (kDenseLimit - phi) / phi) : 0.0;
  const double phi_log_phi = phi > 0.0 ? phi * std::log(phi) : 0.0;  // limit 0 at phi = 0
  const double num_common = 1.0 + kSqrtHalfCoef * std::sqrt(phi / 2.0) + kLogCoef * phi_log_phi;
  // F2 [Kellogg2023, App. A] (ERRATA: 17.89)
  if (phi < kDenseLimit)
    r.F2 = (1.0 - r.w) * (num_common + kF2Lin * phi) /
               (1.0 + kF2D1 * phi + kF2D2 * phi * phi + kF2D3 * phi * phi * phi) +
           r.w * dense_limit(phi);
  else
    r.F2 = dense_limit(phi);
  // F3
  r.F3 = phi < kF3Switch ? kF3LoA * phi + kF3LoB : kF3HiA + kF3HiB * phi + kF3HiC / std::pow(1.0 - phi, 5);
  if (phi <= kDiluteLimit) {
    r.has_f0_f1 = false;
    r.F0 = r.F1 = std::numeric_limits<double>::quiet_NaN();
    r.re_transition = (r.F2 - 1.0) / (kOseen - r.F3);  // Re_t1
    if (re <= r.re_transition) {
      r.F = 1.0 + kOseen * re;
      r.branch = BsoBranch::DiluteLow;
    } else {
      r.F = r.F2 + r.F3 * re;
      r.branch = BsoBranch::DiluteHigh;
    }
    return r;
  }
  r.has_f0_f1 = true;
  // F0 (17.14 kept, as in the paper and MFiX)
  if (phi < kDenseLimit)
    r.F0 = (1.0 - r.w) * (num_common + kF0Lin * phi) /
               (1.0 + kF0D1 * phi + kF0D2 * phi * phi + kF0D3 * phi * phi * phi) +
           r.w * dense_limit(phi);
  else
    r.F0 = dense_limit(phi);
  // F1 (ERRATA: sqrt(2/phi)/40 for 0.01 < phi <= 0.1)
  r.F1 = phi <= kF1Switch ? std::sqrt(2.0 / phi) / kF1DiluteDen : kF1DenseA + kF1DenseB * std::exp(kF1DenseC * phi);
  const double disc = r.F3 * r.F3 - 4.0 * r.F1 * (r.F0 - r.F2);
  if (!(disc >= 0.0))
    throw NumericalFailure("BSO drag: transition Reynolds number is complex at phi = " + format_number(phi) +
                           " (F3^2 - 4 F1 (F0 - F2) = " + format_number(disc) + ")");
  r.re_transition = (r.F3 + std::sqrt(disc)) / (2.0 * r.F1);  // Re_t2
  if (re <= r.re_transition) {
    r.F = r.F0 + r.F1 * re * re;
    r.branch = BsoBranch::DenseLow;
  } else {
    r.F = r.F2 + r.F3 * re;
    r.branch = BsoBranch::DenseHigh;
  }
  return r;
}

double bso_volumetric_coefficient(double mu_g, double phi, double eps_i, double d, double F) {
  require_in_range("gas viscosity", mu_g, Range::positive(), "Pa s");
  require_in_range("phi (total solids fraction)", phi, Range::closed_open(0.0, 1.0));
  require_in_range("eps_i", eps_i, Range::closed_open(0.0, 1.0));
  require(eps_i <= phi * (1.0 + 1e-12) + 1e-300, "eps_i", format_number(eps_i),
          "must not exceed the total solids fraction phi = " + format_number(phi));
  require_in_range("d", d, Range::positive(), "m");
  require_in_range("F", F, Range::non_negative());
  const double eg = 1.0 - phi;
  return kStokesVolumetric * mu_g * eg * eg * eps_i * F / (d * d);  // [Kellogg2023, App. A] (ERRATA)
}

double bso_particle_drag_coefficient(double mu_g, double phi, double d, double F) {
  require_in_range("gas viscosity", mu_g, Range::positive(), "Pa s");
  require_in_range("phi (total solids fraction)", phi, Range::closed_open(0.0, 1.0));
  require_in_range("d", d, Range::positive(), "m");
  require_in_range("F", F, Range::non_negative());
  const double eg = 1.0 - phi;
  return kStokesParticle * constants::kPi * mu_g * d * eg * eg * F;  // [Kellogg2023, App. A] (ERRATA)
}

}  // namespace cohbench::kinetic
