#include "passes/shadow_mask_bits.h"

#include "engine/graph/execute.h"
#include "passes/fullscreen_draw.h"
#include "passes/shadow_mask.h"

#include <glm/vec4.hpp>

#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

vk::GraphicsPipelineDesc resolveDesc(VkFormat depthStencilFormat, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc =
        stencilCountZeroDesc("shadow_mask_bit.frag", depthStencilFormat, ShadowMaskBitsPass::kMaskFormat);
    desc.blend = vk::GraphicsPipelineDesc::Blend::Additive;
    desc.viewMask = viewMask;
    return desc;
}

}  // namespace

ShadowMaskBitsPass::ShadowMaskBitsPass(const vk::Context& context, VkFormat depthStencilFormat, uint32_t viewMask)
    : layout_(context, {}, sizeof(glm::vec4), VK_SHADER_STAGE_FRAGMENT_BIT, "shadow_mask_bits.layout"),
      resolve_(context, layout_, resolveDesc(depthStencilFormat, viewMask), "shadow_mask_bits") {}

ImageRef ShadowMaskBitsPass::add(GraphBuilder& graph, const std::string& name, ImageRef depthStencil,
                                    ImageRef mask, const PixelRect& scissor, uint32_t slot) {
    if (slot >= kSlots) {
        throw std::invalid_argument("shadow mask: slot " + std::to_string(slot) + " of light '" + name +
                                    "' is past the mask's " + std::to_string(kSlots));
    }
    graph.addPass("shadow_mask_bits." + name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(depthStencil, Access::DepthRead);
        mask = pass.write(mask, Access::ColorAttachment, LoadOp::Load);
        glm::vec4 bit(0.0f);
        bit[int(slot / kBitsPerChannel)] = float(1u << (slot % kBitsPerChannel));
        return [this, scissor, bit](PassContext& ctx) {
            if (scissor.empty()) return;
            const VkRect2D rect{{scissor.x, scissor.y}, {scissor.width, scissor.height}};
            vkCmdSetScissor(ctx.cmd, 0, 1, &rect);
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, resolve_.handle(ctx.viewMask));
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(bit), &bit);
            drawFullscreen(ctx.cmd);
        };
    });
    return mask;
}

}  // namespace phantom::passes
