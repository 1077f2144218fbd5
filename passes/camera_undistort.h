// Camera upload, second half with undistortion: the lens distortion of the calibration is removed
// while the 8-bit sRGB pixels become linear half float, so every later pass sees a pinhole camera
// with the calibration's K.
//   reads:  camera_encoded (RGBA8 storage image, sRGB-encoded) and the pass's remap table (a
//           persistent RG32F sampled image: per output pixel, the source position in the camera image)
//   writes: camera_linear (transient RGBA16F storage image, linear light)
//   records: one 8x8-tiled compute dispatch
// Filtering happens in linear light: the four nearest texels are decoded from sRGB and then
// interpolated bilinearly (interpolating the encoded values would darken edges). A texel outside
// the camera image counts as transparent black (0, 0, 0, 0), so a pixel that maps outside the
// source is black with alpha 0, and the alpha of a border pixel is the share of its bilinear
// footprint that lies inside: OpenCV's remap with BORDER_CONSTANT 0 does the same.
// It asks for the async-compute lane, like camera_linearize (used when no undistortion is asked).
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"

#include <span>

namespace phantom::passes {

class CameraUndistortPass {
public:
    // `sourcePositions`: x, y per output pixel, row-major, OpenCV pixel coordinates (engine/track's
    // computeUndistortMap). Uploaded once, here. Throws std::invalid_argument when the table does not
    // hold width x height finite positions.
    CameraUndistortPass(const vk::Context& context, uint32_t width, uint32_t height,
                        std::span<const float> sourcePositions);
    graph::ResourceRef add(graph::GraphBuilder& graph, graph::ResourceRef encoded);

private:
    uint32_t width_;
    uint32_t height_;
    vk::Image sourcePositions_;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
