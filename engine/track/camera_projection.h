// The one place where OpenCV's intrinsics and poses become the renderer's matrices.
//
// OpenCV's camera frame (x right, y down, z forward) is used as the renderer's view space, so no
// axis flip is needed: with a viewport of positive height, Vulkan's framebuffer y also points down.
// The projection is exact: a point that OpenCV projects to pixel (u, v) (pixel centres at integer
// coordinates) lands at framebuffer position (u + 0.5, v + 0.5), Vulkan's centre of that pixel.
// Depth is in [0, 1] with the far plane at infinity (z_ndc = 1 - near / z), as the shadow volumes'
// extrusion to w = 0 needs.
#pragma once

#include "engine/track/calibration.h"

#include <glm/mat4x4.hpp>

namespace phantom::track {

glm::dmat4 projectionFromIntrinsics(const cv::Matx33d& cameraMatrix, int width, int height, double nearPlane);

// camera-from-world (or camera-from-tag) as a 4x4 matrix.
glm::dmat4 viewFromPose(const cv::Matx33d& rotation, const cv::Vec3d& translation);

}  // namespace phantom::track
