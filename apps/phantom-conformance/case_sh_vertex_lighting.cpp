// SH vertex lighting of the bunny: transfer baked with Embree, lighting projected from a real
// probe, evaluated in the vertex stage, against the same dot products on the CPU, within 1/255 of
// the largest radiance. Every vertex is drawn as a point on its own pixel, so the read-back image
// holds exactly the vertex stage's outputs, at the baked order and at a lowered one.
#include "apps/phantom-conformance/cases.h"
#include "engine/bake/transfer_bake.h"
#include "engine/sh/lighting_order.h"
#include "engine/sh/probe_io.h"
#include "passes/camera_state.h"
#include "passes/readback.h"
#include "passes/sh_vertex_lighting.h"

#include <algorithm>
#include <cstring>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr uint32_t kGridWidth = 64;
constexpr VkFormat kFloatTarget = VK_FORMAT_R32G32B32A32_SFLOAT;

template <typename T>
vk::Buffer hostBuffer(const vk::Context& context, const std::vector<T>& data, VkBufferUsageFlags usage, const std::string& name) {
    vk::Buffer buffer(context, {data.size() * sizeof(T), usage, vk::HostAccess::Upload, {}}, name);
    std::memcpy(buffer.mapped(), data.data(), data.size() * sizeof(T));
    return buffer;
}

}  // namespace

CaseResult runShVertexLightingBunny(vk::Context& context) {
    const scene::Mesh bunny = scene::loadMesh(caseDataDirectory() / "meshes" / "probulator_bunny.obj");
    bake::BakeOptions options;
    options.order = 3;
    options.samples = 64;
    const std::vector<float> transfer = bake::bakeTransfer(bunny, {&bunny}, options, 0, bunny.positions.size());
    sh::ShRgb lighting = sh::project(sh::loadProbe(caseDataDirectory() / "hdr" / "openexr_KernerEnvLatLong.exr"), 3);
    // Scale the probe so the brightest vertex has radiance 0.9: the 1/255 tolerance is then 8-bit.
    double brightest = 0;
    for (const glm::dvec3& r : sh::vertexRadiance(transfer, 9, lighting, glm::dvec3(1.0), 3)) {
        brightest = std::max({brightest, r.x, r.y, r.z});
    }
    for (glm::dvec3& c : lighting.coefficients) c *= 0.9 / brightest;

    const auto vertices = static_cast<uint32_t>(bunny.positions.size());
    const uint32_t height = (vertices + kGridWidth - 1) / kGridWidth;
    std::vector<glm::vec4> points(vertices);
    for (uint32_t v = 0; v < vertices; ++v) {
        const auto column = static_cast<float>(v % kGridWidth), row = static_cast<float>(v / kGridWidth);
        points[v] = {(column + 0.5f) / kGridWidth * 2 - 1, (row + 0.5f) / static_cast<float>(height) * 2 - 1, 0.5f, 1.0f};
    }
    std::vector<glm::vec4> coefficients;
    for (const glm::dvec3& c : lighting.coefficients) coefficients.emplace_back(glm::vec3(c), 0.0f);
    vk::Buffer pointBuffer = hostBuffer(context, points, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "points");
    vk::Buffer transferBuffer = hostBuffer(context, transfer, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "transfer");
    vk::Buffer lightingBuffer = hostBuffer(context, coefficients, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "lighting");
    const VkDeviceSize imageBytes = VkDeviceSize{kGridWidth} * height * 16;
    vk::Buffer readFull(context, {imageBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "read_full");
    vk::Buffer readLow(context, {imageBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}}, "read_low");

    passes::ShVertexLightingPass pass(context, kFloatTarget, VK_FORMAT_UNDEFINED, VK_PRIMITIVE_TOPOLOGY_POINT_LIST);
    GraphBuilder graph;
    ImportDesc vertexImport, storageImport;
    vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    storageImport.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    passes::ShObject object;
    object.positions = graph.importBuffer("points", pointBuffer.size(), vertexImport);
    object.transfer = graph.importBuffer("transfer", transferBuffer.size(), storageImport);
    object.vertexCount = vertices;
    object.transferStride = 9;
    object.bakedBands = 3;
    const BufferRef lightingRef = graph.importBuffer("lighting", lightingBuffer.size(), storageImport);
    const BufferRef fullRef = graph.importBuffer("read_full", imageBytes, readbackImport());
    const BufferRef lowRef = graph.importBuffer("read_low", imageBytes, readbackImport());
    const ImageDesc targetDesc{kFloatTarget, kGridWidth, height, 1, false};
    // The points are clip coordinates already: an identity camera.
    const BufferRef cameraState = passes::addCameraStateUpload(graph, passes::fixedCamera(glm::dmat4(1.0), glm::dmat4(1.0)));
    ImageRef full = pass.add(graph, graph.createImage("full", targetDesc), object, lightingRef, {glm::mat4(1.0f), glm::vec3(1.0f), 3},
                                cameraState, LoadOp::Clear, "sh_lighting_order3");
    ImageRef low = pass.add(graph, graph.createImage("low", targetDesc), object, lightingRef, {glm::mat4(1.0f), glm::vec3(1.0f), 2},
                               cameraState, LoadOp::Clear, "sh_lighting_order2");
    graph.markOutput(passes::addReadback(graph, "read_full", full, fullRef));
    graph.markOutput(passes::addReadback(graph, "read_low", low, lowRef));
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindBuffer(object.positions.id, pointBuffer.handle());
        executor.bindBuffer(object.transfer.id, transferBuffer.handle());
        executor.bindBuffer(lightingRef.id, lightingBuffer.handle());
        executor.bindBuffer(fullRef.id, readFull.handle());
        executor.bindBuffer(lowRef.id, readLow.handle());
    });

    double worst = 0;
    for (auto [buffer, bands] : {std::pair{&readFull, 3}, std::pair{&readLow, 2}}) {
        const std::vector<glm::dvec3> expected = sh::vertexRadiance(transfer, 9, lighting, glm::dvec3(1.0), bands);
        const auto* texels = static_cast<const float*>(buffer->mapped());
        for (uint32_t v = 0; v < vertices; ++v) {
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(texels[4 * v + c] - expected[v][c]));
        }
    }
    const std::vector<sh::OrderError> errors = sh::errorByOrder(transfer, 9, 3, lighting, glm::dvec3(1.0));
    CaseResult result;
    result.error = worst;
    result.tolerance = 1.0 / 255.0;
    result.passed = worst <= result.tolerance;
    result.detail = std::to_string(vertices) + " vertices at orders 3 and 2; order 2 differs from 3 by " +
                    std::to_string(errors[1].maxError * 100) + "% of the brightest, lowest order within 1/255: " +
                    std::to_string(sh::lowestOrderMeeting(errors, 1.0 / 255.0));
    return result;
}

}  // namespace phantom::conformance
