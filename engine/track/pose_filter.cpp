#include "engine/track/pose_filter.h"

#include <cmath>
#include <numbers>
#include <string>
#include <stdexcept>

namespace phantom::track {

namespace {

void checkSettings(const OneEuroSettings& settings) {
    if (!(settings.minCutoff > 0)) throw std::invalid_argument("One-Euro filter: minCutoff must be a positive frequency in Hz");
    if (!(settings.derivativeCutoff > 0)) throw std::invalid_argument("One-Euro filter: derivativeCutoff must be a positive frequency in Hz");
    if (!(settings.beta >= 0)) throw std::invalid_argument("One-Euro filter: beta must not be negative");
}

double elapsed(double time, double previousTime) {
    const double dt = time - previousTime;
    if (!(dt > 0)) {
        throw std::invalid_argument("One-Euro filter: time must increase (got " + std::to_string(time) + " s after " +
                                    std::to_string(previousTime) + " s)");
    }
    return dt;
}

}  // namespace

double oneEuroAlpha(double cutoffHz, double dtSeconds) {
    const double tau = 1 / (2 * std::numbers::pi * cutoffHz);
    return 1 / (1 + tau / dtSeconds);
}

OneEuroFilter::OneEuroFilter(const OneEuroSettings& settings) : settings_(settings) { checkSettings(settings); }

double OneEuroFilter::filter(double value, double timeSeconds) {
    if (!previous_) {
        previous_ = State{value, 0, timeSeconds};
        return value;
    }
    const double dt = elapsed(timeSeconds, previous_->time);
    const double rawSpeed = (value - previous_->value) / dt;
    const double speed = previous_->speed + oneEuroAlpha(settings_.derivativeCutoff, dt) * (rawSpeed - previous_->speed);
    const double cutoff = settings_.minCutoff + settings_.beta * std::abs(speed);
    const double filtered = previous_->value + oneEuroAlpha(cutoff, dt) * (value - previous_->value);
    previous_ = State{filtered, speed, timeSeconds};
    return filtered;
}

PoseFilter::PoseFilter(const OneEuroSettings& settings, double velocityCutoffHz)
    : settings_(settings), velocity_(velocityCutoffHz), x_(settings), y_(settings), z_(settings) {}

Pose PoseFilter::filter(const Pose& pose, double timeSeconds) {
    const Pose result = settings_.enabled ? smooth(pose, timeSeconds) : pose;
    velocity_.update(result, timeSeconds);
    return result;
}

Pose PoseFilter::smooth(const Pose& pose, double timeSeconds) {
    Pose result = pose;
    result.translation = {x_.filter(pose.translation[0], timeSeconds), y_.filter(pose.translation[1], timeSeconds),
                          z_.filter(pose.translation[2], timeSeconds)};
    if (previous_) {
        const double dt = elapsed(timeSeconds, previousTime_);
        const cv::Vec3d step = rotationVector(previous_->rotation.t() * pose.rotation);
        const double rawSpeed = cv::norm(step) / dt;
        angularSpeed_ += oneEuroAlpha(settings_.derivativeCutoff, dt) * (rawSpeed - angularSpeed_);
        const double alpha = oneEuroAlpha(settings_.minCutoff + settings_.beta * angularSpeed_, dt);
        result.rotation = previous_->rotation * rotationFromVector(step * alpha);
    }
    previous_ = result;
    previousTime_ = timeSeconds;
    return result;
}

void PoseFilter::reset() {
    velocity_.reset();
    x_.reset();
    y_.reset();
    z_.reset();
    previous_.reset();
    angularSpeed_ = 0;
}

}  // namespace phantom::track
