#include "engine/track/tracker.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace phantom::track {

Tracker::Tracker(const TrackerSettings& settings, MarkerMap map, Calibration calibration)
    : settings_(settings), map_(std::move(map)), calibration_(std::move(calibration)), detector_(settings.detector),
      filter_(settings.smoothing), state_(settings.holdFrames) {}

TrackResult Tracker::track(const cv::Mat& image, double timeSeconds) {
    if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
        throw std::invalid_argument("the tracker needs an 8-bit BGR or grey frame");
    }
    checkFrameSize(calibration_, "the tracked camera", image.cols, image.rows);
    cv::Mat gray;
    if (image.channels() == 3) {
        cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
    } else {
        gray = image;
    }
    TrackResult result;
    result.detections = detector_.detect(gray);
    const std::optional<CameraPose> measured =
        estimateCameraPose(result.detections, map_, calibration_, previous_, settings_.ambiguityPixels);
    std::optional<Pose> pose;
    if (measured) {
        previous_ = measured->cameraFromWorld;
        pose = filter_.filter(measured->cameraFromWorld, timeSeconds);
        result.idsUsed = measured->idsUsed;
        result.ambiguous = measured->ambiguous;
        result.reprojectionError = measured->cameraFromWorld.reprojectionError;
    }
    const TrackingUpdate update = state_.update(pose);
    if (update.status == TrackingStatus::Lost) {
        // A pose found again after a loss starts afresh: no smoothing towards, and no candidate
        // choice by, a pose from before.
        previous_.reset();
        filter_.reset();
    }
    result.status = update.status;
    result.cameraFromWorld = update.pose;
    result.framesSinceSeen = update.framesSinceSeen;
    return result;
}

}  // namespace phantom::track
