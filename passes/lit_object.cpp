#include "passes/lit_object.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

void readMeshes(PassBuilder& pass, const std::vector<LitMesh>& meshes) {
    for (const LitMesh& mesh : meshes) {
        pass.read(mesh.vertices, Access::VertexBuffer);
        if (mesh.indices) pass.read(*mesh.indices, Access::IndexBuffer);
    }
}

}  // namespace

LitObjectPass::LitObjectPass(const vk::Context& context, VkFormat colorFormat, VkFormat depthStencilFormat)
    : layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}}, sizeof(LitSurfacePush), kStages,
              "lit_object.layout"),
      ambient_(context, layout_, litSurfaceDesc(LitDraw::Coverage, colorFormat, depthStencilFormat),
               "lit_object.ambient"),
      light_(context, layout_, litSurfaceDesc(LitDraw::Light, colorFormat, depthStencilFormat), "lit_object.light") {}

ColorDepth LitObjectPass::addAmbient(GraphBuilder& graph, ResourceRef depthStencil, ResourceRef objectColor,
                                     ResourceRef lights, const std::vector<LitMesh>& objects,
                                     const glm::mat4& clipFromWorld, const glm::vec3& ambient) {
    graph.addPass("lit_object.ambient", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        readMeshes(pass, objects);
        pass.read(lights, Access::StorageReadGraphics);
        depthStencil = pass.write(depthStencil, Access::DepthStencilAttachment, LoadOp::Load);
        objectColor = pass.write(objectColor, Access::ColorAttachment, LoadOp::Clear, ClearValue{});
        return [this, objects, clipFromWorld, ambient, lightsId = lights.id](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, ambient_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(lightsId))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            recordLitMeshes(ctx, layout_, objects, clipFromWorld, ambient, -1, false);
        };
    });
    return {objectColor, depthStencil};
}

ResourceRef LitObjectPass::addLight(GraphBuilder& graph, const std::string& name, ResourceRef depthStencil,
                                    ResourceRef objectColor, ResourceRef lights, uint32_t lightIndex,
                                    const std::vector<LitMesh>& objects, const glm::mat4& clipFromWorld) {
    graph.addPass("lit_object." + name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        readMeshes(pass, objects);
        pass.read(lights, Access::StorageReadGraphics);
        pass.read(depthStencil, Access::DepthRead);
        objectColor = pass.write(objectColor, Access::ColorAttachment, LoadOp::Load);
        return [this, objects, clipFromWorld, lightIndex, lightsId = lights.id](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, light_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(lightsId))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            recordLitMeshes(ctx, layout_, objects, clipFromWorld, glm::vec3(0.0f), int(lightIndex), false);
        };
    });
    return objectColor;
}

}  // namespace phantom::passes
