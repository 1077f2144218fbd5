#include "engine/graph/memory_plan.h"

#include <algorithm>
#include <numeric>

namespace phantom::graph {
namespace {

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
    return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

using Range = MemoryPlanScratch::Range;

// The lowest offset >= 0, aligned, where [offset, offset + size) misses every busy range.
VkDeviceSize lowestFreeOffset(std::vector<Range>& busy, VkDeviceSize size, VkDeviceSize alignment) {
    std::sort(busy.begin(), busy.end(), [](const Range& a, const Range& b) { return a.begin < b.begin; });
    VkDeviceSize offset = 0;
    for (const Range& range : busy) {
        if (offset + size <= range.begin) break;
        offset = std::max(offset, alignUp(range.end, alignment));
    }
    return offset;
}

}  // namespace

bool lifetimesOverlap(const PlacementRequest& a, const PlacementRequest& b) {
    return a.firstPass <= b.lastPass && b.firstPass <= a.lastPass;
}

MemoryPlan planMemory(const std::vector<PlacementRequest>& requests) {
    MemoryPlanScratch scratch;
    MemoryPlan plan;
    planMemory(requests, scratch, plan);
    return plan;
}

void planMemory(const std::vector<PlacementRequest>& requests, MemoryPlanScratch& scratch, MemoryPlan& plan) {
    plan.placements.resize(requests.size());
    plan.heaps.clear();
    std::vector<uint32_t>& order = scratch.order;
    order.resize(requests.size());
    std::iota(order.begin(), order.end(), 0u);
    // Largest first, ties in request order (std::stable_sort would allocate a buffer on every plan).
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        const VkDeviceSize sizeA = requests[a].requirements.size, sizeB = requests[b].requirements.size;
        return sizeA != sizeB ? sizeA > sizeB : a < b;
    });
    uint32_t passCount = 0;
    for (const PlacementRequest& request : requests) passCount = std::max(passCount, request.lastPass + 1);

    // Per heap, the placed requests by lifetime: each placement asks only about the requests that
    // are live with it, so the plan costs what the overlaps cost, not what all pairs would.
    std::vector<LifetimeIndex>& placed = scratch.placed;
    std::vector<Range>& busy = scratch.busy;
    for (uint32_t index : order) {
        const PlacementRequest& request = requests[index];
        uint32_t heap = 0;
        for (; heap < plan.heaps.size(); ++heap) {
            if (plan.heaps[heap].memoryTypeBits & request.requirements.memoryTypeBits) break;
        }
        if (heap == plan.heaps.size()) {
            plan.heaps.push_back({0, request.requirements.memoryTypeBits});
            if (heap < placed.size()) {
                placed[heap].reset(passCount);
            } else {
                placed.emplace_back(passCount);
            }
        }

        busy.clear();
        placed[heap].forEachOverlapping(request.firstPass, request.lastPass, [&](uint32_t other) {
            const VkDeviceSize begin = plan.placements[other].offset;
            busy.push_back({begin, begin + requests[other].requirements.size});
        });
        const VkDeviceSize offset = lowestFreeOffset(busy, request.requirements.size, request.requirements.alignment);
        plan.placements[index] = {heap, offset};
        plan.heaps[heap].size = std::max(plan.heaps[heap].size, offset + request.requirements.size);
        plan.heaps[heap].memoryTypeBits &= request.requirements.memoryTypeBits;
        placed[heap].insert(index, request.firstPass, request.lastPass);
    }
}

}  // namespace phantom::graph
