// Scene keys: continuum closures (Eqs. 15-26, Appendix B). Owned by src/kinetic.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_kinetic_keys(Schema& s) {
  const std::vector<std::string> both = {kShearScene, kRiserScene};
  s.integer("closures.sizes", 5, Range::closed(1, 64), "S, number of agglomerate sizes (singlets..S-mers; Sec. 2.2.2)", both);
  s.choice("closures.eeff_lower_limit", "pair", {"pair", "singlet"},
           "lower limit of Eq. 22: v_a,crit,i,j of the pair, or v_a,crit,1,1 as printed", both);
  s.choice("closures.r_series", "printed", {"printed", "printed-r1-rule", "exact"},
           "App. B R-series: truncated after B^4 as printed, the same with R1's B^4 coefficient 30 (rule), "
           "or summed exactly (2F1); docs/theory-kinetic.md", both);
}

}  // namespace cohbench::scene
