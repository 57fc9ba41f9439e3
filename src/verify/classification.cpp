// The class of every verification case (see classification.h). A case added under verification/
// gets a row here; `cohbench verify --list` shows "unclassified" for a case without one, and the
// CLI contract test (tests/cli/foundation_cli.sh) fails on it.
#include "verify/classification.h"

#include <algorithm>
#include <map>

namespace cohbench::verify {
namespace {
const std::map<std::string, std::string>& table() {
  static const std::map<std::string, std::string> t = {
      {"V-COH-001", "analytic"},          // Eq. 4 = Eq. 5, continuity, rupture distance
      {"V-COH-002", "independent"},       // surrogates against the exact bridge solution
      {"V-CON-001", "analytic"},          // Hertz contact time and overlap in closed form
      {"V-CON-002", "analytic"},          // damped Hertz restitution in closed form
      {"V-CON-003", "self-consistency"},  // observed order under refinement
      {"V-CON-004", "self-consistency"},  // v_crit convergence; gap to Eq. 23 bounded
      {"V-EXT-001", "manufactured"},      // synthetic events from a planted truth
      {"V-EXT-002", "analytic"},          // elastic gas: d_11 is the particle diameter
      {"V-EXT-003", "independent"},       // extracted v_crit against the binary-collision v_crit
      {"V-EXT-004", "manufactured"},      // synthetic time series with a planted T(t)
      {"V-EXT-005", "analytic"},          // no cohesion: d_11 = d_1, no agglomerates
      {"V-FIG4-001", "self-consistency"}, // pipeline bookkeeping; DEM against continuum
      {"V-GAS-001", "manufactured"},      // manufactured variable-eps gas solution
      {"V-GAS-002", "analytic"},          // shear-wave decay at nu k^2
      {"V-INF-001", "self-consistency"},  // scene defaults, round trip, ranges
      {"V-INF-002", "self-consistency"},  // compare finds planted perturbations
      {"V-KT-001", "analytic"},           // drag limits and continuity
      {"V-KT-002", "analytic"},           // Lun et al. limit, symmetry, conservation
      {"V-KT-003", "independent"},        // closed form against quadrature
      {"V-KT-004", "independent"},        // truncated series against the exact 2F1 sum
      {"V-KT-005", "independent"},        // exact two-Maxwellian integrals against Monte Carlo
      {"V-LE-001", "independent"},        // neighbour-list forces against a brute-force image sum
      {"V-LE-002", "analytic"},           // elastic gas: energy conserved, Eq. 17 inverted
      {"V-LE-003", "analytic"},           // Haff's law with the kinetic-theory rate
      {"V-LE-004", "analytic"},           // steady shear T against Lun et al. (1984)
      {"V-LE-005", "self-consistency"},   // time-step convergence
      {"V-LE-010", "independent"},        // scripted episodes; sticking speed vs binary v_crit
      {"V-LE-011", "self-consistency"},   // Figure 2 protocol: T(t) follows gamma_dot(t)
      {"V-LE-012", "self-consistency"},   // checkpoint/restart bitwise
      {"V-MMS-001", "manufactured"},      // manufactured riser solution
      {"V-PBE-001", "self-consistency"},  // conservation of mass and momentum
      {"V-PBE-002", "analytic"},          // Smoluchowski's constant-kernel solution
      {"V-PBE-003", "analytic"},          // logistic pure-breakage solution
      {"V-PBE-004", "independent"},       // terminal slip against an independently coded App. A
      {"V-PBE-005", "analytic"},          // Haff's law
      {"V-PBE-006", "self-consistency"},  // hard cases: energy, T -> 0, stiff start
      {"V-RDEM-001", "independent"},      // settling speed against an independently coded App. A
      {"V-RDEM-002", "independent"},      // frozen-array drag against an independently coded App. A
  };
  return t;
}
}  // namespace

const std::vector<std::string>& case_class_names() {
  static const std::vector<std::string> n = {"analytic", "manufactured", "independent", "peer", "self-consistency"};
  return n;
}

std::string case_class(const std::string& id) {
  const auto it = table().find(id);
  return it == table().end() ? std::string() : it->second;
}

std::vector<std::pair<std::string, std::string>> case_class_table() {
  return {table().begin(), table().end()};
}

}  // namespace cohbench::verify
