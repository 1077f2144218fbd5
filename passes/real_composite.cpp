#include "passes/real_composite.h"

#include "engine/graph/execute.h"

#include <glm/vec4.hpp>

#include <cmath>
#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

vk::GraphicsPipelineDesc pipelineDesc(VkFormat frameFormat) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "fullscreen.vert";
    desc.fragmentShader = "real_composite.frag";
    desc.colorFormats = {frameFormat};
    return desc;
}

}  // namespace

void RealCompositeMode::validate() const {
    if (!std::isfinite(ambient) || ambient < 0.0f || ambient > 1.0f) {
        throw std::invalid_argument("real composite: the darken/restore ambient F must be in [0, 1], got " +
                                    std::to_string(ambient));
    }
}

RealCompositePass::RealCompositePass(const vk::Context& context, VkFormat frameFormat)
    : sampler_(context, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, "real_composite.sampler"),
      layout_(context,
              {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
               {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
               {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}},
              sizeof(glm::vec4), VK_SHADER_STAGE_FRAGMENT_BIT, "real_composite.layout"),
      pipeline_(context, layout_, pipelineDesc(frameFormat), "real_composite") {}

ResourceRef RealCompositePass::add(GraphBuilder& graph, ResourceRef cameraLinear, ResourceRef phantomLight,
                                   ResourceRef objectColor, ResourceRef frame, const RealCompositeMode& mode) {
    mode.validate();
    graph.addPass("real_composite", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(cameraLinear, Access::SampledFragment);
        pass.read(phantomLight, Access::SampledFragment);
        pass.read(objectColor, Access::SampledFragment);
        frame = pass.write(frame, Access::ColorAttachment, LoadOp::DontCare);
        const glm::vec4 push(mode.kind == RealCompositeMode::Kind::Brighten ? 0.0f : 1.0f, mode.ambient, 0.0f, 0.0f);
        return [this, push, d = cameraLinear.id, s = phantomLight.id, o = objectColor.id](PassContext& ctx) {
            const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.view(d), read, sampler_.handle())
                .image(1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.view(s), read, sampler_.handle())
                .image(2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.view(o), read, sampler_.handle())
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
            vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
        };
    });
    return frame;
}

}  // namespace phantom::passes
