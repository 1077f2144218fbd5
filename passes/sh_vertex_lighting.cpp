#include "passes/sh_vertex_lighting.h"

#include "engine/graph/execute.h"
#include "passes/draw_mesh.h"

#include <algorithm>
#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {
    glm::mat4 worldFromModel;
    glm::vec4 albedo;
    uint32_t bands;
    uint32_t stride;
};

vk::GraphicsPipelineDesc pipelineDesc(VkFormat colorFormat, VkFormat depthFormat, VkPrimitiveTopology topology,
                                      uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.viewMask = viewMask;
    desc.vertexShader = "sh_vertex_lighting.vert";
    desc.fragmentShader = "vertex_color.frag";
    desc.vertexInput = {4 * sizeof(float), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    desc.topology = topology;
    desc.colorFormats = {colorFormat};
    desc.depthFormat = depthFormat;
    desc.depthTest = desc.depthWrite = depthFormat != VK_FORMAT_UNDEFINED;
    return desc;
}

}  // namespace

ShVertexLightingPass::ShVertexLightingPass(const vk::Context& context, VkFormat colorFormat, VkFormat depthFormat,
                                           VkPrimitiveTopology topology, uint32_t viewMask)
    : depthFormat_(depthFormat),
      layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}},
              sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT, "sh_vertex_lighting.layout"),
      pipeline_(context, layout_, pipelineDesc(colorFormat, depthFormat, topology, viewMask), "sh_vertex_lighting") {}

void ShVertexLightingPass::checkBands(const ShObject& object, const ShDraw& draw) {
    if (draw.bands < 1 || draw.bands > object.bakedBands) {
        throw std::invalid_argument("SH lighting order " + std::to_string(draw.bands) + " is outside 1.." +
                                    std::to_string(object.bakedBands) + " (the baked order)");
    }
}

void ShVertexLightingPass::record(const PassContext& ctx, const ShObject& object, BufferRef lighting,
                                  BufferRef cameraState, const ShDraw& draw) const {
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle(ctx.viewMask));
    vk::DescriptorPush()
        .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(object.transfer))
        .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(lighting))
        .buffer(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(cameraState))
        .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
    const Push push{draw.worldFromModel, glm::vec4(draw.albedo, 1.0f), draw.bands, object.transferStride};
    vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
    drawMesh(ctx, object.positions, object.indices, object.vertexCount, object.indexCount);
}

namespace {

void declareInputs(PassBuilder& pass, const ShObject& object, BufferRef lighting, BufferRef cameraState) {
    pass.read(object.positions, Access::VertexBuffer);
    if (object.indices) pass.read(*object.indices, Access::IndexBuffer);
    pass.read(object.transfer, Access::StorageReadGraphics);
    pass.read(lighting, Access::StorageReadGraphics);
    pass.read(cameraState, Access::StorageReadGraphics);
}

}  // namespace

ImageRef ShVertexLightingPass::add(GraphBuilder& graph, ImageRef target, const ShObject& object,
                                      BufferRef lighting, const ShDraw& draw, BufferRef cameraState, LoadOp load,
                                      const std::string& name) {
    checkBands(object, draw);
    if (depthFormat_ != VK_FORMAT_UNDEFINED) throw std::invalid_argument(name + ": a pass with depth is added with addDepthTested");
    graph.addPass(name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        declareInputs(pass, object, lighting, cameraState);
        target = pass.write(target, Access::ColorAttachment, load, ClearValue{{0, 0, 0, 1}});
        return [this, object, lighting, camera = cameraState, draw](PassContext& ctx) {
            record(ctx, object, lighting, camera, draw);
        };
    });
    return target;
}

ColorDepth ShVertexLightingPass::addDepthTested(GraphBuilder& graph, ColorDepth target, const ShObject& object,
                                                BufferRef lighting, const ShDraw& draw, BufferRef cameraState,
                                                const std::string& name) {
    checkBands(object, draw);
    if (depthFormat_ == VK_FORMAT_UNDEFINED) throw std::invalid_argument(name + ": the pass was made without depth");
    graph.addPass(name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        declareInputs(pass, object, lighting, cameraState);
        target.color = pass.write(target.color, Access::ColorAttachment);
        target.depth = pass.write(target.depth, Access::DepthStencilAttachment);
        return [this, object, lighting, camera = cameraState, draw](PassContext& ctx) {
            record(ctx, object, lighting, camera, draw);
        };
    });
    return target;
}

}  // namespace phantom::passes
