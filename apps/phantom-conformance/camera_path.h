// The camera path as the conformance cases drive it: one frame of camera pixels through
// CameraUpload and a pass that samples the camera image into an RGBA16F target, read back.
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/context.h"
#include "passes/camera_upload.h"

#include <functional>
#include <vector>

namespace phantom::conformance {

// `draw` adds the pass that samples `camera` into `target` (RGBA16F, the camera's size) and returns
// the target it wrote. Returns
// the target's texels as float RGBA, row-major.
std::vector<float> runCameraFrame(
    vk::Context& context, passes::CameraUpload& upload, const uint8_t* pixels, size_t rowBytes,
    const std::function<graph::ImageRef(graph::GraphBuilder&, graph::ImageRef camera, graph::ImageRef target)>& draw);

// The exact sRGB decode (IEC 61966-2-1) of an 8-bit value, in double.
double srgbToLinear(uint8_t encoded);

// How far a device's sRGB decode of `encoded` may be from the exact one: a quarter of the step to
// the nearer neighbouring 8-bit level, plus kHalfRounding. Vulkan leaves the decode's precision to
// the device (lavapipe approximates the curve with a polynomial); within this bound the decoded
// value still identifies its level, so encoding it back to 8 bits gives the same level.
double srgbDecodeTolerance(uint8_t encoded);

// One half-float step on [0.5, 1), 2^-11 (rounded up): Vulkan lets a device round to half toward
// zero rather than to nearest.
constexpr double kHalfRounding = 4.9e-4;
// The largest srgbDecodeTolerance over all levels (at 255, where the levels are furthest apart).
double maxSrgbDecodeTolerance();

}  // namespace phantom::conformance
