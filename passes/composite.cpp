#include "passes/composite.h"

#include "engine/graph/execute.h"
#include "passes/fullscreen_draw.h"
#include "passes/multiview.h"

#include <glm/glm.hpp>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {
    glm::mat4 transform;
    glm::vec4 color;
};

vk::GraphicsPipelineDesc backgroundDesc(VkFormat outputFormat, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "fullscreen.vert";
    desc.fragmentShader = shaderForViews("composite.frag", viewMask);
    desc.colorFormats = {outputFormat};
    desc.viewMask = viewMask;
    return desc;
}

vk::GraphicsPipelineDesc triangleDesc(VkFormat outputFormat, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "positions.vert";
    desc.fragmentShader = "flat_color.frag";
    desc.vertexInput = {4 * sizeof(float), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    desc.colorFormats = {outputFormat};
    desc.viewMask = viewMask;
    return desc;
}

}  // namespace

CompositePass::CompositePass(const vk::Context& context, VkFormat outputFormat, uint32_t viewMask)
    : sampler_(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, "composite.sampler"),
      layout_(context, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}}, sizeof(Push),
              VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, "composite.layout"),
      background_(context, layout_, backgroundDesc(outputFormat, viewMask), "composite.background"),
      triangle_(context, layout_, triangleDesc(outputFormat, viewMask), "composite.triangle") {}

ImageRef CompositePass::add(GraphBuilder& graph, ImageRef cameraLinear, BufferRef vertices, ImageRef output) {
    graph.addPass("composite", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(cameraLinear, Access::SampledFragment);
        pass.read(vertices, Access::VertexBuffer);
        output = pass.write(output, Access::ColorAttachment, LoadOp::DontCare);
        return [this, camera = cameraLinear, triangle = vertices](PassContext& ctx) {
            const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, background_.handle(ctx.viewMask));
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.view(camera),
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, sampler_.handle())
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            Push push{glm::mat4(1.0f), glm::vec4(1.0f)};
            vkCmdPushConstants(ctx.cmd, layout_.handle(), stages, 0, sizeof(push), &push);
            drawFullscreen(ctx.cmd);

            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, triangle_.handle(ctx.viewMask));
            push.color = glm::vec4(1.0f, 0.45f, 0.1f, 1.0f);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), stages, 0, sizeof(push), &push);
            VkBuffer buffer = ctx.buffer(triangle);
            VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &buffer, &offset);
            vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
        };
    });
    return output;
}

}  // namespace phantom::passes
