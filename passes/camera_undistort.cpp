#include "passes/camera_undistort.h"

#include "engine/graph/execute.h"
#include "passes/fullscreen_draw.h"
#include "engine/vk/one_shot.h"
#include "passes/multiview.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

// The table is written once on the graphics queue; it is shared concurrently by all families so
// that any lane may read it without an ownership transfer.
vk::Image createTable(const vk::Context& context, uint32_t width, uint32_t height, uint32_t views,
                      std::span<const float> positions) {
    if (positions.size() != size_t{width} * height * 2 * views) {
        throw std::invalid_argument("camera undistortion: the remap table holds " + std::to_string(positions.size()) +
                                    " floats, " + std::to_string(size_t{width} * height * 2 * views) + " expected for " +
                                    std::to_string(views) + " view(s) of " + std::to_string(width) + "x" +
                                    std::to_string(height));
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
                    {VK_FORMAT_R32G32_SFLOAT, width, height, views, 1,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, families},
                    "camera_undistort.source_positions");
    vk::uploadImageOnce(context, table, std::as_bytes(positions), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
    return table;
}

vk::GraphicsPipelineDesc pipelineDesc(VkFormat targetFormat, uint32_t viewMask) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "fullscreen.vert";
    desc.fragmentShader = shaderForViews("camera_undistort.frag", viewMask);
    desc.viewMask = viewMask;
    desc.colorFormats = {targetFormat};
    return desc;
}

}  // namespace

CameraUndistortPass::CameraUndistortPass(const vk::Context& context, uint32_t width, uint32_t height,
                                         std::span<const float> sourcePositions, std::span<const VkFormat> targetFormats,
                                         uint32_t views)
    : width_(width),
      height_(height),
      sourcePositions_(createTable(context, width, height, views, sourcePositions)),
      sampler_(context, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER, "camera_undistort.sampler"),
      layout_(context,
              {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
               {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, VK_SHADER_STAGE_FRAGMENT_BIT}},
              0, 0, "camera_undistort.layout") {
    for (VkFormat format : targetFormats) {
        if (pipelines_.count(format)) continue;
        pipelines_.emplace(format, vk::Pipeline(context, layout_, pipelineDesc(format, viewMaskOf(views)), "camera_undistort"));
    }
}

ImageRef CameraUndistortPass::add(GraphBuilder& graph, ImageRef camera, ImageRef target, const std::string& name) {
    const ImageDesc& targetDesc = graph.decl().resources.at(target.id).image;
    const auto pipeline = pipelines_.find(targetDesc.format);
    if (pipeline == pipelines_.end()) {
        throw std::invalid_argument("camera undistortion: no pipeline for the format of the target '" +
                                    graph.decl().resources.at(target.id).name + "'");
    }
    if (targetDesc.width != width_ || targetDesc.height != height_) {
        throw std::invalid_argument("camera undistortion: the target '" + graph.decl().resources.at(target.id).name +
                                    "' is not the remap table's size");
    }
    graph.addPass(name, QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(camera, Access::SampledFragment);
        target = pass.write(target, Access::ColorAttachment, LoadOp::DontCare);
        return [this, source = camera, drawing = &pipeline->second](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawing->handle(ctx.viewMask));
            vk::DescriptorPush()
                .image(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, ctx.view(source),
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, sampler_.handle())
                .image(1, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, sourcePositions_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_);
            drawFullscreen(ctx.cmd);
        };
    });
    return target;
}

}  // namespace phantom::passes
