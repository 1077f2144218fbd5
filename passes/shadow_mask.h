// Stencil shadow volumes, step 4 of the paper's virtual-shadow sequence: where one light's volumes
// left the stencil count at zero, the pixel is lit. Written as a mask (1 lit, 0 in shadow) that
// the lighting and the conformance cases read; pixels with no surface are "lit" by the same rule.
//   reads:  the stencil of the depth-stencil image (read only)
//   writes: the mask (colour attachment, cleared to 0 first)
//   records: one full-screen draw, stencil test "equal 0"
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"

#include <string>

namespace phantom::passes {

// A full-screen draw that writes `fragmentShader` into `maskFormat` where the stencil count is
// 0: the step-4 test this pass and ShadowMaskBitsPass share.
vk::GraphicsPipelineDesc stencilCountZeroDesc(const std::string& fragmentShader, VkFormat depthStencilFormat,
                                              VkFormat maskFormat);

class ShadowMaskPass {
public:
    ShadowMaskPass(const vk::Context& context, VkFormat depthStencilFormat, VkFormat maskFormat);
    graph::ImageRef add(graph::GraphBuilder& graph, const std::string& name, graph::ImageRef depthStencil,
                           graph::ImageRef mask);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
