// The aliasing plan against its invariants, checked pair by pair on random lifetimes and sizes.
#include "engine/graph/memory_plan.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace phantom::graph
