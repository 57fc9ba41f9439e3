// cohbench extraction — reader of the per-replicate statistics (docs/shear-statistics.md).
#include "extraction/replicate_stats.h"

#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_read.h"
#include "core/validate.h"

namespace cohbench::extraction {

namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw InvalidParameter(origin + ": " + key + ": " + what + " (format " + kShearStatsFormat +
                         ", docs/shear-statistics.md)");
}

const Json& need(const Json& obj, const char* key, const std::string& origin, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key)) fail(origin, where + key, "missing");
  return obj.at(key);
}

double number(const Json& obj, const char* key, const std::string& origin, const std::string& where) {
  const Json& v = need(obj, key, origin, where);
  if (!v.is_number()) fail(origin, where + key, "must be a number, got " + v.dump());
  return v.get<double>();
}

double count(const Json& obj, const char* key, const std::string& origin, const std::string& where) {
  const double c = number(obj, key, origin, where);
  if (!(c >= 0) || std::floor(c) != c)
    fail(origin, where + key, "= " + format_number(c) + ": must be a non-negative integer");
  return c;
}

double non_negative(const Json& obj, const char* key, const std::string& origin, const std::string& where) {
  const double x = number(obj, key, origin, where);
  if (!(x >= 0) || !std::isfinite(x)) fail(origin, where + key, "= " + format_number(x) + ": must be in [0, inf)");
  return x;
}

/// A per-size array of length S; null elements become NaN when allow_null.
std::vector<double> size_array(const Json& obj, const char* key, int sizes, bool allow_null,
                               const std::string& origin, const std::string& where) {
  const Json& a = need(obj, key, origin, where);
  if (!a.is_array() || static_cast<int>(a.size()) != sizes)
    fail(origin, where + key, "must be an array of " + std::to_string(sizes) + " numbers (one per size)");
  std::vector<double> out;
  out.reserve(a.size());
  for (const auto& e : a) {
    if (e.is_null() && allow_null) {
      out.push_back(std::nan(""));
    } else if (e.is_number() && e.get<double>() >= 0 && std::isfinite(e.get<double>())) {
      out.push_back(e.get<double>());
    } else {
      fail(origin, where + key, "elements must be non-negative numbers" + std::string(allow_null ? " or null" : "") +
                                    ", got " + e.dump());
    }
  }
  return out;
}

DaughterCounts daughter_counts(const Json& d, const std::string& origin, const std::string& where) {
  DaughterCounts c;
  c.breakages = count(d, "breakages", origin, where);
  c.singlet_only = count(d, "singlet_only", origin, where);
  if (c.singlet_only > c.breakages) fail(origin, where + "singlet_only", "must not exceed " + where + "breakages");
  if (d.contains("exchanges")) {
    c.has_exchanges = true;
    c.exchanges = count(d, "exchanges", origin, where);
    if (c.exchanges + c.singlet_only > c.breakages)
      fail(origin, where + "exchanges", "= " + format_number(c.exchanges) + ": exchanges + singlet_only must not exceed " +
                                            where + "breakages");
  }
  return c;
}

double fraction(const Json& j, const char* key, const std::string& origin, const std::string& where) {
  const double f = non_negative(j, key, origin, where);
  if (f > 1) fail(origin, where + key, "= " + format_number(f) + ": must be in [0, 1]");
  return f;
}

}  // namespace

