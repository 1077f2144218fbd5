#include "passes/phantom_light.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

}  // namespace

PhantomLightPass::PhantomLightPass(const vk::Context& context, VkFormat lightFormat, VkFormat depthStencilFormat)
    : layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}}, sizeof(LitSurfacePush), kStages,
              "phantom_light.layout"),
      coverage_(context, layout_, litSurfaceDesc(LitDraw::Coverage, lightFormat, depthStencilFormat),
                "phantom_light.coverage"),
      light_(context, layout_, litSurfaceDesc(LitDraw::Light, lightFormat, depthStencilFormat), "phantom_light.light") {}

ColorDepth PhantomLightPass::addCoverage(GraphBuilder& graph, ResourceRef depthStencil, ResourceRef phantomLight,
                                         ResourceRef lights, const std::vector<LitMesh>& phantoms,
                                         const glm::mat4& clipFromWorld) {
    graph.addPass("phantom_light.coverage", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        for (const LitMesh& phantom : phantoms) {
            pass.read(phantom.vertices, Access::VertexBuffer);
            if (phantom.indices) pass.read(*phantom.indices, Access::IndexBuffer);
        }
        pass.read(lights, Access::StorageReadGraphics);
        ClearValue far{};
        far.depthStencil = {1.0f, 0};
        depthStencil = pass.write(depthStencil, Access::DepthStencilAttachment, LoadOp::Clear, far);
        phantomLight = pass.write(phantomLight, Access::ColorAttachment, LoadOp::Clear, ClearValue{});
        return [this, phantoms, clipFromWorld, lightsId = lights.id](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, coverage_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(lightsId))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            recordLitMeshes(ctx, layout_, phantoms, clipFromWorld, glm::vec3(0.0f), -1, true);
        };
    });
    return {phantomLight, depthStencil};
}

ResourceRef PhantomLightPass::addLight(GraphBuilder& graph, const std::string& name, ResourceRef depthStencil,
                                       ResourceRef phantomLight, ResourceRef lights, uint32_t lightIndex,
                                       const std::vector<LitMesh>& phantoms, const glm::mat4& clipFromWorld) {
    graph.addPass("phantom_light." + name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        for (const LitMesh& phantom : phantoms) {
            pass.read(phantom.vertices, Access::VertexBuffer);
            if (phantom.indices) pass.read(*phantom.indices, Access::IndexBuffer);
        }
        pass.read(lights, Access::StorageReadGraphics);
        pass.read(depthStencil, Access::DepthRead);
        phantomLight = pass.write(phantomLight, Access::ColorAttachment, LoadOp::Load);
        return [this, phantoms, clipFromWorld, lightIndex, lightsId = lights.id](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, light_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(lightsId))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            recordLitMeshes(ctx, layout_, phantoms, clipFromWorld, glm::vec3(0.0f), int(lightIndex), true);
        };
    });
    return phantomLight;
}

}  // namespace phantom::passes
