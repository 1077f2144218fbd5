// The aliasing plan against its invariants, checked pair by pair on random lifetimes and sizes.
#include "engine/graph/memory_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace phantom::graph {
namespace {

TEST(MemoryPlan, DisjointLifetimesShareOneRange) {
    std::vector<PlacementRequest> requests{{0, 1, {4096, 256, 1}}, {2, 3, {4096, 256, 1}}, {4, 4, {1024, 256, 1}}};
    MemoryPlan plan = planMemory(requests);
    ASSERT_EQ(plan.heaps.size(), 1u);
    EXPECT_EQ(plan.heaps[0].size, 4096u);
    for (const Placement& p : plan.placements) EXPECT_EQ(p.offset, 0u);
}

TEST(MemoryPlan, OverlappingLifetimesAreStackedAndAligned) {
    std::vector<PlacementRequest> requests{{0, 2, {1000, 1, 1}}, {1, 3, {3000, 4096, 1}}};
    MemoryPlan plan = planMemory(requests);
    // The larger goes first at 0; the smaller must start past it.
    EXPECT_EQ(plan.placements[1].offset, 0u);
    EXPECT_EQ(plan.placements[0].offset, 3000u);
    EXPECT_EQ(plan.heaps[0].size, 4000u);
}

TEST(MemoryPlan, IncompatibleMemoryTypesGoToSeparateHeaps) {
    std::vector<PlacementRequest> requests{{0, 0, {64, 1, 0b01}}, {1, 1, {64, 1, 0b10}}};
    MemoryPlan plan = planMemory(requests);
    ASSERT_EQ(plan.heaps.size(), 2u);
    EXPECT_NE(plan.placements[0].heap, plan.placements[1].heap);
}

TEST(MemoryPlan, RandomPlansNeverOverlapLiveResources) {
    std::mt19937 random(7);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<PlacementRequest> requests;
        const int count = 1 + static_cast<int>(random() % 24);
        VkDeviceSize total = 0;
        for (int i = 0; i < count; ++i) {
            uint32_t first = static_cast<uint32_t>(random() % 20), length = static_cast<uint32_t>(random() % 6);
            VkDeviceSize size = 1 + random() % 100000, alignment = VkDeviceSize{1} << (random() % 17);
            requests.push_back({first, first + length, {size, alignment, 1}});
            total += size;
        }
        MemoryPlan plan = planMemory(requests);
        ASSERT_EQ(plan.heaps.size(), 1u);
        EXPECT_LE(plan.heaps[0].size, total + 24 * 65536);
        for (size_t i = 0; i < requests.size(); ++i) {
            const Placement& a = plan.placements[i];
            EXPECT_EQ(a.offset % requests[i].requirements.alignment, 0u);
            EXPECT_LE(a.offset + requests[i].requirements.size, plan.heaps[0].size);
            for (size_t j = i + 1; j < requests.size(); ++j) {
                if (!lifetimesOverlap(requests[i], requests[j])) continue;
                const Placement& b = plan.placements[j];
                bool disjoint = a.offset + requests[i].requirements.size <= b.offset ||
                                b.offset + requests[j].requirements.size <= a.offset;
                EXPECT_TRUE(disjoint) << "trial " << trial << ": live resources " << i << " and " << j << " overlap";
            }
        }
    }
}

// The greedy rule of memory_plan.h, written out the slow and obvious way: every placed request is
// checked against every other. The plan must place exactly as this does (so it needs no more memory
// than the rule gives) however it finds the overlapping lifetimes.
MemoryPlan bruteForcePlan(const std::vector<PlacementRequest>& requests) {
    MemoryPlan plan;
    plan.placements.resize(requests.size());
    std::vector<size_t> order(requests.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return requests[a].requirements.size > requests[b].requirements.size;
    });
    std::vector<size_t> placed;
    for (size_t index : order) {
        const MemoryRequirements& want = requests[index].requirements;
        uint32_t heap = 0;
        while (heap < plan.heaps.size() && !(plan.heaps[heap].memoryTypeBits & want.memoryTypeBits)) ++heap;
        if (heap == plan.heaps.size()) plan.heaps.push_back({0, want.memoryTypeBits});
        // Try every aligned candidate offset (0 and the aligned end of each overlapping neighbour),
        // lowest first, until one misses every live neighbour.
        std::vector<VkDeviceSize> candidates{0};
        for (size_t other : placed) {
            const VkDeviceSize end = plan.placements[other].offset + requests[other].requirements.size;
            candidates.push_back((end + want.alignment - 1) / want.alignment * want.alignment);
        }
        std::sort(candidates.begin(), candidates.end());
        for (VkDeviceSize offset : candidates) {
            bool free = true;
            for (size_t other : placed) {
                const bool live = requests[index].firstPass <= requests[other].lastPass &&
                                  requests[other].firstPass <= requests[index].lastPass;
                const VkDeviceSize begin = plan.placements[other].offset;
                const VkDeviceSize end = begin + requests[other].requirements.size;
                if (plan.placements[other].heap == heap && live && offset < end && begin < offset + want.size) {
                    free = false;
                    break;
                }
            }
            if (!free) continue;
            plan.placements[index] = {heap, offset};
            break;
        }
        plan.heaps[heap].size = std::max(plan.heaps[heap].size, plan.placements[index].offset + want.size);
        plan.heaps[heap].memoryTypeBits &= want.memoryTypeBits;
        placed.push_back(index);
    }
    return plan;
}

