// cohbench core — the JSON type used by every machine-readable output (insertion-ordered keys,
// so that printed objects read in the order the code builds them). Non-finite doubles become null.
#pragma once
#include <nlohmann/json.hpp>

namespace cohbench {
using Json = nlohmann::ordered_json;
}
