// Phantom shadows under environment light: a receiver grid covering the view multiplies a camera
// image by its per-vertex ratio (transfer with the object . lighting over transfer without it),
// interpolated across each triangle. The CPU computes the same ratio at each vertex and
// interpolates it linearly at each pixel centre; they agree within 1/255.
#include "apps/phantom-conformance/cases.h"
#include "engine/sh/probe_io.h"
#include "engine/vk/pipelines.h"
#include "passes/camera_state.h"
#include "passes/readback.h"
#include "passes/receiver_shadow.h"

#include <algorithm>
#include <cstring>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

constexpr int kCells = 6;
constexpr uint32_t kSize = 96;
constexpr VkFormat kFloatTarget = VK_FORMAT_R32G32B32A32_SFLOAT;
const glm::vec3 kCamera{0.8f, 0.6f, 0.4f};

double ratioAt(double x, double y) { return 0.3 + 0.6 * (x + 1) / 2 * (y + 1) / 2; }  // x, y in NDC

}  // namespace

CaseResult runReceiverShadowAttenuation(vk::Context& context) {
    const sh::ShRgb lighting = sh::project(sh::loadProbe(caseDataDirectory() / "hdr" / "probulator_uffizi.hdr"), 3);
    // Per vertex: transfer without the object (varied, higher bands included) and with it (the
    // ratio times that); the stored uniform ratio is deliberately wrong, so only the
    // lighting-weighted path can pass.
    const int side = kCells + 1;
    std::vector<glm::vec4> positions;
    std::vector<float> bake;
    for (int i = 0; i < side; ++i) {
        for (int j = 0; j < side; ++j) {
            const float x = -1.0f + 2.0f * static_cast<float>(j) / kCells, y = -1.0f + 2.0f * static_cast<float>(i) / kCells;
            positions.emplace_back(x, y, 0.5f, 1.0f);
            const double r = ratioAt(x, y);
            float open[9] = {1.0f, 0.2f * x, -0.1f, 0.3f * y, 0.05f, 0.0f, 0.02f * x * y, 0.0f, 0.01f};
            bake.push_back(0.0f);
            for (float t : open) bake.push_back(static_cast<float>(r) * t);
            for (float t : open) bake.push_back(t);
        }
    }
    std::vector<uint32_t> indices;
    for (int i = 0; i < kCells; ++i) {
        for (int j = 0; j < kCells; ++j) {
            const auto a = static_cast<uint32_t>(i * side + j), b = a + 1, c = a + static_cast<uint32_t>(side), d = c + 1;
            indices.insert(indices.end(), {a, c, b, b, c, d});
        }
    }
    std::vector<glm::vec4> coefficients;
    for (const glm::dvec3& c : lighting.coefficients) coefficients.emplace_back(glm::vec3(c), 0.0f);
    auto upload = [&](const void* data, size_t bytes, VkBufferUsageFlags usage, const char* name) {
        vk::Buffer buffer(context, {bytes, usage, vk::HostAccess::Upload, {}}, name);
        std::memcpy(buffer.mapped(), data, bytes);
        return buffer;
    };
    vk::Buffer positionBuffer = upload(positions.data(), positions.size() * 16, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "receiver_positions");
    vk::Buffer indexBuffer = upload(indices.data(), indices.size() * 4, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "receiver_indices");
    vk::Buffer bakeBuffer = upload(bake.data(), bake.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "receiver_bake");
    vk::Buffer lightingBuffer = upload(coefficients.data(), coefficients.size() * 16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "lighting");
    vk::Buffer readback(context, {VkDeviceSize{kSize} * kSize * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}},
                        "readback");

    passes::ReceiverShadowPass pass(context, kFloatTarget);
    GraphBuilder graph;
    ImportDesc vertexImport, indexImport, storageImport;
    vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    indexImport.bufferUsage = VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
    storageImport.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    passes::Receiver receiver;
    receiver.positions = graph.importBuffer("receiver_positions", positionBuffer.size(), vertexImport);
    receiver.indices = graph.importBuffer("receiver_indices", indexBuffer.size(), indexImport);
    receiver.bake = graph.importBuffer("receiver_bake", bakeBuffer.size(), storageImport);
    receiver.vertexCount = static_cast<uint32_t>(positions.size());
    receiver.indexCount = static_cast<uint32_t>(indices.size());
    receiver.bakedBands = 3;
    const BufferRef lightingRef = graph.importBuffer("lighting", lightingBuffer.size(), storageImport);
    const BufferRef readbackRef = graph.importBuffer("readback", readback.size(), readbackImport());
    ImageRef image = graph.createImage("camera", {kFloatTarget, kSize, kSize, 1, false});
    graph.addPass("camera", QueueClass::Graphics, false, [&](PassBuilder& p) {
        image = p.write(image, Access::ColorAttachment, LoadOp::Clear, ClearValue{{kCamera.r, kCamera.g, kCamera.b, 1.0f}});
    });
    // Positions are clip coordinates already: an identity camera.
    const BufferRef cameraState = passes::addCameraStateUpload(graph, passes::fixedCamera(glm::dmat4(1.0), glm::dmat4(1.0)));
    image = pass.add(graph, image, receiver, lightingRef, glm::mat4(1.0f), cameraState, 3);
    graph.markOutput(passes::addReadback(graph, "readback", image, readbackRef));
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindBuffer(receiver.positions.id, positionBuffer.handle());
        executor.bindBuffer(receiver.indices->id, indexBuffer.handle());
        executor.bindBuffer(receiver.bake.id, bakeBuffer.handle());
        executor.bindBuffer(lightingRef.id, lightingBuffer.handle());
        executor.bindBuffer(readbackRef.id, readback.handle());
    });

    // Each pixel centre lies in one cell; the cell's diagonal (from vertex b to c) splits it, and
    // the ratio is linear within each triangle, interpolated from the vertex ratios.
    const auto* texels = static_cast<const float*>(readback.mapped());
    double worst = 0;
    for (uint32_t py = 0; py < kSize; ++py) {
        for (uint32_t px = 0; px < kSize; ++px) {
            const double x = (px + 0.5) / kSize * 2 - 1, y = (py + 0.5) / kSize * 2 - 1;
            const double fx = (x + 1) / 2 * kCells, fy = (y + 1) / 2 * kCells;
            const int j = std::min(kCells - 1, static_cast<int>(fx)), i = std::min(kCells - 1, static_cast<int>(fy));
            const double u = fx - j, v = fy - i;
            auto vertexRatio = [&](int di, int dj) {
                return ratioAt(-1.0 + 2.0 * (j + dj) / kCells, -1.0 + 2.0 * (i + di) / kCells);
            };
            const double ratio = u + v <= 1 ? vertexRatio(0, 0) + u * (vertexRatio(0, 1) - vertexRatio(0, 0)) +
                                                  v * (vertexRatio(1, 0) - vertexRatio(0, 0))
                                            : vertexRatio(1, 1) + (1 - u) * (vertexRatio(1, 0) - vertexRatio(1, 1)) +
                                                  (1 - v) * (vertexRatio(0, 1) - vertexRatio(1, 1));
            for (int c = 0; c < 3; ++c) {
                worst = std::max(worst, std::abs(texels[4 * (size_t{py} * kSize + px) + c] - kCamera[c] * ratio));
            }
        }
    }
    CaseResult result;
    result.error = worst;
    result.tolerance = 1.0 / 255.0;
    result.passed = worst <= result.tolerance;
    result.detail = std::to_string(kSize * kSize) + " px under a " + std::to_string(kCells) + "x" + std::to_string(kCells) +
                    " receiver, ratios 0.3..0.9";
    return result;
}

}  // namespace phantom::conformance
