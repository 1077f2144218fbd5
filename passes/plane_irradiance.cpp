#include "passes/plane_irradiance.h"

#include "engine/graph/execute.h"

#include <glm/vec4.hpp>

#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {  // plane_irradiance.comp's block
    glm::vec4 origin, axisU, axisV, normal;
    uint32_t width, height, lightCount;
};

constexpr uint32_t kTile = 8;

}  // namespace

PlaneIrradiancePass::PlaneIrradiancePass(const vk::Context& context)
    : layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
              sizeof(Push), VK_SHADER_STAGE_COMPUTE_BIT, "plane_irradiance.layout"),
      pipeline_(context, layout_, "plane_irradiance.comp", "plane_irradiance") {}

BufferRef PlaneIrradiancePass::add(GraphBuilder& graph, BufferRef lights, uint32_t lightCount, BufferRef irradiance,
                                     const PlaneGrid& grid) {
    if (grid.width == 0 || grid.height == 0) {
        throw std::invalid_argument("plane irradiance: grid " + std::to_string(grid.width) + "x" +
                                    std::to_string(grid.height) + " has no points");
    }
    if (lightCount == 0) throw std::invalid_argument("plane irradiance: light count 0 (must be at least 1)");
    graph.addPass("plane_irradiance:" + graph.decl().resources.at(irradiance.id).name, QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(lights, Access::StorageReadCompute);
        irradiance = pass.write(irradiance, Access::StorageWriteCompute);
        return [this, source = lights, target = irradiance, lightCount, grid](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(source))
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            const Push push{glm::vec4(grid.origin, 0.0f), glm::vec4(grid.axisU, 0.0f), glm::vec4(grid.axisV, 0.0f),
                            glm::vec4(grid.normal, 0.0f), grid.width, grid.height, lightCount};
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, (grid.width + kTile - 1) / kTile, (grid.height + kTile - 1) / kTile, 1);
        };
    });
    return irradiance;
}

}  // namespace phantom::passes
