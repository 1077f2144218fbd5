// The tracking the runtime runs once per camera frame: AprilTag detection, one camera pose from
// every mapped tag in view, optional One-Euro smoothing, the pose's velocity, and the
// hold-then-lost state.
#pragma once

#include "engine/track/calibration.h"
#include "engine/track/marker_map.h"
#include "engine/track/pose_filter.h"
#include "engine/track/tag_detector.h"
#include "engine/track/tracking_state.h"

#include <optional>
#include <vector>

namespace phantom::track {

struct TrackerSettings {
    DetectorSettings detector;
    OneEuroSettings smoothing;  // smoothing.enabled = false by default
    int holdFrames = 5;
    double ambiguityPixels = 1.0;  // see PoseOptions
    double velocityCutoffHz = kDefaultVelocityCutoffHz;  // see PoseVelocityEstimator
};

struct TrackResult {
    TrackingStatus status = TrackingStatus::Lost;
    std::optional<Pose> cameraFromWorld;  // smoothed when enabled; held while Held; empty when Lost
    std::vector<int> idsUsed;  // the mapped tags that gave this frame's pose (empty unless Tracked)
    bool ambiguous = false;
    double reprojectionError = 0;  // RMS pixels of this frame's unsmoothed pose (0 unless Tracked)
    uint64_t framesSinceSeen = 0;
    std::vector<TagDetection> detections;  // every tag found, mapped or not
    double timeSeconds = 0;  // the frame's time, as given to track()
    // The velocity of cameraFromWorld at timeSeconds, for predicting it to a later time: only
    // while Tracked, and from the second tracked frame on (a held pose is not moved on).
    std::optional<PoseVelocity> velocity;
};

class Tracker {
public:
    // Throws std::invalid_argument for bad detector or smoothing settings.
    Tracker(const TrackerSettings& settings, MarkerMap map, Calibration calibration);

    // `image`: 8-bit BGR or grey of the calibration's size (CalibrationError otherwise);
    // `timeSeconds` increases from frame to frame.
    TrackResult track(const cv::Mat& image, double timeSeconds);

private:
    TrackerSettings settings_;
    MarkerMap map_;
    Calibration calibration_;
    TagDetector detector_;
    PoseFilter filter_;
    TrackingState state_;
    std::optional<Pose> previous_;  // last unsmoothed pose, for choosing between a tag's candidates
    double previousTime_ = 0;
};

}  // namespace phantom::track
