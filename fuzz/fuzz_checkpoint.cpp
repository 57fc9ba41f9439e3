// libFuzzer target for the checkpoint and statistics readers: the JSON reading layer
// (core/json_read.h), the engine state a checkpoint restores (dem::dem_state_from_json, the
// "dem" member of shear and riser-dem checkpoints) and the stats.json reader that `extract` runs
// (extraction::parse_replicate_stats).
//
// Input: byte 0 selects the reader (even: engine state, odd: stats.json); the rest is the file.
// Properties checked:
//   * no crash, no sanitizer report (a double such as 1e300 read into an integer is refused, not
//     cast), no exception other than InvalidParameter, and every rejection names the file;
//   * an accepted engine state is consistent (one entry per particle in every array, finite
//     values, contact indices within the particles) and round-trips bit for bit through
//     dem_state_to_json;
//   * an accepted stats.json has S in [1, 64], one pair slot per pair and S entries per size array.
// Build: cmake --preset fuzz && ninja -C build/fuzz fuzz_checkpoint; run: build/fuzz/fuzz_checkpoint fuzz/corpus/checkpoint
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.h"
#include "core/json_read.h"
#include "dem/checkpoint.h"
#include "extraction/replicate_stats.h"

using cohbench::InvalidParameter;
using cohbench::Json;
using cohbench::JsonIn;

namespace {
const std::string kFile = "run/checkpoint.json";

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void engine_state(const Json& doc) {
  const JsonIn in(doc, kFile);
  const JsonIn dem = in.contains("dem") ? in.at("dem") : in;
  const cohbench::dem::DemState s = cohbench::dem::dem_state_from_json(dem);
  const std::size_t n = s.id.size();
  for (const auto* v : {&s.radius_m, &s.mass_kg, &s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz}) {
    if (v->size() != n) std::abort();
    for (double x : *v)
      if (!std::isfinite(x)) std::abort();
  }
  for (const auto& [i, j] : s.contacts)
    if (i < 0 || j < 0 || static_cast<std::size_t>(i) >= n || static_cast<std::size_t>(j) >= n) std::abort();
  const Json again = cohbench::dem::dem_state_to_json(s);
  const cohbench::dem::DemState t = cohbench::dem::dem_state_from_json(JsonIn(Json::parse(again.dump()), "again"));
  if (t.id != s.id || t.step != s.step || t.contact_onsets != s.contact_onsets || t.contacts != s.contacts) std::abort();
  for (auto p : {&cohbench::dem::DemState::radius_m, &cohbench::dem::DemState::mass_kg, &cohbench::dem::DemState::x,
                 &cohbench::dem::DemState::y, &cohbench::dem::DemState::z, &cohbench::dem::DemState::vx,
                 &cohbench::dem::DemState::vy, &cohbench::dem::DemState::vz})
    if (!same_bits(s.*p, t.*p)) std::abort();
  if (std::memcmp(&s.time_s, &t.time_s, sizeof(double)) != 0 || std::memcmp(&s.offset_m, &t.offset_m, sizeof(double)) != 0)
    std::abort();
}

void stats(const Json& doc) {
  const auto r = cohbench::extraction::parse_replicate_stats(doc, kFile);
  if (r.sizes < 1 || r.sizes > 64 || r.intervals.empty()) std::abort();
  for (const auto& iv : r.intervals)
    if (static_cast<int>(iv.pairs.size()) != cohbench::extraction::pair_count(r.sizes) ||
        static_cast<int>(iv.theta_by_size_m2_s2.size()) != r.sizes || static_cast<int>(iv.number_density_m3.size()) != r.sizes)
      std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const Json doc = cohbench::parse_json_text(text, kFile);
    if (data[0] & 1) stats(doc);
    else engine_state(doc);
  } catch (const InvalidParameter& e) {
    if (std::string(e.what()).find(kFile) == std::string::npos) std::abort();  // names the file
  }
  return 0;
}
