// The paper's phantom models: real objects' stand-ins drawn into depth only, so that the camera
// image shows through them and they still hide the virtual objects behind them (a virtual person
// inside a building is seen only through its doorways).
//   reads:  each phantom's positions (vertex buffer) and indices, the camera state (its view's
//           clip-from-world; nothing drawn while virtual content is hidden)
//   writes: the scene depth (cleared to the far plane first)
//   records: one depth-only draw per phantom
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/draw_mesh.h"

#include <glm/mat4x4.hpp>

#include <vector>

namespace phantom::passes {

struct PhantomMesh {
    graph::BufferRef positions;  // vec4 per vertex
    std::optional<graph::BufferRef> indices;
    uint32_t vertexCount = 0;
    uint32_t indexCount = 0;
    glm::mat4 worldFromModel{1.0f};
};

class PhantomDepthPass {
public:
    // `viewMask`: multiview (passes/multiview.h) over per-view attachments; 0 for one view.
    PhantomDepthPass(const vk::Context& context, VkFormat depthFormat, uint32_t viewMask = 0);
    graph::ImageRef add(graph::GraphBuilder& graph, graph::ImageRef depth, std::vector<PhantomMesh> phantoms,
                           graph::BufferRef cameraState);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
