#include "passes/lit_surfaces.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

namespace {

vk::GraphicsPipelineDesc surfaceDesc(VkFormat depthStencilFormat, VkFormat shadowMaskFormat, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.viewMask = viewMask;
    desc.vertexShader = "lit_surface.vert";
    desc.fragmentShader = "lit_surface.frag";
    desc.vertexInput = {sizeof(LitVertex), {VK_FORMAT_R32G32B32_SFLOAT, VK_FORMAT_R32G32B32_SFLOAT}};
    desc.colorFormats = {LitSurfacesPass::kPositionFormat, LitSurfacesPass::kNormalFormat, shadowMaskFormat};
    desc.depthFormat = desc.stencilFormat = depthStencilFormat;
    desc.depthTest = true;
    desc.depthWrite = true;
    desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    return desc;
}

void readMeshes(PassBuilder& pass, const std::vector<LitMesh>& meshes) {
    for (const LitMesh& mesh : meshes) {
        pass.read(mesh.vertices, Access::VertexBuffer);
        if (mesh.indices) pass.read(*mesh.indices, Access::IndexBuffer);
    }
}

}  // namespace

LitSurfacesPass::LitSurfacesPass(const vk::Context& context, VkFormat depthStencilFormat, VkFormat shadowMaskFormat,
                                 uint32_t viewMask)
    : layout_(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}}, sizeof(LitSurfacePush), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
              "lit_surfaces.layout"),
      pipeline_(context, layout_, surfaceDesc(depthStencilFormat, shadowMaskFormat, viewMask), "lit_surfaces") {}

LitSurfaceImages LitSurfacesPass::add(GraphBuilder& graph, const LitSurfaceImages& images,
                                      const std::vector<LitMesh>& phantoms, const std::vector<LitMesh>& objects,
                                      BufferRef cameraState) {
    LitSurfaceImages out;
    graph.addPass("lit_surfaces", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        readMeshes(pass, phantoms);
        readMeshes(pass, objects);
        pass.read(cameraState, Access::StorageReadGraphics);
        ClearValue far{};
        far.depthStencil = {1.0f, 0};
        out.depthStencil = pass.write(images.depthStencil, Access::DepthStencilAttachment, LoadOp::Clear, far);
        out.position = pass.write(images.position, Access::ColorAttachment, LoadOp::Clear, ClearValue{});
        out.normal = pass.write(images.normal, Access::ColorAttachment, LoadOp::Clear, ClearValue{});
        out.shadowMask = pass.write(images.shadowMask, Access::ColorAttachment, LoadOp::Clear, ClearValue{});
        return [this, phantoms, objects, camera = cameraState](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle(ctx.viewMask));
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(camera))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            recordLitMeshes(ctx, layout_, phantoms, true);
            recordLitMeshes(ctx, layout_, objects, false);
        };
    });
    return out;
}

}  // namespace phantom::passes
