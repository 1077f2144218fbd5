#include "passes/shadow_mask.h"

#include "engine/graph/execute.h"
#include "passes/fullscreen_draw.h"

namespace phantom::passes {

using namespace phantom::graph;

vk::GraphicsPipelineDesc stencilCountZeroDesc(const std::string& fragmentShader, VkFormat depthStencilFormat,
                                              VkFormat maskFormat) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "fullscreen.vert";
    desc.fragmentShader = fragmentShader;
    desc.colorFormats = {maskFormat};
    desc.depthFormat = desc.stencilFormat = depthStencilFormat;
    desc.stencilTest = true;
    desc.stencilFront = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_EQUAL, 0xff, 0, 0};
    desc.stencilBack = desc.stencilFront;
    return desc;
}

ShadowMaskPass::ShadowMaskPass(const vk::Context& context, VkFormat depthStencilFormat, VkFormat maskFormat)
    : layout_(context, {}, 0, 0, "shadow_mask.layout"),
      pipeline_(context, layout_, stencilCountZeroDesc("shadow_mask.frag", depthStencilFormat, maskFormat), "shadow_mask") {}

ImageRef ShadowMaskPass::add(GraphBuilder& graph, const std::string& name, ImageRef depthStencil, ImageRef mask) {
    graph.addPass("shadow_mask." + name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(depthStencil, Access::DepthRead);
        mask = pass.write(mask, Access::ColorAttachment, LoadOp::Clear, ClearValue{});
        return [this](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle(ctx.viewMask));
            drawFullscreen(ctx.cmd);
        };
    });
    return mask;
}

}  // namespace phantom::passes
