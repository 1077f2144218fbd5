// Virtual content animated on the GPU: a compute pass writes the three vertices of a triangle
// turned a little further each frame; the composite pass draws them. It stands in for the GPU
// particle systems and skinned meshes of later passes, and exercises compute -> vertex input
// across lanes.
//   reads:  nothing
//   writes: triangle_vertices (transient storage buffer, 3 x vec4)
//   records: one dispatch of one workgroup
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"

namespace phantom::passes {

struct SpinTriangle {
    float centerX = 0.0f;
    float centerY = 0.0f;
    float radius = 0.5f;
    float radiansPerFrame = 0.05f;
};

class SpinTrianglePass {
public:
    explicit SpinTrianglePass(const vk::Context& context);
    graph::BufferRef add(graph::GraphBuilder& graph, const SpinTriangle& triangle);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
