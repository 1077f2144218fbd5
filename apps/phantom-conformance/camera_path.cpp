#include "apps/phantom-conformance/camera_path.h"

#include "apps/phantom-conformance/conformance_case.h"
#include "engine/graph/execute.h"
#include "passes/readback.h"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>

namespace phantom::conformance {

using namespace phantom::graph;

std::vector<float> runCameraFrame(
    vk::Context& context, passes::CameraUpload& upload, const uint8_t* pixels, size_t rowBytes,
    const std::function<ImageRef(GraphBuilder&, ImageRef camera, ImageRef target)>& draw) {
    const uint32_t width = upload.width(), height = upload.height();
    const size_t texels = size_t{width} * height;
    vk::Buffer readback(context, {texels * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::HostAccess::Readback, {}},
                        "camera_path.readback");
    GraphBuilder graph;
    const ImageRef camera = upload.add(graph);
    const ImageRef target =
        draw(graph, camera, graph.createImage("camera_path.target", {VK_FORMAT_R16G16B16A16_SFLOAT, width, height, 1, false}));
    const BufferRef readbackRef = graph.importBuffer("readback", readback.size(), readbackImport());
    graph.markOutput(passes::addReadback(graph, "readback", target, readbackRef));
    Executor executor(context, 2);
    executor.setGraph(graph.take());
    const uint32_t slot = executor.beginFrame();
    upload.write(slot, pixels, rowBytes);
    upload.bind(executor, slot);
    executor.bindBuffer(readbackRef.id, readback.handle());
    executor.submitFrame();
    executor.finish();
    std::vector<float> rgba(texels * 4);
    const auto* halves = static_cast<const uint16_t*>(readback.mapped());
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = glm::unpackHalf1x16(halves[i]);
    return rgba;
}

double srgbToLinear(uint8_t encoded) {
    const double v = encoded / 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double srgbDecodeTolerance(uint8_t encoded) {
    const double below = encoded > 0 ? srgbToLinear(encoded) - srgbToLinear(uint8_t(encoded - 1)) : 1.0;
    const double above = encoded < 255 ? srgbToLinear(uint8_t(encoded + 1)) - srgbToLinear(encoded) : 1.0;
    return 0.25 * std::min(below, above) + kHalfRounding;
}

double maxSrgbDecodeTolerance() {
    double most = 0;
    for (int v = 0; v < 256; ++v) most = std::max(most, srgbDecodeTolerance(uint8_t(v)));
    return most;
}

}  // namespace phantom::conformance
