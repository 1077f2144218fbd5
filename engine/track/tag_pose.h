// The camera-from-tag pose of a square marker: both planar-pose candidates (OpenCV's IPPE_SQUARE,
// which models the lens distortion of the calibration), their reprojection errors, the choice of
// the one closest to the previous frame, and an ambiguity flag when both fit about equally well
// (frontal views flip between them): both reproject within `ambiguityPixels`.
//
// Tag frame: origin at the centre of the black square, x right and y up as the tag is printed, z
// out of the tag towards the viewer; the pose maps tag points into OpenCV's camera frame (x right,
// y down, z forward), in metres.
#pragma once

#include "engine/track/calibration.h"
#include "engine/track/tag_detector.h"

#include <optional>

namespace phantom::track {

struct Pose {
    cv::Matx33d rotation = cv::Matx33d::eye();
    cv::Vec3d translation{0, 0, 0};
    double reprojectionError = 0;  // RMS, pixels
};

struct TagPose {
    Pose chosen;
    Pose other;
    bool ambiguous = false;
};

struct PoseOptions {
    double tagSize = 0.1;           // edge of the black square, metres
    double ambiguityPixels = 1.0;   // ambiguous when the other candidate too fits within this RMS error
};

// `previous`: the pose chosen last frame, if any; the candidate closer to it in rotation wins then,
// otherwise the one with the lower reprojection error.
TagPose estimateTagPose(const TagDetection& detection, const Calibration& calibration, const PoseOptions& options,
                        const std::optional<Pose>& previous = std::nullopt);

// The tag's corners in the tag frame, in apriltag's corner order (detection.corners).
std::array<cv::Point3d, 4> tagCorners(double tagSize);

// Angle between two rotations, radians.
double rotationAngle(const cv::Matx33d& a, const cv::Matx33d& b);

}  // namespace phantom::track
