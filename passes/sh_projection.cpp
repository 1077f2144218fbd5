#include "passes/sh_projection.h"

#include "engine/graph/execute.h"

#include <algorithm>
#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

constexpr uint32_t kMaxTerms = 2 * ShProjectionPass::kMaxBands - 1;  // column sums per row
constexpr uint32_t kRowsPerGroup = 8;  // 8 invocations per row (sh_project_partial.comp)

struct Push {
    uint32_t width, height, bands, centred;
};

}  // namespace

ShProjectionPass::ShProjectionPass(const vk::Context& context, uint32_t framesInFlight, Refresh refresh)
    : sampler_(context, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, "sh_projection.sampler"),
      partialLayout_(context,
                     {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
                      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                     sizeof(Push), VK_SHADER_STAGE_COMPUTE_BIT, "sh_project_partial.layout"),
      partial_(context, partialLayout_, "sh_project_partial.comp", "sh_project_partial"),
      reduceLayout_(context,
                    {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                     {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
                    sizeof(Push), VK_SHADER_STAGE_COMPUTE_BIT, "sh_project_reduce.layout"),
      reduce_(context, reduceLayout_, "sh_project_reduce.comp", "sh_project_reduce"),
      refresh_(refresh),
      slotVersion_(framesInFlight, refresh == Refresh::FrameOfChange ? probeVersion_ : 0) {}

BufferRef ShProjectionPass::add(GraphBuilder& graph, ImageRef probe, BufferRef coefficients, uint32_t width,
                                  uint32_t height, uint32_t bands, Pixels pixels) {
    if (bands < 1 || bands > kMaxBands) throw std::invalid_argument("GPU SH projection supports 1..8 bands");
    if (width < 2 || height < 2) throw std::invalid_argument("GPU SH projection needs a probe of at least 2x2");
    const Push push{width, height, bands, pixels == Pixels::Centred ? 1u : 0u};
    BufferRef partials;
    graph.addPass("sh_project_partial", QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(probe, Access::SampledCompute);
        partials = pass.write(pass.createBuffer("sh_rows", VkDeviceSize{height} * kMaxTerms * 16), Access::StorageWriteCompute);
        return [this, probe = probe, target = partials, push](PassContext& ctx) {
            projectingThisFrame_ = slotVersion_.at(ctx.slot) != probeVersion_;
            if (!projectingThisFrame_) return;
            if (refresh_ == Refresh::FrameOfChange) {
                std::fill(slotVersion_.begin(), slotVersion_.end(), probeVersion_);
            } else {
                slotVersion_[ctx.slot] = probeVersion_;
            }
            ++projections_;
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, partial_.handle());
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.view(probe), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       sampler_.handle())
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, partialLayout_);
            vkCmdPushConstants(ctx.cmd, partialLayout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, (push.height + kRowsPerGroup - 1) / kRowsPerGroup, 1, 1);
        };
    });
    graph.addPass("sh_project_reduce", QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(partials, Access::StorageReadCompute);
        coefficients = pass.write(coefficients, Access::StorageWriteCompute);
        return [this, source = partials, target = coefficients, push](PassContext& ctx) {
            if (!projectingThisFrame_) return;
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, reduce_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(source))
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, reduceLayout_);
            vkCmdPushConstants(ctx.cmd, reduceLayout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, 1, 1, 1);
        };
    });
    return coefficients;
}

}  // namespace phantom::passes
