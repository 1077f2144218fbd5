#include "engine/track/render_pose.h"

#include <algorithm>

namespace phantom::track {

RenderPose renderPose(const TrackedFrame* tracked, const TrackingJob& shown) {
    RenderPose pose;
    pose.imageSequence = shown.sequence;
    if (!tracked) return pose;
    pose.poseSequence = tracked->sequence;
    pose.status = tracked->result.status;
    pose.cameraFromWorld = tracked->result.cameraFromWorld;
    pose.ageMs = std::chrono::duration<double, std::milli>(shown.captureTime - tracked->captureTime).count();
    const double gap = std::min(shown.seconds - tracked->seconds, kMaxPredictionSeconds);
    if (pose.cameraFromWorld && tracked->result.velocity && gap > 0) {
        pose.cameraFromWorld = predictPose(*pose.cameraFromWorld, *tracked->result.velocity, gap);
        pose.predictedSeconds = gap;
    }
    return pose;
}

}  // namespace phantom::track
