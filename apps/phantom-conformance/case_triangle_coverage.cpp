// (a) A triangle's coverage against the analytic coverage: every pixel centre inside the three
// edges (computed in double on the CPU) is lit, every other is not; pixels whose centre lies
// within the rasteriser's vertex snapping of an edge are excused. The covered count must also
// match the triangle's exact area to within half its perimeter.
#include "apps/phantom-conformance/case_passes.h"
#include "apps/phantom-conformance/conformance_case.h"
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/reference_raster.h"
#include "passes/readback.h"

#include <cstring>

namespace phantom::conformance {

using namespace phantom::graph;

CaseResult checkCoverage(const uint8_t* rgba, const CoverageReference& reference, uint32_t width, uint32_t height) {
    size_t mismatched = 0, excused = 0, covered = 0;
    for (size_t i = 0; i < size_t{width} * height; ++i) {
        const bool lit = rgba[4 * i] > 127;
        covered += lit ? 1 : 0;
        if (lit == (reference.covered[i] != 0)) continue;
        if (reference.uncertain[i]) {
            ++excused;
        } else {
            ++mismatched;
        }
    }
    CaseResult result;
    const double areaError = std::abs(static_cast<double>(covered) - reference.areaPixels);
    result.error = static_cast<double>(mismatched);
    result.tolerance = 0;
    result.passed = mismatched == 0 && areaError <= 0.5 * reference.perimeterPixels;
    result.detail = std::to_string(covered) + " px covered, exact area " + std::to_string(reference.areaPixels) +
                    ", " + std::to_string(excused) + " edge px excused";
    return result;
}

CaseResult runTriangleCoverage(vk::Context& context) {
    const uint32_t width = 256, height = 192;
    const std::array<Vec2, 3> triangle{{{-0.71, -0.63}, {0.83, -0.22}, {-0.12, 0.77}}};
    vk::Buffer vertices(context, {3 * 16, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vk::HostAccess::Upload, {}}, "vertices");
    float positions[12];
    for (int i = 0; i < 3; ++i) {
        positions[4 * i + 0] = static_cast<float>(triangle[i].x);
        positions[4 * i + 1] = static_cast<float>(triangle[i].y);
        positions[4 * i + 2] = 0.5f;
        positions[4 * i + 3] = 1.0f;
    }
    std::memcpy(vertices.mapped(), positions, sizeof(positions));
    vk::Buffer readback(context, {VkDeviceSize{width} * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  vk::HostAccess::Readback, {}},
                        "readback");

    FlatTrianglePass draw(context);
    GraphBuilder graph;
    ImportDesc vertexImport;
    vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    BufferRef vertexRef = graph.importBuffer("vertices", vertices.size(), vertexImport);
    BufferRef readbackRef = graph.importBuffer("readback", readback.size(), readbackImport());
    ImageRef target = draw.add(graph, vertexRef, graph.createImage("target", {kColorFormat, width, height, 1, false}));
    graph.markOutput(passes::addReadback(graph, "readback", target, readbackRef));
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindBuffer(vertexRef.id, vertices.handle());
        executor.bindBuffer(readbackRef.id, readback.handle());
    });
    return checkCoverage(static_cast<const uint8_t*>(readback.mapped()), referenceCoverage(triangle, width, height,
                                           rasterSnapPixels(context.properties().limits.subPixelPrecisionBits)),
                         width, height);
}

}  // namespace phantom::conformance
