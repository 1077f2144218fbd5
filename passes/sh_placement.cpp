#include "passes/sh_placement.h"

#include "engine/graph/execute.h"

#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

ShPlacementPass::ShPlacementPass(const vk::Context& context)
    : layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
              sizeof(uint32_t), VK_SHADER_STAGE_COMPUTE_BIT, "sh_placement.layout"),
      pipeline_(context, layout_, "sh_placement.comp", "sh_placement") {}

BufferRef ShPlacementPass::importPlacement(GraphBuilder& graph, const std::string& name) {
    ImportDesc desc;
    desc.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    // Written by the host before the submit that reads it (a submit makes host writes visible).
    desc.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT};
    return graph.importBuffer(name, sizeof(GpuShPlacement), desc);
}

BufferRef ShPlacementPass::add(GraphBuilder& graph, const std::string& name, BufferRef live, BufferRef placement,
                                 BufferRef lighting, uint32_t bands) {
    if (bands < 1 || bands > 8) throw std::invalid_argument("SH placement: " + std::to_string(bands) + " bands (1..8 supported)");
    const uint32_t count = bands * bands;
    graph.addPass("sh_placement:" + name, QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(live, Access::StorageReadCompute);
        pass.read(placement, Access::StorageReadCompute);
        lighting = pass.write(lighting, Access::StorageWriteCompute);
        return [this, live, placement, target = lighting, count](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(live))
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(placement))
                .buffer(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(count), &count);
            vkCmdDispatch(ctx.cmd, 1, 1, 1);
        };
    });
    return lighting;
}

}  // namespace phantom::passes