ReplicateStats parse_replicate_stats(const Json& doc, const std::string& origin) {
  ReplicateStats r;
  r.source = origin;
  if (!doc.is_object()) fail(origin, "(document)", "must be a JSON object");
  const Json& fmt = need(doc, "format", origin, "");
  if (!fmt.is_string() || fmt.get<std::string>() != kShearStatsFormat)
    fail(origin, "format", "= " + fmt.dump() + ": expected \"" + kShearStatsFormat + "\"");
  if (doc.contains("commit") && doc["commit"].is_string()) r.commit = doc["commit"].get<std::string>();
  if (doc.contains("date") && doc["date"].is_string()) r.date = doc["date"].get<std::string>();
  r.temperature_frame = doc.contains("temperature_frame") && doc["temperature_frame"].is_string()
                            ? doc["temperature_frame"].get<std::string>()
                            : "imposed_profile";
  r.collision_definition = doc.contains("collision_definition") && doc["collision_definition"].is_string()
                               ? doc["collision_definition"].get<std::string>()
                               : "episodes+quarantine";
  if (doc.contains("seed") && doc["seed"].is_number_unsigned()) r.seed = doc["seed"].get<std::uint64_t>();
  else if (doc.contains("seed") && doc["seed"].is_number_integer()) r.seed = static_cast<std::uint64_t>(doc["seed"].get<std::int64_t>());
  if (doc.contains("replicate") && doc["replicate"].is_number_integer()) r.replicate = doc["replicate"].get<int>();
  if (doc.contains("scene")) r.scene = doc["scene"];

  const double sizes = count(doc, "sizes", origin, "");
  if (sizes < 1 || sizes > 64) fail(origin, "sizes", "= " + format_number(sizes) + ": must be in [1, 64]");
  r.sizes = static_cast<int>(sizes);
  const double particles = count(doc, "particles", origin, "");
  if (particles > std::numeric_limits<int>::max())
    fail(origin, "particles", "= " + format_number(particles) + ": must be at most " +
                                  std::to_string(std::numeric_limits<int>::max()));
  r.particles = static_cast<int>(particles);
  r.box_volume_m3 = number(doc, "box_volume_m3", origin, "");
  r.particle_mass_kg = number(doc, "particle_mass_kg", origin, "");
  r.particle_diameter_m = number(doc, "particle_diameter_m", origin, "");
  for (auto [name, v] : {std::pair{"box_volume_m3", r.box_volume_m3}, std::pair{"particle_mass_kg", r.particle_mass_kg},
                         std::pair{"particle_diameter_m", r.particle_diameter_m}})
    if (!(v > 0) || !std::isfinite(v)) fail(origin, name, "= " + format_number(v) + ": must be in (0, inf)");

  const Json& ivs = need(doc, "intervals", origin, "");
  if (!ivs.is_array() || ivs.empty()) fail(origin, "intervals", "must be a non-empty array");
  const int S = r.sizes;
  for (std::size_t k = 0; k < ivs.size(); ++k) {
    const Json& iv = ivs[k];
    const std::string where = "intervals[" + std::to_string(k) + "].";
    IntervalStats s;
    s.index = iv.contains("index") && iv["index"].is_number_integer() ? iv["index"].get<int>() : static_cast<int>(k);
    s.shear_rate_s = non_negative(iv, "shear_rate_s", origin, where);
    if (iv.contains("t_start_s") && iv["t_start_s"].is_number()) s.t_start_s = iv["t_start_s"].get<double>();
    if (iv.contains("t_end_s") && iv["t_end_s"].is_number()) s.t_end_s = iv["t_end_s"].get<double>();
    s.sampled_time_s = non_negative(iv, "sampled_time_s", origin, where);
    s.exposure_m3_s = non_negative(iv, "exposure_m3_s", origin, where);
    s.theta_particle_m2_s2 = non_negative(iv, "theta_particle_m2_s2", origin, where);
    s.theta_by_size_m2_s2 = size_array(iv, "theta_by_size_m2_s2", S, true, origin, where);
    s.number_density_m3 = size_array(iv, "mean_number_density_m3", S, false, origin, where);
    s.pairs.assign(static_cast<std::size_t>(pair_count(S)), PairCounts{});
    const Json& ps = need(iv, "pairs", origin, where);
    if (!ps.is_array()) fail(origin, where + "pairs", "must be an array");
    std::set<int> seen;
    for (std::size_t q = 0; q < ps.size(); ++q) {
      const Json& p = ps[q];
      const std::string pw = where + "pairs[" + std::to_string(q) + "].";
      const double i = count(p, "i", origin, pw), j = count(p, "j", origin, pw);
      if (!(i >= 1 && i <= j && j <= S))
        fail(origin, pw + "i,j", "= (" + format_number(i) + ", " + format_number(j) + "): must satisfy 1 <= i <= j <= " +
                                     std::to_string(S));
      const int idx = pair_index(static_cast<int>(i), static_cast<int>(j), S);
      if (!seen.insert(idx).second) fail(origin, pw + "i,j", "pair listed twice in one interval");
      PairCounts c;
      c.collisions = count(p, "collisions", origin, pw);
      c.agglomerations = count(p, "agglomerations", origin, pw);
      c.breakages = count(p, "breakages", origin, pw);
      c.rebounds = p.contains("rebounds") ? count(p, "rebounds", origin, pw)
                                          : c.collisions - c.agglomerations - c.breakages;
      c.interrupted = p.contains("interrupted") ? count(p, "interrupted", origin, pw) : 0.0;
      if (c.agglomerations + c.breakages + c.rebounds != c.collisions)
        fail(origin, pw + "collisions", "= " + format_number(c.collisions) + ": must equal agglomerations + breakages + rebounds = " +
                                            format_number(c.agglomerations + c.breakages + c.rebounds));
      s.pairs[static_cast<std::size_t>(idx)] = c;
    }
    if (iv.contains("daughters") && iv["daughters"].is_object()) {
      s.has_daughters = true;
      s.daughters = daughter_counts(iv["daughters"], origin, where + "daughters.");
      s.fraction_particles_above_S = fraction(iv, "fraction_particles_above_S", origin, where);
    }
    if (iv.contains("impact_speed_11") && iv["impact_speed_11"].is_object()) {
      const Json& h = iv["impact_speed_11"];
      s.impact_bin_m_s = non_negative(h, "bin_width_m_s", origin, where + "impact_speed_11.");
      if (!(s.impact_bin_m_s > 0)) fail(origin, where + "impact_speed_11.bin_width_m_s", "must be in (0, inf)");
      const Json& c = need(h, "counts", origin, where + "impact_speed_11.");
      if (!c.is_array()) fail(origin, where + "impact_speed_11.counts", "must be an array");
      for (const auto& x : c) {
        if (!x.is_number() || !(x.get<double>() >= 0)) fail(origin, where + "impact_speed_11.counts", "must hold counts >= 0");
        s.impact_11_counts.push_back(x.get<double>());
      }
    }
    r.intervals.push_back(std::move(s));
  }
  if (doc.contains("daughters") && doc["daughters"].is_object())
    r.daughters = daughter_counts(doc["daughters"], origin, "daughters.");
  if (doc.contains("fraction_particles_above_S"))
    r.fraction_particles_above_S = fraction(doc, "fraction_particles_above_S", origin, "");
  return r;
}

