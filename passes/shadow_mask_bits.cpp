#include "passes/shadow_mask_bits.h"

#include "engine/graph/execute.h"
#include "passes/shadow_volume_stencil.h"

#include <stdexcept>
#include <vector>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

// positions.vert reads the matrix; shadow_mask_bit.frag reads the vec4 (the light's bit).
struct Push {
    glm::mat4 transform;
    glm::vec4 bit;
};

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

vk::GraphicsPipelineDesc volumeWithMask(VkFormat depthStencilFormat, StencilMode mode, bool depthClamp) {
    vk::GraphicsPipelineDesc desc = shadowVolumeDesc(depthStencilFormat, mode, depthClamp);
    desc.colorFormats = {ShadowMaskBitsPass::kMaskFormat};
    desc.colorWrites = false;
    return desc;
}

vk::GraphicsPipelineDesc resolveDesc(VkFormat depthStencilFormat) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "fullscreen.vert";
    desc.fragmentShader = "shadow_mask_bit.frag";
    desc.colorFormats = {ShadowMaskBitsPass::kMaskFormat};
    desc.blend = vk::GraphicsPipelineDesc::Blend::Additive;
    desc.depthFormat = desc.stencilFormat = depthStencilFormat;
    desc.stencilTest = true;
    desc.stencilFront = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_EQUAL, 0xff, 0, 0};
    desc.stencilBack = desc.stencilFront;
    return desc;
}

}  // namespace

ShadowMaskBitsPass::ShadowMaskBitsPass(const vk::Context& context, VkFormat depthStencilFormat)
    : layout_(context, {}, sizeof(Push), kStages, "shadow_mask_bits.layout"),
      zPass_(context, layout_, volumeWithMask(depthStencilFormat, StencilMode::ZPass, false), "shadow_mask_bits.zpass"),
      zFail_(context, layout_, volumeWithMask(depthStencilFormat, StencilMode::ZFail, supportsDepthClamp(context)),
             "shadow_mask_bits.zfail"),
      resolve_(context, layout_, resolveDesc(depthStencilFormat), "shadow_mask_bits.resolve") {}

ShadowMaskBitsPass::Written ShadowMaskBitsPass::add(GraphBuilder& graph, const std::string& name,
                                                    ResourceRef depthStencil, ResourceRef mask,
                                                    std::span<const ShadowVolume> volumes,
                                                    const glm::mat4& clipFromWorld, StencilMode mode,
                                                    const PixelRect& scissor, uint32_t slot) {
    if (slot >= kSlots) {
        throw std::invalid_argument("shadow mask: slot " + std::to_string(slot) + " of light '" + name +
                                    "' is past the mask's " + std::to_string(kSlots));
    }
    Written out;
    graph.addPass("shadow_mask_bits." + name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        for (const ShadowVolume& volume : volumes) {
            pass.read(volume.vertices, Access::VertexBuffer);
            pass.read(volume.drawCommand, Access::IndirectBuffer);
        }
        ClearValue clear{};
        clear.depthStencil = {1.0f, 0};
        out.depthStencil = pass.write(depthStencil, Access::DepthReadStencilWrite, LoadOp::Clear, clear);
        out.mask = pass.write(mask, Access::ColorAttachment, LoadOp::Load);
        std::vector<ShadowVolume> drawn(volumes.begin(), volumes.end());
        const VkPipeline volumePipeline = mode == StencilMode::ZPass ? zPass_.handle() : zFail_.handle();
        glm::vec4 bit(0.0f);
        bit[int(slot / kBitsPerChannel)] = float(1u << (slot % kBitsPerChannel));
        return [this, drawn, volumePipeline, clipFromWorld, scissor, bit](PassContext& ctx) {
            if (scissor.empty()) return;
            const VkRect2D rect{{scissor.x, scissor.y}, {scissor.width, scissor.height}};
            vkCmdSetScissor(ctx.cmd, 0, 1, &rect);
            const Push push{clipFromWorld, bit};
            vkCmdPushConstants(ctx.cmd, layout_.handle(), kStages, 0, sizeof(push), &push);
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, volumePipeline);
            for (const ShadowVolume& volume : drawn) {
                const VkBuffer vertices = ctx.buffer(volume.vertices.id);
                const VkDeviceSize offset = 0;
                vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &vertices, &offset);
                vkCmdDrawIndirect(ctx.cmd, ctx.buffer(volume.drawCommand.id), 0, 1, sizeof(VkDrawIndirectCommand));
            }
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, resolve_.handle());
            vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
        };
    });
    return out;
}

}  // namespace phantom::passes
