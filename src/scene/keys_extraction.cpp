// Scene keys: extraction of continuum inputs (Sec. 2.1.3). Owned by src/extraction.
#include "scene/schema.h"

namespace cohbench::scene {

void declare_extraction_keys(Schema& s) {
  (void)s;  // keys are added by the extraction issue
}

}  // namespace cohbench::scene
