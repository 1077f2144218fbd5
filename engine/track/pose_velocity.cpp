#include "engine/track/pose_velocity.h"

#include "engine/track/pose_filter.h"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace phantom::track {

cv::Vec3d rotationVector(const cv::Matx33d& r) {
    const double cosine = (r(0, 0) + r(1, 1) + r(2, 2) - 1) / 2;
    if (cosine < 0) {
        cv::Mat v;
        cv::Rodrigues(cv::Mat(r), v);
        return cv::Vec3d(v);
    }
    const cv::Vec3d skew = 0.5 * cv::Vec3d(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
    const double sine = cv::norm(skew);
    return sine > 0 ? skew * (std::atan2(sine, cosine) / sine) : skew;
}

cv::Matx33d rotationFromVector(const cv::Vec3d& v) {
    cv::Mat r;
    cv::Rodrigues(v, r);
    return cv::Matx33d(r);
}

Pose predictPose(const Pose& pose, const PoseVelocity& velocity, double seconds) {
    Pose predicted = pose;
    predicted.translation = pose.translation + velocity.linear * seconds;
    predicted.rotation = pose.rotation * rotationFromVector(velocity.angular * seconds);
    return predicted;
}

PoseVelocityEstimator::PoseVelocityEstimator(double cutoffHz) : cutoffHz_(cutoffHz) {
    if (!(cutoffHz > 0)) throw std::invalid_argument("pose velocity: the cutoff must be a positive frequency in Hz");
}

void PoseVelocityEstimator::update(const Pose& pose, double timeSeconds) {
    if (previous_) {
        const double dt = timeSeconds - previousTime_;
        if (!(dt > 0)) {
            throw std::invalid_argument("pose velocity: time must increase (got " + std::to_string(timeSeconds) + " s after " +
                                        std::to_string(previousTime_) + " s)");
        }
        const PoseVelocity raw{(pose.translation - previous_->translation) / dt,
                               rotationVector(previous_->rotation.t() * pose.rotation) / dt};
        if (!velocity_) {
            velocity_ = raw;
        } else {
            const double alpha = oneEuroAlpha(cutoffHz_, dt);
            velocity_->linear += alpha * (raw.linear - velocity_->linear);
            velocity_->angular += alpha * (raw.angular - velocity_->angular);
        }
    }
    previous_ = pose;
    previousTime_ = timeSeconds;
}

std::optional<PoseVelocity> PoseVelocityEstimator::velocity() const { return velocity_; }

void PoseVelocityEstimator::reset() {
    previous_.reset();
    velocity_.reset();
}

}  // namespace phantom::track
