// cohbench extraction — the names and settings of the extraction: enum spellings, the check of
// ExtractionParams and its reading from the scene keys extraction.*. See the model card in
// continuum_inputs.h; the inversion is in inversion.cpp, the outputs in report.cpp.
#include "extraction/continuum_inputs.h"

#include <string>

#include "core/error.h"
#include "core/validate.h"
#include "scene/scene.h"

namespace cohbench::extraction {

namespace {
/// Largest bootstrap size accepted (memory: resamples x pairs x 3 doubles).
constexpr double kMaxResamples = 1e6;
}  // namespace

const char* to_string(TemperatureSource t) {
  switch (t) {
    case TemperatureSource::PerSize: return "per-size";
    case TemperatureSource::Particle: return "particle";
    case TemperatureSource::Equipartition: return "equipartition";
  }
  throw InvalidParameter("TemperatureSource: unknown value");
}
const char* to_string(Averaging a) {
  switch (a) {
    case Averaging::Pooled: return "pooled";
    case Averaging::PerInterval: return "per-interval";
  }
  throw InvalidParameter("Averaging: unknown value");
}
const char* to_string(IntervalMethod m) {
  switch (m) {
    case IntervalMethod::Percentile: return "percentile";
    case IntervalMethod::Bca: return "bca";
  }
  throw InvalidParameter("IntervalMethod: unknown value");
}
const char* to_string(G0Model g) {
  switch (g) {
    case G0Model::Lebowitz: return "lebowitz";
    case G0Model::Ideal: return "ideal";
  }
  throw InvalidParameter("G0Model: unknown value");
}
const char* to_string(Censor c) {
  switch (c) {
    case Censor::None: return "none";
    case Censor::UpperBound: return "upper_bound";
    case Censor::LowerBound: return "lower_bound";
    case Censor::Undetermined: return "undetermined";
  }
  throw InvalidParameter("Censor: unknown value");
}

void validate(const ExtractionParams& p) {
  require_in_range("ExtractionParams.bootstrap_resamples", p.bootstrap_resamples, Range::closed(0, kMaxResamples));
  require_in_range("ExtractionParams.confidence_level", p.confidence_level, Range::open(0.0, 1.0));
  require_in_range("ExtractionParams.censor_confidence", p.censor_confidence, Range::open(0.0, 1.0));
  require_in_range("ExtractionParams.discard_intervals", p.discard_intervals, Range::closed(0, 1e6));
}

ExtractionParams extraction_params(const scene::Scene& sc) {
  ExtractionParams p;
  p.bootstrap_resamples = static_cast<int>(sc.integer("extraction.bootstrap_resamples"));
  p.confidence_level = sc.real("extraction.confidence_level");
  p.censor_confidence = sc.real("extraction.censor_confidence");
  const std::string& t = sc.choice("extraction.temperature");
  p.temperature = t == "particle" ? TemperatureSource::Particle
                  : t == "equipartition" ? TemperatureSource::Equipartition
                                         : TemperatureSource::PerSize;
  p.averaging = sc.choice("extraction.averaging") == "per-interval" ? Averaging::PerInterval : Averaging::Pooled;
  p.interval = sc.choice("extraction.interval") == "bca" ? IntervalMethod::Bca : IntervalMethod::Percentile;
  p.g0 = sc.choice("extraction.g0") == "ideal" ? G0Model::Ideal : G0Model::Lebowitz;
  p.discard_intervals = static_cast<int>(sc.integer("extraction.discard_intervals"));
  validate(p);
  return p;
}

}  // namespace cohbench::extraction
