// Photographs of square markers without a camera: a tag's bit pattern from libapriltag's family,
// drawn into an image through the homography of its plane, for the demo camera and the benchmarks.
#pragma once

#include "engine/track/calibration.h"
#include "engine/track/tag_pose.h"

#include <opencv2/core.hpp>

namespace phantom::track {

// The tag36h11 pattern of `id` from libapriltag's family bits, with its white margin, one texel
// per bit (10 x 10, 8-bit grey). Throws std::invalid_argument for an id outside the family.
cv::Mat tag36h11Pattern(int id);

// Draws `pattern` (black square: all but its outer ring of texels) as a tag of `tagSize` metres at
// `cameraFromTag` into `image` (8-bit, 1 or 3 channels), bilinearly filtered, over what is there.
// No lens distortion is modelled: `calibration` must have none.
void drawTag(cv::Mat& image, const cv::Mat& pattern, double tagSize, const Pose& cameraFromTag, const Calibration& calibration);

// The tag frame's corners (tagCorners order) projected into the image with the calibration.
std::array<cv::Point2d, 4> projectTagCorners(double tagSize, const Pose& cameraFromTag, const Calibration& calibration);

}  // namespace phantom::track
