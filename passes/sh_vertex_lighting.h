// Environment lighting of virtual objects by precomputed radiance transfer (Sloan et al. 2002):
// in the vertex stage, irradiance = transfer . lighting per channel; radiance = albedo / pi x that.
//   reads:  positions (vertex buffer), indices (index buffer, optional), the object's transfer
//           (storage buffer, from phantom-bake), the probe's SH coefficients (storage buffer, rgb in
//           vec4 per coefficient), the camera state (the view's clip-from-world; nothing drawn
//           while virtual content is hidden)
//   writes: the colour target, and the depth buffer it tests against when made with a depth format
//   records: one draw per object, with the lighting order pushed as a constant (any order up to the
//           baked one: the speed/accuracy knob)
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/draw_mesh.h"

#include <glm/glm.hpp>

#include <optional>

namespace phantom::passes {

struct ShObject {
    graph::BufferRef positions;  // vec4 per vertex
    std::optional<graph::BufferRef> indices;  // uint32
    graph::BufferRef transfer;
    uint32_t vertexCount = 0;
    uint32_t indexCount = 0;
    uint32_t transferStride = 0;  // floats per vertex (the baked order squared)
    uint32_t bakedBands = 0;
};

struct ShDraw {
    glm::mat4 worldFromModel{1.0f};  // a scene constant; the view comes from the camera state
    glm::vec3 albedo{1.0f};
    uint32_t bands = 3;  // lighting order used now, at most the baked one
};

class ShVertexLightingPass {
public:
    // `viewMask`: multiview (passes/multiview.h) over per-view attachments; 0 for one view.
    ShVertexLightingPass(const vk::Context& context, VkFormat colorFormat, VkFormat depthFormat,
                         VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, uint32_t viewMask = 0);
    graph::ImageRef add(graph::GraphBuilder& graph, graph::ImageRef target, const ShObject& object,
                           graph::BufferRef lighting, const ShDraw& draw, graph::BufferRef cameraState,
                           graph::LoadOp load = graph::LoadOp::Load, const std::string& name = "sh_vertex_lighting");
    // Drawn depth-tested against `depth` (the phantoms' depth: real objects hide virtual ones).
    ColorDepth addDepthTested(graph::GraphBuilder& graph, ColorDepth target, const ShObject& object,
                              graph::BufferRef lighting, const ShDraw& draw, graph::BufferRef cameraState,
                              const std::string& name);

private:
    void record(const graph::PassContext& ctx, const ShObject& object, graph::BufferRef lighting, graph::BufferRef cameraState,
                const ShDraw& draw) const;
    static void checkBands(const ShObject& object, const ShDraw& draw);

    VkFormat depthFormat_;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
