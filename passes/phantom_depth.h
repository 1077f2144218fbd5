// The paper's phantom models: real objects' stand-ins drawn into depth only, so that the camera
// image shows through them and they still hide the virtual objects behind them (a virtual person
// inside a building is seen only through its doorways).
//   reads:  each phantom's positions (vertex buffer) and indices
//   writes: the scene depth (cleared to the far plane first)
//   records: one depth-only draw per phantom, at this frame's transform (none while tracking is lost)
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "passes/draw_mesh.h"

#include <vector>

namespace phantom::passes {

struct PhantomMesh {
    graph::BufferRef positions;  // vec4 per vertex
    std::optional<graph::BufferRef> indices;
    uint32_t vertexCount = 0;
    uint32_t indexCount = 0;
    LiveTransform transform;
};

class PhantomDepthPass {
public:
    PhantomDepthPass(const vk::Context& context, VkFormat depthFormat);
    graph::ImageRef add(graph::GraphBuilder& graph, graph::ImageRef depth, std::vector<PhantomMesh> phantoms);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
