#include "apps/phantom-conformance/case_passes.h"

#include "engine/graph/execute.h"

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

struct DrawPush {
    glm::mat4 transform;
    glm::vec4 color;
};

vk::GraphicsPipelineDesc flatDesc() {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "positions.vert";
    desc.fragmentShader = "flat_color.frag";
    desc.vertexInput = {4 * sizeof(float), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    desc.colorFormats = {kColorFormat};
    return desc;
}

}  // namespace

FlatTrianglePass::FlatTrianglePass(const vk::Context& context)
    : layout_(context, {}, sizeof(DrawPush), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, "flat.layout"),
      pipeline_(context, layout_, flatDesc(), "flat") {}

ImageRef FlatTrianglePass::add(GraphBuilder& graph, BufferRef vertices, ImageRef target) {
    graph.addPass("draw_triangle", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(vertices, Access::VertexBuffer);
        target = pass.write(target, Access::ColorAttachment, LoadOp::Clear, ClearValue{{0, 0, 0, 1}});
        return [this, buffer = vertices](PassContext& ctx) {
            DrawPush push{glm::mat4(1.0f), glm::vec4(1.0f)};
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof(push), &push);
            VkBuffer handle = ctx.buffer(buffer);
            VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &handle, &offset);
            vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
        };
    });
    return target;
}

FillPatternPass::FillPatternPass(const vk::Context& context)
    : layout_(context, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}}, sizeof(uint32_t),
              VK_SHADER_STAGE_COMPUTE_BIT, "fill_pattern.layout"),
      pipeline_(context, layout_, "fill_pattern.comp", "fill_pattern") {}

ImageRef FillPatternPass::add(GraphBuilder& graph, const std::string& name, ImageRef target, uint32_t seed) {
    graph.addPass(name, QueueClass::Compute, false, [&](PassBuilder& pass) {
        target = pass.write(target, Access::StorageWriteCompute);
        return [this, image = target, seed](PassContext& ctx) {
            const vk::ImageInfo& info = ctx.imageInfo(image);
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.view(image), VK_IMAGE_LAYOUT_GENERAL)
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(seed), &seed);
            vkCmdDispatch(ctx.cmd, (info.width + 7) / 8, (info.height + 7) / 8, 1);
        };
    });
    return target;
}

std::array<uint8_t, 4> expectedPattern(uint32_t x, uint32_t y, uint32_t seed) {
    return {static_cast<uint8_t>(x & 255u), static_cast<uint8_t>(y & 255u), static_cast<uint8_t>(seed & 255u),
            static_cast<uint8_t>((x * 7u + y * 13u + seed) & 255u)};
}

}  // namespace phantom::conformance
