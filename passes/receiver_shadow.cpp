#include "passes/receiver_shadow.h"

#include "engine/graph/execute.h"
#include "passes/draw_mesh.h"

#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {
    glm::mat4 transform;
    uint32_t bands;
    uint32_t coefficients;
};

vk::GraphicsPipelineDesc pipelineDesc(VkFormat colorFormat) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "receiver_shadow.vert";
    desc.fragmentShader = "vertex_color.frag";
    desc.vertexInput = {4 * sizeof(float), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    desc.colorFormats = {colorFormat};
    desc.blend = vk::GraphicsPipelineDesc::Blend::Multiply;
    return desc;
}

}  // namespace

ReceiverShadowPass::ReceiverShadowPass(const vk::Context& context, VkFormat colorFormat)
    : layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}},
              sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT, "receiver_shadow.layout"),
      pipeline_(context, layout_, pipelineDesc(colorFormat), "receiver_shadow") {}

ResourceRef ReceiverShadowPass::add(GraphBuilder& graph, ResourceRef target, const Receiver& receiver,
                                    ResourceRef lighting, const glm::mat4& transform, uint32_t bands) {
    return addLive(graph, target, receiver, lighting, [transform] { return std::optional<glm::mat4>(transform); }, bands);
}

ResourceRef ReceiverShadowPass::addLive(GraphBuilder& graph, ResourceRef target, const Receiver& receiver,
                                        ResourceRef lighting, LiveTransform transform, uint32_t bands,
                                        const std::string& name) {
    if (bands < 1 || bands > receiver.bakedBands) {
        throw std::invalid_argument("receiver lighting order " + std::to_string(bands) + " is outside 1.." +
                                    std::to_string(receiver.bakedBands));
    }
    graph.addPass(name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(receiver.positions, Access::VertexBuffer);
        if (receiver.indices) pass.read(*receiver.indices, Access::IndexBuffer);
        pass.read(receiver.bake, Access::StorageReadGraphics);
        pass.read(lighting, Access::StorageReadGraphics);
        target = pass.write(target, Access::ColorAttachment);
        return [this, receiver, lighting = lighting.id, transform = std::move(transform), bands](PassContext& ctx) {
            const std::optional<glm::mat4> now = transform();
            if (!now) return;
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(receiver.bake.id))
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(lighting))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            const Push push{*now, bands, receiver.bakedBands * receiver.bakedBands};
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
            drawMesh(ctx, receiver.positions, receiver.indices, receiver.vertexCount, receiver.indexCount);
        };
    });
    return target;
}

}  // namespace phantom::passes
