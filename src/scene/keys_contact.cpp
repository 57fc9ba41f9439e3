// Scene keys: Hertz contact with damping (Table 2). Owned by src/contact.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_contact_keys(Schema& s) {
  const std::vector<std::string> both = {kShearScene, kRiserScene};
  s.choice("contact.damping_force", "clipped", {"clipped", "tensile"},
           "damped normal force: clipped at zero (never attractive) or literal Table 2 (may turn tensile)", both);
}

}  // namespace cohbench::scene
