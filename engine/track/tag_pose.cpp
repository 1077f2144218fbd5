#include "engine/track/tag_pose.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace phantom::track {

std::array<cv::Point3d, 4> tagCorners(double tagSize) {
    // apriltag orders its corners counter-clockwise in the image starting at the printed tag's
    // bottom-left: bottom-left, bottom-right, top-right, top-left.
    const double h = tagSize / 2;
    return {cv::Point3d(-h, -h, 0), cv::Point3d(h, -h, 0), cv::Point3d(h, h, 0), cv::Point3d(-h, h, 0)};
}

double rotationAngle(const cv::Matx33d& a, const cv::Matx33d& b) {
    const cv::Matx33d d = a.t() * b;
    const double c = std::clamp((d(0, 0) + d(1, 1) + d(2, 2) - 1) / 2, -1.0, 1.0);
    return std::acos(c);
}

TagPose estimateTagPose(const TagDetection& detection, const Calibration& calibration, const PoseOptions& options,
                        const std::optional<Pose>& previous) {
    if (!(options.tagSize > 0)) throw std::invalid_argument("the tag size must be positive");
    // IPPE_SQUARE wants top-left, top-right, bottom-right, bottom-left at (-h, h), (h, h), (h, -h), (-h, -h).
    const std::array<cv::Point3d, 4> corners = tagCorners(options.tagSize);
    const int order[4] = {3, 2, 1, 0};
    std::vector<cv::Point3d> object;
    std::vector<cv::Point2d> image;
    for (int k : order) {
        object.push_back(corners[k]);
        image.push_back(detection.corners[k]);
    }
    std::vector<cv::Mat> rotations, translations;
    cv::Mat errors;
    cv::solvePnPGeneric(object, image, cv::Mat(calibration.cameraMatrix), cv::Mat(calibration.distortion, true), rotations,
                        translations, false, cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(), cv::noArray(), errors);
    if (rotations.empty()) throw std::runtime_error("no pose for tag " + std::to_string(detection.id));
    std::vector<Pose> candidates;
    for (size_t i = 0; i < rotations.size(); ++i) {
        Pose pose;
        cv::Mat r;
        cv::Rodrigues(rotations[i], r);
        pose.rotation = cv::Matx33d(r);
        pose.translation = cv::Vec3d(translations[i]);
        pose.reprojectionError = errors.empty() ? 0.0 : errors.at<double>(static_cast<int>(i));
        candidates.push_back(pose);
    }
    if (candidates.size() == 1) candidates.push_back(candidates[0]);
    std::sort(candidates.begin(), candidates.end(),
              [](const Pose& a, const Pose& b) { return a.reprojectionError < b.reprojectionError; });
    TagPose result;
    result.ambiguous = candidates[1].reprojectionError < options.ambiguityPixels;
    int chosen = 0;
    if (previous) {
        chosen = rotationAngle(candidates[1].rotation, previous->rotation) < rotationAngle(candidates[0].rotation, previous->rotation)
                     ? 1
                     : 0;
    }
    result.chosen = candidates[static_cast<size_t>(chosen)];
    result.other = candidates[static_cast<size_t>(1 - chosen)];
    return result;
}

}  // namespace phantom::track
