#include "passes/spin_triangle.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

namespace {
struct Push {
    float center[2];
    float radius;
    float angle;
};
}  // namespace

SpinTrianglePass::SpinTrianglePass(const vk::Context& context)
    : layout_(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}}, sizeof(Push),
              VK_SHADER_STAGE_COMPUTE_BIT, "spin_triangle.layout"),
      pipeline_(context, layout_, "spin_triangle.comp", "spin_triangle") {}

BufferRef SpinTrianglePass::add(GraphBuilder& graph, const SpinTriangle& triangle) {
    BufferRef vertices;
    graph.addPass("spin_triangle", QueueClass::Compute, true, [&](PassBuilder& pass) {
        vertices = pass.write(pass.createBuffer("triangle_vertices", 3 * 4 * sizeof(float)), Access::StorageWriteCompute);
        return [this, target = vertices, triangle](PassContext& ctx) {
            Push push{{triangle.centerX, triangle.centerY}, triangle.radius,
                      triangle.radiansPerFrame * static_cast<float>(ctx.frameIndex)};
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(target))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, 1, 1, 1);
        };
    });
    return vertices;
}

}  // namespace phantom::passes
