#include "verify/reference.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace cohbench::verify {
namespace {
std::vector<ReferenceGenerator>& storage() {
  static std::vector<ReferenceGenerator> g;
  return g;
}
std::mutex& mtx() {
  static std::mutex m;
  return m;
}
}  // namespace

bool register_reference(ReferenceGenerator g) {
  std::lock_guard<std::mutex> lock(mtx());
  for (const auto& e : storage())
    if (e.name == g.name) throw std::logic_error("reference generator registered twice: " + g.name);
  storage().push_back(std::move(g));
  return true;
}

std::vector<ReferenceGenerator> registered_references() {
  std::lock_guard<std::mutex> lock(mtx());
  auto out = storage();
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

}  // namespace cohbench::verify
