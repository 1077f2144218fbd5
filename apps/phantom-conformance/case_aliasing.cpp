// (c) Two transient images whose lifetimes do not overlap are placed in the same memory, and both
// still give exactly the content written into them: each is filled with a different pattern and
// copied out, and both copies equal the CPU's pattern.
#include "apps/phantom-conformance/case_passes.h"
#include "apps/phantom-conformance/cases.h"
#include "passes/readback.h"

#include <algorithm>

namespace phantom::conformance {

using namespace phantom::graph;

CaseResult runAliasedTransients(vk::Context& context) {
    const uint32_t width = 64, height = 48;
    const VkDeviceSize bytes = VkDeviceSize{width} * height * 4;
    vk::Buffer outA(context, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "out_a");
    vk::Buffer outB(context, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "out_b");
    FillPatternPass fill(context);
    GraphBuilder graph;
    BufferRef outARef = graph.importBuffer("out_a", bytes, readbackImport());
    BufferRef outBRef = graph.importBuffer("out_b", bytes, readbackImport());
    const ImageDesc desc{VK_FORMAT_R8G8B8A8_UINT, width, height, 1, false};
    ImageRef a = fill.add(graph, "fill_a", graph.createImage("a", desc), 11);
    graph.markOutput(passes::addReadback(graph, "copy_a", a, outARef));
    ImageRef b = fill.add(graph, "fill_b", graph.createImage("b", desc), 22);
    graph.markOutput(passes::addReadback(graph, "copy_b", b, outBRef));
    CompiledGraph compiled = runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindBuffer(outARef.id, outA.handle());
        executor.bindBuffer(outBRef.id, outB.handle());
    });

    const CompiledResource& resA = compiled.resources.at(a.id);
    const CompiledResource& resB = compiled.resources.at(b.id);
    const bool aliased = resB.heap == resA.heap && resB.offset == resA.offset &&
                         std::find(resB.aliases.begin(), resB.aliases.end(), a.id) != resB.aliases.end();
    size_t wrong = 0;
    for (auto [buffer, seed] : {std::pair{&outA, 11u}, std::pair{&outB, 22u}}) {
        const auto* pixels = static_cast<const uint8_t*>(buffer->mapped());
        for (uint32_t y = 0; y < height; ++y) {
            for (uint32_t x = 0; x < width; ++x) {
                const auto want = expectedPattern(x, y, seed);
                wrong += std::equal(want.begin(), want.end(), pixels + 4 * (size_t{y} * width + x)) ? 0 : 1;
            }
        }
    }
    CaseResult result;
    result.error = static_cast<double>(wrong);
    result.tolerance = 0;
    result.passed = aliased && wrong == 0;
    result.detail = std::string(aliased ? "b shares a's memory" : "b was NOT aliased with a") + ", " +
                    std::to_string(wrong) + " wrong pixels; heap " + std::to_string(compiled.heaps.at(0).size) +
                    " bytes for " + std::to_string(compiled.unaliasedBytes) + " unaliased";
    return result;
}

}  // namespace phantom::conformance
