#include "engine/track/tracker.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace phantom::track {

Tracker::Tracker(const TrackerSettings& settings, MarkerMap map, Calibration calibration)
    : settings_(settings), map_(std::move(map)), calibration_(std::move(calibration)), detector_(settings.detector),
      filter_(settings.smoothing, settings.velocityCutoffHz), state_(settings.holdFrames) {}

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
    result.timeSeconds = timeSeconds;
    result.detections = detector_.detect(gray);
    // The prior for choosing between a tag's planar candidates: the last pose, moved on to this
    // frame's time (frames the tracking thread skipped widen the gap).
    std::optional<Pose> prior = previous_;
    if (prior && filter_.velocity()) prior = predictPose(*prior, *filter_.velocity(), timeSeconds - previousTime_);
    const std::optional<CameraPose> measured =
        estimateCameraPose(result.detections, map_, calibration_, prior, settings_.ambiguityPixels);
    std::optional<Pose> pose;
    if (measured) {
        previous_ = measured->cameraFromWorld;
        previousTime_ = timeSeconds;
        pose = filter_.filter(measured->cameraFromWorld, timeSeconds);
        result.idsUsed = measured->idsUsed;
        result.ambiguous = measured->ambiguous;
        result.reprojectionError = measured->cameraFromWorld.reprojectionError;
        result.velocity = filter_.velocity();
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
