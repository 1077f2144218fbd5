// The remap table the GPU undistortion pass reads: for every pixel of the undistorted image, the
// position in the distorted camera image to sample (OpenCV pixel coordinates: the centre of pixel
// (0, 0) is (0, 0)), computed once from the calibration with cv::initUndistortRectifyMap.
//
// The undistorted image keeps the calibration's camera matrix (the new camera matrix passed to
// OpenCV is K itself, no rectification): the calibration's K then describes the undistorted image
// exactly, with zero distortion, so projectionFromIntrinsics(K) lines virtual content up with it.
// The price: near the border some undistorted pixels map outside the source (barrel distortion),
// and some source pixels fall outside the undistorted frame.
#pragma once

#include "engine/track/calibration.h"

#include <vector>

namespace phantom::track {

struct UndistortMap {
    int width = 0;
    int height = 0;
    std::vector<float> sourcePositions;  // x, y per output pixel, row-major
};

// Throws CalibrationError when the calibration has no image size.
UndistortMap computeUndistortMap(const Calibration& calibration);

}  // namespace phantom::track
