#include "passes/shadow_volume_stencil.h"

#include "engine/graph/execute.h"

#include <vector>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

bool supportsDepthClamp(const vk::Context& context) {
    VkPhysicalDeviceFeatures features;
    vkGetPhysicalDeviceFeatures(context.physicalDevice(), &features);
    return features.depthClamp == VK_TRUE;
}

vk::GraphicsPipelineDesc volumeDesc(VkFormat format, StencilMode mode, bool depthClamp, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.viewMask = viewMask;
    desc.vertexShader = "shadow_volume.vert";
    desc.vertexInput = {sizeof(glm::vec4), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    desc.depthTest = true;
    desc.depthWrite = false;
    desc.depthCompare = VK_COMPARE_OP_LESS;
    desc.depthFormat = desc.stencilFormat = format;
    desc.stencilTest = true;
    const VkStencilOpState keep{VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_ALWAYS,
                                0xff, 0xff, 0};
    desc.stencilFront = desc.stencilBack = keep;
    if (mode == StencilMode::ZPass) {
        desc.stencilFront.passOp = VK_STENCIL_OP_INCREMENT_AND_WRAP;
        desc.stencilBack.passOp = VK_STENCIL_OP_DECREMENT_AND_WRAP;
    } else {
        desc.stencilBack.depthFailOp = VK_STENCIL_OP_INCREMENT_AND_WRAP;
        desc.stencilFront.depthFailOp = VK_STENCIL_OP_DECREMENT_AND_WRAP;
        desc.depthClamp = depthClamp;
    }
    return desc;
}

}  // namespace

ShadowVolumeStencilPass::ShadowVolumeStencilPass(const vk::Context& context, VkFormat depthStencilFormat, uint32_t viewMask)
    : depthClamp_(supportsDepthClamp(context)),
      layout_(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}}, 0, 0, "shadow_volume_stencil.layout"),
      zPass_(context, layout_, volumeDesc(depthStencilFormat, StencilMode::ZPass, false, viewMask), "shadow_volume_zpass"),
      zFail_(context, layout_, volumeDesc(depthStencilFormat, StencilMode::ZFail, depthClamp_, viewMask), "shadow_volume_zfail") {}

ImageRef ShadowVolumeStencilPass::add(GraphBuilder& graph, const std::string& name, ImageRef depthStencil,
                                         std::span<const ShadowVolume> volumes, BufferRef cameraState,
                                         StencilMode mode, const PixelRect& scissor, bool clearStencil) {
    graph.addPass("shadow_volume_stencil." + name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        for (const ShadowVolume& volume : volumes) {
            pass.read(volume.vertices, Access::VertexBuffer);
            pass.read(volume.drawCommand, Access::IndirectBuffer);
        }
        pass.read(cameraState, Access::StorageReadGraphics);
        ClearValue clear{};
        clear.depthStencil = {1.0f, 0};
        depthStencil = pass.write(depthStencil, Access::DepthReadStencilWrite,
                                  clearStencil ? LoadOp::Clear : LoadOp::Load, clear);
        std::vector<ShadowVolume> drawn(volumes.begin(), volumes.end());
        const vk::Pipeline* pipeline = mode == StencilMode::ZPass ? &zPass_ : &zFail_;
        return [this, drawn, pipeline, camera = cameraState, scissor](PassContext& ctx) {
            if (scissor.empty()) return;
            const VkRect2D rect{{scissor.x, scissor.y}, {scissor.width, scissor.height}};
            vkCmdSetScissor(ctx.cmd, 0, 1, &rect);
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline->handle(ctx.viewMask));
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(camera))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            for (const ShadowVolume& volume : drawn) {
                const VkBuffer vertices = ctx.buffer(volume.vertices);
                const VkDeviceSize offset = 0;
                vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &vertices, &offset);
                vkCmdDrawIndirect(ctx.cmd, ctx.buffer(volume.drawCommand), 0, 1, sizeof(VkDrawIndirectCommand));
            }
        };
    });
    return depthStencil;
}

}  // namespace phantom::passes
