#include "passes/sh_smoothing.h"

#include "engine/graph/execute.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {  // sh_smoothing.comp's block
    uint32_t count, fresh;
    float alpha;
};

}  // namespace

ShSmoothingPass::ShSmoothingPass(const vk::Context& context)
    : layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
              sizeof(Push), VK_SHADER_STAGE_COMPUTE_BIT, "sh_smoothing.layout"),
      pipeline_(context, layout_, "sh_smoothing.comp", "sh_smoothing") {}

double ShSmoothingPass::alphaFor(double timeConstantFrames) {
    if (!std::isfinite(timeConstantFrames)) throw std::invalid_argument("SH smoothing: the time constant is not finite");
    return timeConstantFrames <= 0 ? 1.0 : 1.0 - std::exp(-1.0 / timeConstantFrames);
}

uint32_t ShSmoothingPass::framesToWithin5Percent(double timeConstantFrames) {
    // After k frames the remaining step is (1 - alpha)^k = exp(-k / tau).
    const double alpha = alphaFor(timeConstantFrames);
    if (alpha >= 1.0) return 1;
    return std::max(1u, static_cast<uint32_t>(std::ceil(std::log(0.05) / std::log(1.0 - alpha) - 1e-9)));
}

ImportDesc ShSmoothingPass::stateImport() {
    ImportDesc import;
    import.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    const ExternalState computeState{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
    import.initial = computeState;
    import.final = computeState;
    return import;
}

BufferRef ShSmoothingPass::add(GraphBuilder& graph, BufferRef measured, BufferRef state, BufferRef smoothed, uint32_t bands,
                                 double timeConstantFrames, bool fresh) {
    if (bands < 1 || bands * bands > kMaxCoefficients) {
        throw std::invalid_argument("SH smoothing: " + std::to_string(bands) + " bands (1..8 supported)");
    }
    const Push push{bands * bands, fresh ? 1u : 0u, static_cast<float>(alphaFor(timeConstantFrames))};
    graph.addPass("sh_smoothing", QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.sideEffect();  // the average advances every frame, whoever reads this frame's copy
        pass.read(measured, Access::StorageReadCompute);
        state = pass.write(state, Access::StorageReadWriteCompute);
        smoothed = pass.write(smoothed, Access::StorageWriteCompute);
        return [this, measured, state, target = smoothed, push](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(measured))
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(state))
                .buffer(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, 1, 1, 1);
        };
    });
    return smoothed;
}

}  // namespace phantom::passes
