#include "passes/fullscreen_image.h"

#include "engine/graph/execute.h"
#include "passes/fullscreen_draw.h"
#include "passes/multiview.h"

namespace phantom::passes {

using namespace phantom::graph;

namespace {

vk::GraphicsPipelineDesc pipelineDesc(VkFormat targetFormat, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "fullscreen.vert";
    desc.fragmentShader = shaderForViews("composite.frag", viewMask);
    desc.colorFormats = {targetFormat};
    desc.viewMask = viewMask;
    return desc;
}

}  // namespace

FullscreenImagePass::FullscreenImagePass(const vk::Context& context, VkFormat targetFormat, uint32_t viewMask,
                                         const std::string& name)
    : name_(name),
      sampler_(context, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, name + ".sampler"),
      layout_(context, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}}, 0, 0, name + ".layout"),
      pipeline_(context, layout_, pipelineDesc(targetFormat, viewMask), name) {}

ImageRef FullscreenImagePass::add(GraphBuilder& graph, ImageRef source, ImageRef target) {
    graph.addPass(name_, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(source, Access::SampledFragment);
        target = pass.write(target, Access::ColorAttachment, LoadOp::DontCare);
        return [this, image = source](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle(ctx.viewMask));
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.view(image), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       sampler_.handle())
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            drawFullscreen(ctx.cmd);
        };
    });
    return target;
}

}  // namespace phantom::passes