// Random lifetimes over up to 300 passes, sizes over four orders of magnitude, alignments up to
// 64 KiB and three memory-type masks (two compatible, one not): the plan must keep every pair of
// live requests in one heap apart, align every offset, give each heap a type every member accepts,
// and need exactly the memory of the brute-force rule above.
TEST(MemoryPlan, RandomPlansMatchTheBruteForceRule) {
    std::mt19937 random(2026);
    const uint32_t typeMasks[] = {0b0011, 0b0110, 0b1000};
    for (int trial = 0; trial < 300; ++trial) {
        std::vector<PlacementRequest> requests;
        const uint32_t passes = 1 + static_cast<uint32_t>(random() % 300);
        const size_t count = 1 + random() % 160;
        for (size_t i = 0; i < count; ++i) {
            const uint32_t first = static_cast<uint32_t>(random() % passes);
            const uint32_t longest = random() % 8 == 0 ? passes : 6;
            const uint32_t last = std::min(passes - 1, first + static_cast<uint32_t>(random() % longest));
            const VkDeviceSize size = 1 + random() % (VkDeviceSize{1} << (4 + random() % 14));
            const VkDeviceSize alignment = VkDeviceSize{1} << (random() % 17);
            requests.push_back({first, last, {size, alignment, typeMasks[random() % 3]}});
        }
        const MemoryPlan plan = planMemory(requests);
        const MemoryPlan reference = bruteForcePlan(requests);
        ASSERT_EQ(plan.heaps.size(), reference.heaps.size()) << "trial " << trial;
        for (size_t h = 0; h < plan.heaps.size(); ++h) {
            EXPECT_EQ(plan.heaps[h].size, reference.heaps[h].size) << "trial " << trial << " heap " << h;
            EXPECT_EQ(plan.heaps[h].memoryTypeBits, reference.heaps[h].memoryTypeBits) << "trial " << trial;
            EXPECT_NE(plan.heaps[h].memoryTypeBits, 0u) << "trial " << trial;
        }
        for (size_t i = 0; i < requests.size(); ++i) {
            const Placement& a = plan.placements[i];
            const MemoryRequirements& want = requests[i].requirements;
            EXPECT_EQ(a.heap, reference.placements[i].heap) << "trial " << trial << " request " << i;
            EXPECT_EQ(a.offset, reference.placements[i].offset) << "trial " << trial << " request " << i;
            ASSERT_LT(a.heap, plan.heaps.size());
            EXPECT_EQ(a.offset % want.alignment, 0u);
            EXPECT_LE(a.offset + want.size, plan.heaps[a.heap].size);
            EXPECT_EQ(plan.heaps[a.heap].memoryTypeBits & want.memoryTypeBits, plan.heaps[a.heap].memoryTypeBits)
                << "trial " << trial << ": heap " << a.heap << " has a memory type request " << i << " cannot use";
            for (size_t j = i + 1; j < requests.size(); ++j) {
                const Placement& b = plan.placements[j];
                const bool live = requests[i].firstPass <= requests[j].lastPass &&
                                  requests[j].firstPass <= requests[i].lastPass;
                if (a.heap != b.heap || !live) continue;
                const bool apart = a.offset + want.size <= b.offset || b.offset + requests[j].requirements.size <= a.offset;
                EXPECT_TRUE(apart) << "trial " << trial << ": live requests " << i << " and " << j << " share memory";
            }
        }
    }
}

}  // namespace
}  // namespace phantom::graph
