#pragma once
#include "core/table.h"
namespace cohbench::verify {
/// The "scene-derived" reference table (see reference.cpp).
Table scene_derived_table();
}
