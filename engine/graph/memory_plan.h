// The aliasing plan: transients whose lifetimes (first..last pass in execution order) do not overlap
// may share memory. Placement is greedy, largest first, each at the lowest aligned offset that no
// lifetime-overlapping resource occupies; a resource goes to a new heap only when its memory types
// are incompatible with every existing one.
#pragma once

#include "engine/graph/compiled.h"

#include <vector>

namespace phantom::graph {

struct PlacementRequest {
    uint32_t firstPass = 0;
    uint32_t lastPass = 0;
    MemoryRequirements requirements;
};

struct Placement {
    uint32_t heap = 0;
    VkDeviceSize offset = 0;
};

struct MemoryPlan {
    std::vector<Placement> placements;  // parallel to the requests
    std::vector<Heap> heaps;
};

MemoryPlan planMemory(const std::vector<PlacementRequest>& requests);

bool lifetimesOverlap(const PlacementRequest& a, const PlacementRequest& b);

}  // namespace phantom::graph
