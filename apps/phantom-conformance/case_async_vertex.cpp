// (b) A compute pass on the async lane writes a vertex buffer that a later graphics pass draws:
// the schedule must put the compute pass on its own lane and make the graphics batch wait for it
// by semaphore, and the drawn triangle must cover exactly the pixels the CPU computes from the
// same vertex formula.
#include "apps/phantom-conformance/case_passes.h"
#include "apps/phantom-conformance/cases.h"
#include "passes/readback.h"
#include "passes/spin_triangle.h"

#include <cmath>

namespace phantom::conformance {

using namespace phantom::graph;

double spinTriangleUncertainPixels(const vk::Context& context, double radius, uint32_t width, uint32_t height) {
    const double trigError = radius * std::ldexp(1.0, -11) * 0.5 * std::hypot(double(width), double(height));
    return rasterSnapPixels(context.properties().limits.subPixelPrecisionBits) + trigError;
}

CaseResult runAsyncComputeFeedsVertexStage(vk::Context& context) {
    const uint32_t width = 200, height = 200;
    const passes::SpinTriangle spin{0.07f, -0.04f, 0.66f, 0.05f};
    vk::Buffer readback(context, {VkDeviceSize{width} * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  vk::HostAccess::Readback, {}},
                        "readback");
    passes::SpinTrianglePass compute(context);
    FlatTrianglePass draw(context);
    GraphBuilder graph;
    BufferRef readbackRef = graph.importBuffer("readback", readback.size(), readbackImport());
    BufferRef vertices = compute.add(graph, spin);
    ImageRef target = draw.add(graph, vertices, graph.createImage("target", {kColorFormat, width, height, 1, false}));
    graph.markOutput(passes::addReadback(graph, "readback", target, readbackRef));
    CompiledGraph compiled = runOneFrame(context, graph.take(),
                                         [&](Executor& executor) { executor.bindBuffer(readbackRef.id, readback.handle()); });

    const CompiledPass& producer = compiled.passes.front();
    const Batch& consumer = compiled.batches.at(compiled.passes.at(1).batch);
    const bool scheduled = producer.name == "spin_triangle" && producer.lane == Lane::AsyncCompute &&
                           consumer.lane == Lane::Graphics && consumer.waits.size() == 1 &&
                           consumer.waits[0].lane == Lane::AsyncCompute &&
                           (consumer.waits[0].stages & VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT);

    // spin_triangle.comp at frame 0: vertex i at angle 2 pi i / 3 around the centre.
    std::array<Vec2, 3> expected;
    for (int i = 0; i < 3; ++i) {
        const double angle = 2.0 * M_PI * i / 3.0;
        expected[i] = {spin.centerX + spin.radius * std::cos(angle), spin.centerY + spin.radius * std::sin(angle)};
    }
    CaseResult result = checkCoverage(static_cast<const uint8_t*>(readback.mapped()),
                                      referenceCoverage(expected, width, height, spinTriangleUncertainPixels(context, spin.radius, width, height)),
                                      width, height);
    if (!scheduled) {
        result.passed = false;
        result.detail += "; schedule wrong: the compute pass is not on the async lane with a semaphore wait";
    }
    return result;
}

}  // namespace phantom::conformance
