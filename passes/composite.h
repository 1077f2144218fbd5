// Composite: the real world behind, virtual content in front, into the output image.
//   reads:  the camera image (sampled in fragment: its view yields linear RGBA), triangle_vertices (vertex buffer)
//   writes: the output (imported colour attachment, sRGB: encoded by the hardware on store)
//   records: a full-screen draw sampling the camera, then the virtual triangle
// Later issues replace the flat triangle with lit virtual objects and phantoms.
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

namespace phantom::passes {

class CompositePass {
public:
    CompositePass(const vk::Context& context, VkFormat outputFormat, uint32_t viewMask);
    graph::ImageRef add(graph::GraphBuilder& graph, graph::ImageRef cameraLinear, graph::BufferRef vertices,
                           graph::ImageRef output);

private:
    vk::Sampler sampler_;
    vk::PipelineLayout layout_;
    vk::Pipeline background_;
    vk::Pipeline triangle_;
};

}  // namespace phantom::passes
