#include "passes/receiver_shadow.h"

#include "engine/graph/execute.h"
#include "passes/draw_mesh.h"

#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {
    glm::mat4 worldFromModel;
    uint32_t bands;
    uint32_t coefficients;
};

vk::GraphicsPipelineDesc pipelineDesc(VkFormat colorFormat, VkFormat depthFormat, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.viewMask = viewMask;
    desc.vertexShader = "receiver_shadow.vert";
    desc.fragmentShader = "vertex_color.frag";
    desc.vertexInput = {4 * sizeof(float), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    desc.colorFormats = {colorFormat};
    desc.blend = vk::GraphicsPipelineDesc::Blend::Multiply;
    desc.depthFormat = depthFormat;
    desc.depthTest = depthFormat != VK_FORMAT_UNDEFINED;
    desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;  // the receiver is itself in the phantoms' depth
    return desc;
}

}  // namespace

ReceiverShadowPass::ReceiverShadowPass(const vk::Context& context, VkFormat colorFormat, VkFormat depthFormat,
                                       uint32_t viewMask)
    : depthFormat_(depthFormat),
      layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}},
              sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT, "receiver_shadow.layout"),
      pipeline_(context, layout_, pipelineDesc(colorFormat, depthFormat, viewMask), "receiver_shadow") {}

void ReceiverShadowPass::declare(PassBuilder& pass, const Receiver& receiver, BufferRef lighting, BufferRef cameraState,
                                 uint32_t bands) const {
    if (bands < 1 || bands > receiver.bakedBands) {
        throw std::invalid_argument("receiver lighting order " + std::to_string(bands) + " is outside 1.." +
                                    std::to_string(receiver.bakedBands));
    }
    pass.read(receiver.positions, Access::VertexBuffer);
    if (receiver.indices) pass.read(*receiver.indices, Access::IndexBuffer);
    pass.read(receiver.bake, Access::StorageReadGraphics);
    pass.read(lighting, Access::StorageReadGraphics);
    pass.read(cameraState, Access::StorageReadGraphics);
}

void ReceiverShadowPass::record(const PassContext& ctx, const Receiver& receiver, BufferRef lighting, BufferRef cameraState,
                                const glm::mat4& worldFromModel, uint32_t bands) const {
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle(ctx.viewMask));
    vk::DescriptorPush()
        .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(receiver.bake))
        .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(lighting))
        .buffer(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(cameraState))
        .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
    const Push push{worldFromModel, bands, receiver.bakedBands * receiver.bakedBands};
    vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
    drawMesh(ctx, receiver.positions, receiver.indices, receiver.vertexCount, receiver.indexCount);
}

ImageRef ReceiverShadowPass::add(GraphBuilder& graph, ImageRef target, const Receiver& receiver,
                                    BufferRef lighting, const glm::mat4& worldFromModel, BufferRef cameraState,
                                    uint32_t bands) {
    if (depthFormat_ != VK_FORMAT_UNDEFINED) {
        throw std::invalid_argument("receiver_shadow: a pass with depth is added with addDepthTested");
    }
    graph.addPass("receiver_shadow", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        declare(pass, receiver, lighting, cameraState, bands);
        target = pass.write(target, Access::ColorAttachment);
        return [this, receiver, lighting, camera = cameraState, worldFromModel, bands](PassContext& ctx) {
            record(ctx, receiver, lighting, camera, worldFromModel, bands);
        };
    });
    return target;
}

ColorDepth ReceiverShadowPass::addDepthTested(GraphBuilder& graph, ColorDepth target, const Receiver& receiver,
                                              BufferRef lighting, const glm::mat4& worldFromModel,
                                              BufferRef cameraState, uint32_t bands, const std::string& name) {
    if (depthFormat_ == VK_FORMAT_UNDEFINED) throw std::invalid_argument(name + ": the pass was made without depth");
    graph.addPass(name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        declare(pass, receiver, lighting, cameraState, bands);
        target.color = pass.write(target.color, Access::ColorAttachment);
        pass.read(target.depth, Access::DepthRead);
        return [this, receiver, lighting, camera = cameraState, worldFromModel, bands](PassContext& ctx) {
            record(ctx, receiver, lighting, camera, worldFromModel, bands);
        };
    });
    return target;
}

}  // namespace phantom::passes
