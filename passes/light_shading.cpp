#include "passes/light_shading.h"

#include "engine/graph/execute.h"
#include "passes/fullscreen_draw.h"
#include "passes/multiview.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {  // light_shading.glsl's block
    glm::vec4 mode;
    glm::vec4 ambient;
    glm::uvec4 counts;
};

constexpr VkDeviceSize kUpdateLimit = 65536;  // vkCmdUpdateBuffer's most bytes

vk::GraphicsPipelineDesc shadingDesc(VkFormat frameFormat, bool intermediates, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "fullscreen.vert";
    desc.fragmentShader = shaderForViews(intermediates ? "light_shading_intermediates.frag" : "light_shading.frag", viewMask);
    desc.viewMask = viewMask;
    desc.colorFormats = {frameFormat};
    if (intermediates) {
        desc.colorFormats.push_back(LightShadingPass::kIntermediateFormat);
        desc.colorFormats.push_back(LightShadingPass::kIntermediateFormat);
    }
    return desc;
}

std::vector<vk::Binding> shadingBindings() {
    std::vector<vk::Binding> bindings(4, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT});
    bindings.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT});
    bindings.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT});
    bindings.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT});
    return bindings;
}

}  // namespace

LightShadingPass::LightShadingPass(const vk::Context& context, VkFormat frameFormat, uint32_t viewMask)
    : sampler_(context, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, "light_shading.sampler"),
      layout_(context, shadingBindings(), sizeof(Push), VK_SHADER_STAGE_FRAGMENT_BIT, "light_shading.layout"),
      frameOnly_(context, layout_, shadingDesc(frameFormat, false, viewMask), "light_shading"),
      withIntermediates_(context, layout_, shadingDesc(frameFormat, true, viewMask), "light_shading.intermediates"),
      gatherLayout_(context,
                    {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                    sizeof(glm::uvec4), VK_SHADER_STAGE_COMPUTE_BIT, "light_gather.layout"),
      gather_(context, gatherLayout_, "light_gather.comp", "light_gather") {}

LightShadingOutputs LightShadingPass::add(GraphBuilder& graph, const LightShadingInputs& in, ImageRef frame,
                                          bool intermediates) {
    in.mode.validate();
    // The buffer's words: per object its albedo (rgb) and whether its environment light is in the
    // camera image (1) or is the ambient (0), then the light list, with room for listCapacity
    // entries so that culling keeps the buffer's size.
    std::vector<uint32_t> entries;
    for (const ShadedObject& object : in.objects) {
        for (int c = 0; c < 3; ++c) entries.push_back(std::bit_cast<uint32_t>(object.albedo[c]));
        entries.push_back(object.environmentInCamera ? 1u : 0u);
    }
    const auto listOffset = static_cast<uint32_t>(entries.size());
    const std::vector<uint32_t> list = encodeLightList(in.list);
    const auto count = static_cast<uint32_t>(list.size());
    entries.insert(entries.end(), list.begin(), list.end());
    entries.resize(std::max<size_t>({entries.size(), listOffset + in.listCapacity, 1}), 0u);  // never empty
    const VkDeviceSize bytes = entries.size() * sizeof(uint32_t);
    if (std::max(in.list.size(), in.listCapacity) > kMaxLights) {
        throw std::invalid_argument("light shading: " + std::to_string(std::max(in.list.size(), in.listCapacity)) +
                                    " lights, more than the " + std::to_string(kMaxLights) + " one shading pass takes");
    }
    if (bytes > kUpdateLimit) throw std::invalid_argument("light shading: " + std::to_string(count) + " lights in view, more than the list holds");

    BufferRef listBuffer = graph.createBuffer("light_list", {bytes});
    graph.addPass("light_list", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        listBuffer = pass.write(listBuffer, Access::TransferDst);
        return [entries, id = listBuffer](PassContext& ctx) {
            vkCmdUpdateBuffer(ctx.cmd, ctx.buffer(id), 0, entries.size() * sizeof(uint32_t), entries.data());
        };
    });

    BufferRef gathered = graph.createBuffer("shaded_lights", {kMaxLights * sizeof(GpuLight)});
    graph.addPass("light_gather", QueueClass::Compute, false, [&](PassBuilder& pass) {
        pass.read(in.lights, Access::StorageReadCompute);
        pass.read(listBuffer, Access::StorageReadCompute);
        gathered = pass.write(gathered, Access::StorageWriteCompute);
        const glm::uvec4 push(count, listOffset, 0, 0);
        return [this, push, l = in.lights, listId = listBuffer, g = gathered](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gather_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(l))
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(listId))
                .buffer(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(g))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gatherLayout_);
            vkCmdPushConstants(ctx.cmd, gatherLayout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, std::max(1u, (push.x + 63) / 64), 1, 1);
        };
    });

    const ImageDesc frameSize = graph.decl().resources.at(frame.id).image;
    LightShadingOutputs out;
    graph.addPass("light_shading", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(in.cameraLinear, Access::SampledFragment);
        pass.read(in.surfaces.position, Access::SampledFragment);
        pass.read(in.surfaces.normal, Access::SampledFragment);
        pass.read(in.surfaces.shadowMask, Access::SampledFragment);
        pass.read(gathered, Access::UniformGraphics);
        pass.read(listBuffer, Access::StorageReadGraphics);
        pass.read(in.cameraState, Access::StorageReadGraphics);
        out.frame = pass.write(frame, Access::ColorAttachment, LoadOp::DontCare);
        if (intermediates) {
            const ImageDesc desc{kIntermediateFormat, frameSize.width, frameSize.height, 1, frameSize.perView};
            out.phantomLight = pass.write(pass.createImage("phantom_light", desc), Access::ColorAttachment,
                                          LoadOp::DontCare);
            out.objectColor = pass.write(pass.createImage("object_color", desc), Access::ColorAttachment,
                                         LoadOp::DontCare);
        }
        const Push push{glm::vec4(in.mode.kind == RealCompositeMode::Kind::Brighten ? 0.0f : 1.0f, in.mode.ambient, 0.0f, 0.0f),
                        glm::vec4(in.objectAmbient, 0.0f), glm::uvec4(count, listOffset, 0, 0)};
        const vk::Pipeline* pipeline = intermediates ? &withIntermediates_ : &frameOnly_;
        return [this, push, pipeline, d = in.cameraLinear, p = in.surfaces.position, n = in.surfaces.normal,
                m = in.surfaces.shadowMask, g = gathered, listId = listBuffer, camera = in.cameraState](PassContext& ctx) {
            const VkImageLayout read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
            const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline->handle(ctx.viewMask));
            vk::DescriptorPush()
                .image(0, sampled, ctx.view(d), read, sampler_.handle())
                .image(1, sampled, ctx.view(p), read, sampler_.handle())
                .image(2, sampled, ctx.view(n), read, sampler_.handle())
                .image(3, sampled, ctx.view(m), read, sampler_.handle())
                .buffer(4, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, ctx.buffer(g))
                .buffer(5, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(listId))
                .buffer(6, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(camera))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push), &push);
            drawFullscreen(ctx.cmd);
        };
    });
    return out;
}

}  // namespace phantom::passes
