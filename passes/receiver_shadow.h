// The paper's phantom shadows under environment light: camera pixels covered by a baked receiver
// (a real surface's phantom) are multiplied by the interpolated ratio of its irradiance with the
// virtual object to without it, under the current probe.
//   reads:  receiver positions (vertex buffer), indices, the receiver bake (storage buffer),
//           the probe's SH coefficients (storage buffer), the camera state (the view's
//           clip-from-world; nothing drawn while virtual content is hidden)
//   writes: the colour target, by multiplicative blending (destination x ratio); when made with a
//           depth format it tests (read-only) against the phantoms' depth, so a real object in
//           front of the receiver keeps its pixels
//   records: one draw per receiver
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/draw_mesh.h"

#include <glm/glm.hpp>

#include <optional>

namespace phantom::passes {

struct Receiver {
    graph::BufferRef positions;
    std::optional<graph::BufferRef> indices;
    graph::BufferRef bake;  // 1 + 2 x coefficients floats per vertex (phantom-bake --receiver)
    uint32_t vertexCount = 0;
    uint32_t indexCount = 0;
    uint32_t bakedBands = 0;
};

class ReceiverShadowPass {
public:
    // `viewMask`: multiview (passes/multiview.h) over per-view attachments; 0 for one view.
    ReceiverShadowPass(const vk::Context& context, VkFormat colorFormat, VkFormat depthFormat = VK_FORMAT_UNDEFINED,
                       uint32_t viewMask = 0);
    graph::ImageRef add(graph::GraphBuilder& graph, graph::ImageRef target, const Receiver& receiver,
                           graph::BufferRef lighting, const glm::mat4& worldFromModel, graph::BufferRef cameraState,
                           uint32_t bands);
    // Tested against the phantoms' depth.
    ColorDepth addDepthTested(graph::GraphBuilder& graph, ColorDepth target, const Receiver& receiver,
                              graph::BufferRef lighting, const glm::mat4& worldFromModel, graph::BufferRef cameraState,
                              uint32_t bands, const std::string& name);

private:
    void declare(graph::PassBuilder& pass, const Receiver& receiver, graph::BufferRef lighting,
                 graph::BufferRef cameraState, uint32_t bands) const;
    void record(const graph::PassContext& ctx, const Receiver& receiver, graph::BufferRef lighting, graph::BufferRef cameraState,
                const glm::mat4& worldFromModel, uint32_t bands) const;

    VkFormat depthFormat_;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
