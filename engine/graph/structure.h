// Whether two declarations compile to the same schedule: everything but the passes' record
// functions. A runtime that rebuilds its graph every frame (the camera moved, a light turned) hands
// the executor new record functions without recompiling or recreating transients, and pays a
// recompile only when the structure itself changed (a light switched from z-pass to z-fail).
#pragma once

#include "engine/graph/desc.h"

namespace phantom::graph {

bool sameStructure(const GraphDecl& a, const GraphDecl& b);

}  // namespace phantom::graph
