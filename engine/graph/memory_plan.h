// The aliasing plan: transients whose lifetimes (first..last pass in execution order) do not overlap
// may share memory. Placement is greedy, largest first, each at the lowest aligned offset that no
// lifetime-overlapping resource occupies; a resource goes to a new heap only when its memory types
// are incompatible with every existing one.
#pragma once

#include "engine/graph/compiled.h"
#include "engine/graph/lifetime_index.h"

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

// The plan's working storage, kept between plans by a caller that plans again and again (the
// compile workspace), so that a plan of a similar size allocates nothing.
struct MemoryPlanScratch {
    struct Range {
        VkDeviceSize begin;
        VkDeviceSize end;
    };
    std::vector<uint32_t> order;
    std::vector<LifetimeIndex> placed;  // per heap; only the first plan.heaps.size() are in use
    std::vector<Range> busy;
};

// The same plan, written into `plan` with `scratch`'s and `plan`'s storage reused.
void planMemory(const std::vector<PlacementRequest>& requests, MemoryPlanScratch& scratch, MemoryPlan& plan);

bool lifetimesOverlap(const PlacementRequest& a, const PlacementRequest& b);

}  // namespace phantom::graph
