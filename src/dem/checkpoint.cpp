// cohbench dem — checkpoint files (see checkpoint.h).
#include "dem/checkpoint.h"

#include <cmath>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"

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

DemState dem_state_from_json(const Json& j) {
  try {
    DemState s;
    s.id = j.at("id").get<std::vector<std::int64_t>>();
    s.radius_m = j.at("radius_m").get<std::vector<double>>();
    s.mass_kg = j.at("mass_kg").get<std::vector<double>>();
    s.x = j.at("x").get<std::vector<double>>();
    s.y = j.at("y").get<std::vector<double>>();
    s.z = j.at("z").get<std::vector<double>>();
    s.vx = j.at("vx").get<std::vector<double>>();
    s.vy = j.at("vy").get<std::vector<double>>();
    s.vz = j.at("vz").get<std::vector<double>>();
    s.offset_m = j.at("offset_m").get<double>();
    s.time_s = j.at("time_s").get<double>();
    s.step = j.at("step").get<std::int64_t>();
    s.contact_onsets = j.at("contact_onsets").get<std::uint64_t>();
    for (const auto& c : j.at("contacts")) s.contacts.emplace_back(c.at(0).get<int>(), c.at(1).get<int>());
    return s;
  } catch (const Json::exception& e) {
    throw InvalidParameter(std::string("checkpoint: malformed engine state: ") + e.what());
  }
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
  Json j;
  try {
    j = Json::parse(read_file(path));
  } catch (const Json::exception& e) {
    throw InvalidParameter(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.contains("format") || j.at("format") != kCheckpointFormat)
    throw InvalidParameter(path.string() + ": format must be " + kCheckpointFormat);
  return j;
}

}  // namespace cohbench::dem
