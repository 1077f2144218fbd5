#include "passes/camera_linearize.h"

#include "engine/graph/execute.h"

namespace phantom::passes {

using namespace phantom::graph;

CameraLinearizePass::CameraLinearizePass(const vk::Context& context)
    : layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
              0, 0, "camera_linearize.layout"),
      pipeline_(context, layout_, "camera_linearize.comp", "camera_linearize") {}

ResourceRef CameraLinearizePass::add(GraphBuilder& graph, ResourceRef encoded, uint32_t width, uint32_t height) {
    ResourceRef linear;
    graph.addPass("camera_linearize", QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(encoded, Access::StorageReadCompute);
        linear = pass.write(pass.createImage("camera_linear", {VK_FORMAT_R16G16B16A16_SFLOAT, width, height, 1, false}),
                            Access::StorageWriteCompute);
        return [this, source = encoded.id, target = linear.id, width, height](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.view(source), VK_IMAGE_LAYOUT_GENERAL)
                .image(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.view(target), VK_IMAGE_LAYOUT_GENERAL)
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdDispatch(ctx.cmd, (width + 7) / 8, (height + 7) / 8, 1);
        };
    });
    return linear;
}

}  // namespace phantom::passes
