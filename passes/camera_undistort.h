// Camera undistortion: the lens distortion of the calibration is removed while the camera image
// is drawn, so every later pass sees a pinhole camera with the calibration's K. In stereo each eye
// has its own table (one layer per view) and the pass draws both eyes with multiview.
//   reads:  the camera image (passes/camera_upload.h: its view decodes sRGB to linear) and the
//           pass's remap table (a persistent RG32F sampled image: per output pixel, the source
//           position in the camera image)
//   writes: the target (colour attachment of the table's size, any float or sRGB format it was
//           built for; its earlier content is not read)
//   records: one full-screen draw
// The sampler filters in linear light (sRGB is decoded per texel before filtering), bilinearly. A
// texel outside the camera image is transparent black (0, 0, 0, 0), so a pixel that maps outside
// the source is black with alpha 0, and the alpha of a border pixel is the share of its bilinear
// footprint that lies inside: OpenCV's remap with BORDER_CONSTANT 0 does the same.
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

#include <map>
#include <span>
#include <string>

namespace phantom::passes {

class CameraUndistortPass {
public:
    // `sourcePositions`: x, y per output pixel, row-major, OpenCV pixel coordinates (engine/track's
    // computeUndistortMap), one table per view, view after view. Uploaded once, here. `targetFormats`:
    // the formats of the targets add() may draw into. `views` > 1: the camera image and the targets
    // have a layer per view (multiview). Throws std::invalid_argument when the tables do not hold
    // views x width x height finite positions.
    CameraUndistortPass(const vk::Context& context, uint32_t width, uint32_t height,
                        std::span<const float> sourcePositions, std::span<const VkFormat> targetFormats,
                        uint32_t views = 1);
    // Throws std::invalid_argument for a target whose format the pass was not built for.
    graph::ImageRef add(graph::GraphBuilder& graph, graph::ImageRef camera, graph::ImageRef target,
                           const std::string& name = "camera_undistort");

private:
    uint32_t width_;
    uint32_t height_;
    vk::Image sourcePositions_;
    vk::Sampler sampler_;
    vk::PipelineLayout layout_;
    std::map<VkFormat, vk::Pipeline> pipelines_;
};

}  // namespace phantom::passes
