// libFuzzer target for the scene parser and --set overrides.
//
// Input: first byte selects the mode and the base scene; the rest is either a TOML document or
// newline-separated KEY=VALUE assignments. Properties checked:
//   * no crash, no sanitizer report, no exception other than InvalidParameter;
//   * every rejection carries a non-empty message;
//   * an accepted scene round-trips: to_toml() reloads to identical values.
// Build: cmake --preset fuzz && cmake --build build/fuzz; run: build/fuzz/fuzz_scene -max_total_time=60 fuzz/corpus/scene
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "scene/scene.h"

using cohbench::InvalidParameter;
using cohbench::scene::Scene;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t mode = data[0];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const char* base = (mode & 2) ? cohbench::scene::kRiserScene : cohbench::scene::kShearScene;
  Scene sc = Scene::embedded(base);
  try {
    if (mode & 1) {
      std::size_t start = 0;
      while (start <= text.size()) {
        const auto nl = text.find('\n', start);
        const std::string line = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
        if (!line.empty()) sc.set_from_assignment(line);
        if (nl == std::string::npos) break;
        start = nl + 1;
      }
    } else {
      sc.apply_toml(text, "fuzz.toml");
    }
    sc.validate();
  } catch (const InvalidParameter& e) {
    if (std::string(e.what()).empty()) std::abort();  // every rejection must say why
    return 0;
  }
  // Accepted: the printed scene must reload to identical values.
  Scene back = Scene::embedded(base);
  back.apply_toml(sc.to_toml(), "roundtrip.toml");
  for (const auto& k : sc.keys())
    if (!(back.value(k) == sc.value(k))) std::abort();
  return 0;
}
