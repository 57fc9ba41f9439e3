// cohbench dem — checkpoint files (see checkpoint.h).
#include "dem/checkpoint.h"

#include <cmath>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_read.h"

namespace cohbench::dem {

namespace {
void require_finite(const std::vector<double>& v, const char* what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw NumericalFailure(std::string("checkpoint: DemState.") + what + "[" + std::to_string(i) +
                             "] is not finite; refusing to write a checkpoint that cannot be restored");
}
}  // namespace

Json dem_state_to_json(const DemState& s) {
  for (const auto* p : {&s.radius_m, &s.mass_kg, &s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz})
    require_finite(*p, p == &s.radius_m ? "radius_m" : p == &s.mass_kg ? "mass_kg" : "x/y/z/vx/vy/vz");
  Json contacts = Json::array();
  for (const auto& [i, j] : s.contacts) contacts.push_back({i, j});
  return Json{{"id", s.id},           {"radius_m", s.radius_m}, {"mass_kg", s.mass_kg}, {"x", s.x},
              {"y", s.y},             {"z", s.z},               {"vx", s.vx},           {"vy", s.vy},
              {"vz", s.vz},           {"offset_m", s.offset_m}, {"time_s", s.time_s},   {"step", s.step},
              {"contact_onsets", s.contact_onsets},             {"contacts", contacts}};
}

DemState dem_state_from_json(const JsonIn& j) {
  DemState s;
  s.id = j.at("id").get<std::vector<std::int64_t>>();
  const std::size_t n = s.id.size();
  // every per-particle array has one finite entry per particle (the writer refuses others)
  auto per_particle = [&](const char* key) {
    const JsonIn a = j.at(key);
    auto v = a.get<std::vector<double>>();
    if (v.size() != n)
      a.fail("has " + std::to_string(v.size()) + " entries, expected one per particle (" + std::to_string(n) + ", as \"id\")");
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) a.at(i).fail("must be a finite number");
    return v;
  };
  s.radius_m = per_particle("radius_m");
  s.mass_kg = per_particle("mass_kg");
  s.x = per_particle("x");
  s.y = per_particle("y");
  s.z = per_particle("z");
  s.vx = per_particle("vx");
  s.vy = per_particle("vy");
  s.vz = per_particle("vz");
  for (const char* key : {"offset_m", "time_s"})
    if (!std::isfinite(j.at(key).get<double>())) j.at(key).fail("must be a finite number");
  s.offset_m = j.at("offset_m").get<double>();
  s.time_s = j.at("time_s").get<double>();
  s.step = j.at("step").get<std::int64_t>();
  s.contact_onsets = j.at("contact_onsets").get<std::uint64_t>();
  for (const JsonIn c : j.at("contacts")) {
    const auto pair = c.get<std::array<int, 2>>();
    if (pair[0] < 0 || pair[1] < 0 || static_cast<std::size_t>(pair[0]) >= n || static_cast<std::size_t>(pair[1]) >= n)
      c.fail("= [" + std::to_string(pair[0]) + ", " + std::to_string(pair[1]) + "]: expected two particle indices in [0, " +
             std::to_string(n) + ")");
    s.contacts.emplace_back(pair[0], pair[1]);
  }
  return s;
}

void write_checkpoint(const std::filesystem::path& dir, const Json& checkpoint) {
  if (!checkpoint.contains("format") || checkpoint.at("format") != kCheckpointFormat)
    throw InvalidParameter(std::string("checkpoint: object must carry format = ") + kCheckpointFormat);
  write_file_atomic(dir / kCheckpointFile, checkpoint.dump());
}

Json read_checkpoint(const std::filesystem::path& dir) {
  const auto path = dir / kCheckpointFile;
  if (!std::filesystem::exists(path))
    throw InvalidParameter("--resume " + dir.string() + ": no " + kCheckpointFile + " there (a run writes it every "
                           "shear.checkpoint_interval of simulated time)");
  Json j = parse_json_file(path);
  const JsonIn in(j, path.string());
  if (!in.is_object()) in.fail("expected an object, the checkpoint format " + std::string(kCheckpointFormat));
  if (in.at("format").get<std::string>() != kCheckpointFormat)
    in.at("format").fail("= " + j.at("format").dump() + ", expected \"" + kCheckpointFormat + "\"");
  return j;
}

}  // namespace cohbench::dem
