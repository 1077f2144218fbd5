#include "passes/phantom_depth.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {  // scene_positions.vert's block
    glm::mat4 worldFromModel;
};

vk::GraphicsPipelineDesc pipelineDesc(VkFormat depthFormat, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.viewMask = viewMask;
    desc.vertexShader = "scene_positions.vert";
    desc.vertexInput = {4 * sizeof(float), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    desc.depthFormat = depthFormat;
    desc.depthTest = desc.depthWrite = true;
    return desc;
}

}  // namespace

PhantomDepthPass::PhantomDepthPass(const vk::Context& context, VkFormat depthFormat, uint32_t viewMask)
    : layout_(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}}, sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT, "phantom_depth.layout"),
      pipeline_(context, layout_, pipelineDesc(depthFormat, viewMask), "phantom_depth") {}

ImageRef PhantomDepthPass::add(GraphBuilder& graph, ImageRef depth, std::vector<PhantomMesh> phantoms,
                                  BufferRef cameraState) {
    graph.addPass("phantom_depth", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        for (const PhantomMesh& phantom : phantoms) {
            pass.read(phantom.positions, Access::VertexBuffer);
            if (phantom.indices) pass.read(*phantom.indices, Access::IndexBuffer);
        }
        pass.read(cameraState, Access::StorageReadGraphics);
        ClearValue far{};
        far.depthStencil = {1.0f, 0};
        depth = pass.write(depth, Access::DepthStencilAttachment, LoadOp::Clear, far);
        return [this, phantoms = std::move(phantoms), camera = cameraState](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle(ctx.viewMask));
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(camera))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            for (const PhantomMesh& phantom : phantoms) {
                const Push push{phantom.worldFromModel};
                vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
                drawMesh(ctx, phantom.positions, phantom.indices, phantom.vertexCount, phantom.indexCount);
            }
        };
    });
    return depth;
}

}  // namespace phantom::passes
