// The camera's velocity from its tracked poses, and the pose it predicts a little later: what
// bridges the time between the camera image a pose was measured on and the newer image a frame
// renders (tracking runs on its own thread and lags the renderer by a frame or a few).
//
// Velocity of a camera-from-world pose (R, t): the translation's rate dt/dtime, and the angular
// rate w in R's own frame, R(time + s) = R(time) exp([w s]x). Both are finite differences of
// consecutive poses, low-passed at `cutoffHz` (a first-order filter, as One-Euro's speed): the
// cutoff trades noise (the pose's jitter divided by the frame interval) against lag behind a
// changing velocity.
#pragma once

#include "engine/track/tag_pose.h"

#include <optional>

namespace phantom::track {

struct PoseVelocity {
    cv::Vec3d linear{0, 0, 0};   // metres per second, of the camera-from-world translation
    cv::Vec3d angular{0, 0, 0};  // radians per second, in the rotation's own frame
};

// The rotation vector (axis times angle, radians) of `r`. OpenCV's Rodrigues returns zero below
// 1e-5 rad; near the identity the skew part is used, which is exact enough there.
cv::Vec3d rotationVector(const cv::Matx33d& r);
cv::Matx33d rotationFromVector(const cv::Vec3d& v);

// `pose` moved on by `seconds` at constant `velocity`.
Pose predictPose(const Pose& pose, const PoseVelocity& velocity, double seconds);

class PoseVelocityEstimator {
public:
    // Throws std::invalid_argument for a cutoff that is not positive.
    explicit PoseVelocityEstimator(double cutoffHz);
    // `timeSeconds` must increase from call to call (std::invalid_argument otherwise).
    void update(const Pose& pose, double timeSeconds);
    // nullopt until two poses were given since construction or the last reset.
    std::optional<PoseVelocity> velocity() const;
    void reset();

private:
    double cutoffHz_;
    std::optional<Pose> previous_;
    double previousTime_ = 0;
    std::optional<PoseVelocity> velocity_;
};

}  // namespace phantom::track
