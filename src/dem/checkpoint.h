// cohbench dem — checkpoint files of a shear run (engine state + observer state), bit-exact.
//
// Model card
//   Purpose: a killed multi-hour run loses at most one checkpoint interval, and a resumed run
//     reproduces the uninterrupted one bit for bit (tests/cli/shear_resume.sh, V-LE-012).
//   Format: one JSON object, file DIR/checkpoint.json, written atomically (write_file_atomic:
//     temp file + fsync + rename), format tag "cohbench-shear-checkpoint/1". Doubles are written
//     as shortest round-trip decimals (nlohmann::json), so reading them back restores the exact
//     bits; non-finite values are refused (the engine state is always finite).
//   Units: SI, as in DemState (src/dem/system.h).
#pragma once
#include <filesystem>

#include "core/json.h"
#include "core/json_read.h"
#include "dem/system.h"

namespace cohbench::dem {

inline constexpr const char* kCheckpointFormat = "cohbench-shear-checkpoint/1";
inline constexpr const char* kCheckpointFile = "checkpoint.json";

/// DemState as JSON (bit-exact doubles) and back. Throws InvalidParameter naming the file and
/// key on a malformed object (a missing key, a wrong type, arrays whose lengths differ from
/// "id", a non-finite value, a contact index outside the particles).
Json dem_state_to_json(const DemState& s);
DemState dem_state_from_json(const JsonIn& j);

/// Writes `checkpoint` (which must carry "format" = kCheckpointFormat) as DIR/checkpoint.json atomically.
void write_checkpoint(const std::filesystem::path& dir, const Json& checkpoint);
/// Reads DIR/checkpoint.json; throws InvalidParameter naming the path if absent, not valid JSON
/// (with line and column) or of another format. Read its members through JsonIn(j, path).
Json read_checkpoint(const std::filesystem::path& dir);

}  // namespace cohbench::dem
