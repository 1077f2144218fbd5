#include "passes/phantom_depth.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {
    glm::mat4 transform;
    glm::vec4 unusedColor;  // positions.vert's push block is shared with flat_color.frag
};

vk::GraphicsPipelineDesc pipelineDesc(VkFormat depthFormat) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "positions.vert";
    desc.vertexInput = {4 * sizeof(float), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    desc.depthFormat = depthFormat;
    desc.depthTest = desc.depthWrite = true;
    return desc;
}

}  // namespace

PhantomDepthPass::PhantomDepthPass(const vk::Context& context, VkFormat depthFormat)
    : layout_(context, {}, sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT, "phantom_depth.layout"),
      pipeline_(context, layout_, pipelineDesc(depthFormat), "phantom_depth") {}

ImageRef PhantomDepthPass::add(GraphBuilder& graph, ImageRef depth, std::vector<PhantomMesh> phantoms) {
    graph.addPass("phantom_depth", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        for (const PhantomMesh& phantom : phantoms) {
            pass.read(phantom.positions, Access::VertexBuffer);
            if (phantom.indices) pass.read(*phantom.indices, Access::IndexBuffer);
        }
        ClearValue far{};
        far.depthStencil = {1.0f, 0};
        depth = pass.write(depth, Access::DepthStencilAttachment, LoadOp::Clear, far);
        return [this, phantoms = std::move(phantoms)](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            for (const PhantomMesh& phantom : phantoms) {
                const std::optional<glm::mat4> now = phantom.transform();
                if (!now) continue;
                const Push push{*now, glm::vec4(0.0f)};
                vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
                drawMesh(ctx, phantom.positions, phantom.indices, phantom.vertexCount, phantom.indexCount);
            }
        };
    });
    return depth;
}

}  // namespace phantom::passes
