// Scene keys: extraction of continuum inputs (Sec. 2.1.3). Owned by src/extraction.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_extraction_keys(Schema& s) {
  const std::vector<std::string> shear = {kShearScene};
  s.integer("extraction.bootstrap_resamples", 2000, Range::closed(0, 1e6),
            "B, bootstrap resamples over replicates for the confidence intervals (0: none)", shear);
  s.real("extraction.confidence_level", 0.95, "-", Range::open(0.0, 1.0),
         "two-sided level of the bootstrap confidence intervals", shear);
  s.real("extraction.censor_confidence", 0.95, "-", Range::open(0.0, 1.0),
         "one-sided level of the bounds reported for censored cells (zero-count binomial/Poisson bound)", shear);
  s.choice("extraction.temperature", "per-size", {"per-size", "particle", "equipartition"},
           "theta_i in sigma2 of Eqs. 17-19: per-size agglomerate theta, one particle-level theta for all sizes, "
           "or one T in joules for all sizes (theta_i = theta_particle/i); docs/conventions.md ## Extraction",
           shear);
  s.choice("extraction.averaging", "pooled", {"pooled", "per-interval"},
           "pooled: the paper's recipe (ratio of sums over replicates and intervals, one sigma2); per-interval: "
           "likelihood over (replicate, interval) cells, each with its own sigma2", shear);
  s.choice("extraction.interval", "percentile", {"percentile", "bca"},
           "bootstrap interval: percentile or bias-corrected and accelerated (BCa, jackknife over replicates)", shear);
  s.integer("extraction.discard_intervals", 0, Range::closed(0, 1e6),
            "shear intervals discarded at the start of every replicate (e.g. 1: the cold-start transient of the "
            "first 75 1/s interval); 0 = the paper's recipe, every interval. Whole-run figures (daughter "
            "distribution, fraction above S) are not affected",
            shear);
  s.choice("extraction.g0", "lebowitz", {"lebowitz", "ideal"},
           "g0_ij used to invert Eq. 17: Lebowitz mixture form at the measured eps_k (as the continuum model), or 1",
           shear);
}

}  // namespace cohbench::scene
