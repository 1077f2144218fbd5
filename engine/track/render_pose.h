// The pose a frame renders with, kept explicit: which captured frame's tracking gave it and how far
// it was predicted. The target time is the capture time of the camera image the frame shows, not
// the display time: in video see-through the virtual content is composited over that image, which
// shows the world as it was when it was captured, so a pose predicted past it would put the content
// ahead of the real world it sits on. The prediction bridges the tracking's lag (the pose comes
// from an older image than the one drawn), using the tracked velocity.
#pragma once

#include "engine/track/tracking_thread.h"

#include <optional>

namespace phantom::track {

// A longer gap (tracking stalled) is bridged only this far: constant velocity is a short-range guess.
constexpr double kMaxPredictionSeconds = 0.25;

struct RenderPose {
    std::optional<Pose> cameraFromWorld;  // empty before the first result and while Lost: virtual content hidden
    TrackingStatus status = TrackingStatus::Lost;
    uint64_t imageSequence = 0;  // the camera image the frame shows
    std::optional<uint64_t> poseSequence;  // the captured frame whose tracking gave the pose; empty before the first result
    double predictedSeconds = 0;  // how far the pose was moved on by its velocity (0: not predicted)
    double ageMs = 0;  // capture time of the image shown minus that of the pose's image
};

// `tracked`: the newest result (null before the first); `shown`: the image the frame draws.
// A Tracked result with a velocity is predicted from its frame's time to the shown frame's time
// (at most kMaxPredictionSeconds); a Held pose is used as it is.
RenderPose renderPose(const TrackedFrame* tracked, const TrackingJob& shown);

}  // namespace phantom::track
