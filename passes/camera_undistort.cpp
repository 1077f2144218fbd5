#include "passes/camera_undistort.h"

#include "engine/graph/execute.h"
#include "engine/vk/one_shot.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

// The table is written once on the graphics queue and read on whichever family runs the compute
// lane, so it is shared concurrently by all families rather than handed over each frame.
vk::Image createTable(const vk::Context& context, uint32_t width, uint32_t height, std::span<const float> positions) {
    if (positions.size() != size_t{width} * height * 2) {
        throw std::invalid_argument("camera undistortion: the remap table holds " + std::to_string(positions.size()) +
                                    " floats, " + std::to_string(size_t{width} * height * 2) + " expected for " +
                                    std::to_string(width) + "x" + std::to_string(height));
    }
    for (size_t i = 0; i < positions.size(); ++i) {
        if (!std::isfinite(positions[i])) {
            throw std::invalid_argument("camera undistortion: the remap table's entry for pixel " +
                                        std::to_string(i / 2) + " is not finite");
        }
    }
    std::vector<uint32_t> families;
    if (context.queueFamilies().size() > 1) {
        for (uint32_t f = 0; f < context.queueFamilies().size(); ++f) families.push_back(f);
    }
    vk::Image table(context,
                    {VK_FORMAT_R32G32_SFLOAT, width, height, 1, 1,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, families},
                    "camera_undistort.source_positions");
    vk::uploadImageOnce(context, table, std::as_bytes(positions), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    return table;
}

}  // namespace

CameraUndistortPass::CameraUndistortPass(const vk::Context& context, uint32_t width, uint32_t height,
                                         std::span<const float> sourcePositions)
    : width_(width),
      height_(height),
      sourcePositions_(createTable(context, width, height, sourcePositions)),
      layout_(context,
              {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
               {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
              0, 0, "camera_undistort.layout"),
      pipeline_(context, layout_, "camera_undistort.comp", "camera_undistort") {}

ResourceRef CameraUndistortPass::add(GraphBuilder& graph, ResourceRef encoded) {
    ResourceRef linear;
    graph.addPass("camera_undistort", QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(encoded, Access::StorageReadCompute);
        linear = pass.write(pass.createImage("camera_linear", {VK_FORMAT_R16G16B16A16_SFLOAT, width_, height_, 1, false}),
                            Access::StorageWriteCompute);
        return [this, source = encoded.id, target = linear.id](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.view(source), VK_IMAGE_LAYOUT_GENERAL)
                .image(1, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, sourcePositions_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
                .image(2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.view(target), VK_IMAGE_LAYOUT_GENERAL)
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdDispatch(ctx.cmd, (width_ + 7) / 8, (height_ + 7) / 8, 1);
        };
    });
    return linear;
}

}  // namespace phantom::passes