ReplicateStats read_replicate_stats(const std::filesystem::path& path) {
  const std::filesystem::path file = std::filesystem::is_directory(path) ? path / "stats.json" : path;
  const Json doc = parse_json_file(file);
  return parse_replicate_stats(doc, file.string());
}

void check_mergeable(const std::vector<ReplicateStats>& reps) {
  if (reps.empty()) throw InvalidParameter("extract: no replicate statistics given (need at least one RUN_DIR)");
  const ReplicateStats& a = reps.front();
  auto same = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y)); };
  std::set<std::pair<std::uint64_t, int>> ids;
  for (const auto& b : reps) {
    if (b.sizes != a.sizes)
      throw InvalidParameter(b.source + ": sizes = " + std::to_string(b.sizes) + " differs from " + a.source + " (" +
                             std::to_string(a.sizes) + "): replicates of one ensemble must share S");
    if (!same(b.particle_diameter_m, a.particle_diameter_m) || !same(b.particle_mass_kg, a.particle_mass_kg) ||
        !same(b.box_volume_m3, a.box_volume_m3))
      throw InvalidParameter(b.source + ": particle_diameter_m / particle_mass_kg / box_volume_m3 differ from " + a.source +
                             ": replicates of one ensemble must share the particle and the box");
    if (!ids.insert({b.seed, b.replicate}).second)
      throw InvalidParameter(b.source + ": (seed " + std::to_string(b.seed) + ", replicate " + std::to_string(b.replicate) +
                             ") given twice: the same replicate would be counted twice");
  }
}

}  // namespace cohbench::extraction
