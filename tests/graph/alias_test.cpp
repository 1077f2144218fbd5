// The aliases compile() records (the earlier transients whose memory a transient reuses, which order
// its first use), checked on random graphs against the rule of compile.cpp applied pair by pair:
// an earlier transient that shares memory with it is listed, unless a listed one that started after
// it ended covers all the memory the two share; and no listed one is covered that way by another.
#include "engine/graph/builder.h"
#include "engine/graph/compile.h"
#include "tests/graph/fake_devices.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace phantom::graph {
namespace {

// A chain of graphics passes: each draws a new image of a random size and samples the previous
// one and a few random earlier ones, so lifetimes vary and the memory plan stacks and reuses.
GraphDecl randomGraph(std::mt19937& random, uint32_t passes) {
    GraphBuilder graph;
    ImportDesc import;
    import.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    ImageRef output = graph.importImage("out", {VK_FORMAT_R8G8B8A8_UNORM, 64, 64, 1, false}, import);
    std::vector<ImageRef> drawn;
    for (uint32_t i = 0; i < passes; ++i) {
        graph.addPass("pass" + std::to_string(i), QueueClass::Graphics, false, [&](PassBuilder& pass) {
            std::vector<size_t> sampled;
            if (i > 0) sampled.push_back(i - 1);
            for (auto extra = random() % 3; extra > 0 && i > 1; --extra) {
                sampled.push_back(i - 1 - random() % std::min<size_t>(i, 12));
            }
            std::sort(sampled.begin(), sampled.end());
            sampled.erase(std::unique(sampled.begin(), sampled.end()), sampled.end());
            for (size_t s : sampled) pass.read(drawn[s], Access::SampledFragment);
            if (i + 1 == passes) {
                output = pass.write(output, Access::ColorAttachment, LoadOp::DontCare);
                return;
            }
            const uint32_t side = 16u << static_cast<uint32_t>(random() % 4);
            const ImageDesc desc{VK_FORMAT_R8G8B8A8_UNORM, side, side, 1, false};
            drawn.push_back(pass.write(pass.createImage("image" + std::to_string(i), desc), Access::ColorAttachment,
                                       LoadOp::DontCare));
        });
    }
    graph.markOutput(output);
    return graph.take();
}

bool shareMemory(const CompiledResource& a, const CompiledResource& b) {
    return a.heap == b.heap && a.offset < b.offset + b.size && b.offset < a.offset + a.size;
}

// Whether `later` started after `older` ended and covers the memory `older` shares with `res`.
bool covers(const CompiledResource& later, const CompiledResource& older, const CompiledResource& res) {
    const VkDeviceSize begin = std::max(older.offset, res.offset);
    const VkDeviceSize end = std::min(older.offset + older.size, res.offset + res.size);
    return older.lastPass < later.firstPass && later.offset <= begin && end <= later.offset + later.size;
}

TEST(Aliases, RandomGraphsListExactlyTheUncoveredEarlierOccupants) {
    std::mt19937 random(99);
    const DeviceDesc device = testing::fakeLavapipe();
    size_t checked = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const GraphDecl graph = randomGraph(random, 2 + static_cast<uint32_t>(random() % 120));
        const CompiledGraph compiled = compile(graph, device);
        for (const CompiledResource& res : compiled.resources) {
            if (!res.transient || !res.used) continue;
            const auto listed = [&](uint32_t r) {
                return std::find(res.aliases.begin(), res.aliases.end(), r) != res.aliases.end();
            };
            for (const CompiledResource& older : compiled.resources) {
                if (!older.transient || !older.used || older.decl == res.decl) continue;
                const bool earlier = older.lastPass < res.firstPass;
                if (!earlier || !shareMemory(older, res)) {
                    EXPECT_FALSE(listed(older.decl)) << "trial " << trial << ": " << res.name << " lists " << older.name;
                    continue;
                }
                const bool coveredByListed = std::any_of(res.aliases.begin(), res.aliases.end(), [&](uint32_t k) {
                    return k != older.decl && covers(compiled.resources[k], older, res);
                });
                EXPECT_NE(listed(older.decl), coveredByListed)
                    << "trial " << trial << ": " << res.name << " and earlier " << older.name
                    << (coveredByListed ? " is listed though a listed later one covers it" : " is neither listed nor covered");
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 1000u);  // the graphs did reuse memory, so the rule was exercised
}

}  // namespace
}  // namespace phantom::graph
