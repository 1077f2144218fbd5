// Optional smoothing of the tracked pose with the One-Euro filter (Casiez, Roussel & Vogel, CHI
// 2012): a first-order low-pass whose cutoff rises with the signal's speed, so that a still pose
// stops jittering while a moving one lags little. Translation is filtered per axis; rotation on
// the rotation group, as a step along the rotation vector from the previous filtered rotation to
// the new one, with the angular speed driving the cutoff. The pose filter also estimates the
// velocity of the poses it gives (pose_velocity.h), whether or not it smooths them, for predicting
// the pose to a later time.
#pragma once

#include "engine/track/pose_velocity.h"
#include "engine/track/tag_pose.h"

#include <optional>

namespace phantom::track {

struct OneEuroSettings {
    bool enabled = false;  // disabled: the filter passes poses through
    double minCutoff = 1.0;  // Hz, the cutoff at rest: lower is smoother and lags more
    double beta = 0.0;  // cutoff added per unit of speed (per m/s for translation, per rad/s for rotation)
    double derivativeCutoff = 1.0;  // Hz, the low-pass on the speed estimate
};

// One scalar channel. The first sample passes through.
class OneEuroFilter {
public:
    explicit OneEuroFilter(const OneEuroSettings& settings);
    // `timeSeconds` must increase from call to call (std::invalid_argument otherwise).
    double filter(double value, double timeSeconds);
    void reset() { previous_.reset(); }

private:
    struct State {
        double value;
        double speed;
        double time;
    };
    OneEuroSettings settings_;
    std::optional<State> previous_;
};

// The smoothing factor of a first-order low-pass at `cutoffHz` sampled `dtSeconds` apart.
double oneEuroAlpha(double cutoffHz, double dtSeconds);

// The low-pass on the pose velocity's finite differences: see docs/bench/tracking.md (prediction).
constexpr double kDefaultVelocityCutoffHz = 2.0;

class PoseFilter {
public:
    // Throws std::invalid_argument for a cutoff that is not positive or a negative beta.
    explicit PoseFilter(const OneEuroSettings& settings, double velocityCutoffHz = kDefaultVelocityCutoffHz);
    // `timeSeconds` must increase from call to call (std::invalid_argument otherwise).
    Pose filter(const Pose& pose, double timeSeconds);
    // The velocity of the poses filter() gave; nullopt until it gave two since the last reset.
    std::optional<PoseVelocity> velocity() const { return velocity_.velocity(); }
    void reset();  // the next pose passes through (after tracking was lost)

private:
    Pose smooth(const Pose& pose, double timeSeconds);

    OneEuroSettings settings_;
    PoseVelocityEstimator velocity_;
    OneEuroFilter x_, y_, z_;
    std::optional<Pose> previous_;
    double previousTime_ = 0;
    double angularSpeed_ = 0;
};

}  // namespace phantom::track
