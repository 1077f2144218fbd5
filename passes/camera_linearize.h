// Camera upload, second half: 8-bit sRGB camera pixels become linear half float, the precision
// the lighting math (C = D + D*S, darken by F and restore) needs: no 8-bit step sits inside it.
//   reads:  camera_encoded (RGBA8 storage image)
//   writes: camera_linear (transient RGBA16F storage image)
//   records: one 8x8-tiled compute dispatch
// It asks for the async-compute lane.
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"

namespace phantom::passes {

class CameraLinearizePass {
public:
    explicit CameraLinearizePass(const vk::Context& context);
    graph::ResourceRef add(graph::GraphBuilder& graph, graph::ResourceRef encoded, uint32_t width, uint32_t height);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
