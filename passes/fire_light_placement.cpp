#include "passes/fire_light_placement.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {
    glm::mat4 worldFromFire;
    uint32_t count;
    uint32_t first;
};

}  // namespace

FireLightPlacementPass::FireLightPlacementPass(const vk::Context& context)
    : layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
              sizeof(Push), VK_SHADER_STAGE_COMPUTE_BIT, "fire_light_placement.layout"),
      pipeline_(context, layout_, "fire_light_placement.comp", "fire_light_placement") {}

BufferRef FireLightPlacementPass::add(GraphBuilder& graph, const std::string& name, BufferRef fireLights,
                                        BufferRef sceneLights, uint32_t count, uint32_t first,
                                        const glm::mat4& worldFromFire) {
    graph.addPass(name, QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(fireLights, Access::StorageReadCompute);
        sceneLights = pass.write(sceneLights, Access::StorageReadWriteCompute);
        return [this, source = fireLights, target = sceneLights, push = Push{worldFromFire, count, first}](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(source))
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, (push.count + 63) / 64, 1, 1);
        };
    });
    return sceneLights;
}

}  // namespace phantom::passes
