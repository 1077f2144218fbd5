// The One-Euro filter against the closed forms of a first-order low-pass: with beta = 0 it is one,
// with alpha = 1 / (1 + tau / dt) and tau = 1 / (2 pi minCutoff), so a ramp lags by exactly tau
// once settled and white noise keeps alpha / (2 - alpha) of its variance. And the pose filter:
// convergence to a constant pose, following a step, less jitter on a noisy still pose, rotation
// included, and pass-through when disabled. The pose velocity against a motion of constant linear
// and angular velocity (whose finite differences are exact), with smoothing on or off, and the
// prediction it gives against that motion's closed form.
#include "engine/track/pose_filter.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <numeric>
#include <numbers>
#include <random>

namespace phantom::track {
namespace {

constexpr double kRate = 60.0;  // Hz
constexpr double kDt = 1 / kRate;

OneEuroSettings settings(double minCutoff, double beta) { return OneEuroSettings{true, minCutoff, beta, 1.0}; }

double stddev(const std::vector<double>& values) {
    double mean = 0, square = 0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    for (double v : values) square += (v - mean) * (v - mean);
    return std::sqrt(square / static_cast<double>(values.size()));
}

TEST(OneEuro, ARampLagsByTheTimeConstantOfTheMinimumCutoff) {
    for (double cutoff : {0.5, 1.0, 3.0}) {
        OneEuroFilter filter(settings(cutoff, 0.0));
        const double speed = 0.4;  // units per second
        double lag = 0;
        for (int i = 0; i <= 20 * 60; ++i) {
            const double t = i * kDt;
            lag = (speed * t - filter.filter(speed * t, t)) / speed;
        }
        const double tau = 1 / (2 * std::numbers::pi * cutoff);
        EXPECT_NEAR(lag, tau, 1e-6 * tau) << cutoff;
    }
}

TEST(OneEuro, WhiteNoiseKeepsTheLowPassFractionOfItsVariance) {
    OneEuroFilter filter(settings(1.0, 0.0));
    std::mt19937 random(42);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double> in, out;
    for (int i = 0; i < 200000; ++i) {
        const double x = 5 + noise(random);
        const double y = filter.filter(x, i * kDt);
        if (i < 1000) continue;  // settled
        in.push_back(x);
        out.push_back(y);
    }
    const double alpha = oneEuroAlpha(1.0, kDt);
    const double expected = std::sqrt(alpha / (2 - alpha));
    EXPECT_NEAR(stddev(out) / stddev(in), expected, 0.03 * expected);
}

TEST(OneEuro, SpeedRaisesTheCutoffSoAStepIsFollowedFaster) {
    auto settleTime = [](double beta) {
        OneEuroFilter filter(settings(0.5, beta));
        filter.filter(0.0, 0.0);
        for (int i = 1; i < 600; ++i) {
            if (std::abs(filter.filter(1.0, i * kDt) - 1.0) < 0.01) return i * kDt;
        }
        return 1e9;
    };
    const double slow = settleTime(0.0), fast = settleTime(5.0);
    // beta = 0: the low-pass' error after n samples is (1 - alpha)^n.
    const double alpha = oneEuroAlpha(0.5, kDt);
    EXPECT_NEAR(slow, std::ceil(std::log(0.01) / std::log(1 - alpha)) * kDt, 0.5 * kDt);
    EXPECT_LT(fast, 0.5 * slow);
}

TEST(OneEuro, TimeMustIncreaseAndSettingsMustBeValid) {
    OneEuroFilter filter(settings(1.0, 0.0));
    filter.filter(1.0, 1.0);
    EXPECT_THROW(filter.filter(1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(filter.filter(1.0, 0.5), std::invalid_argument);
    EXPECT_THROW(OneEuroFilter(settings(0.0, 0.0)), std::invalid_argument);
    EXPECT_THROW(OneEuroFilter(settings(1.0, -1.0)), std::invalid_argument);
}

TEST(PoseFilter, ConvergesToAConstantPoseAndFollowsAStep) {
    PoseFilter filter(settings(1.0, 0.5));
    const Pose start{rotationFromVector({0.1, 0.2, 0.3}), {0.1, -0.2, 0.5}, 0};
    const Pose end{rotationFromVector({-0.3, 0.5, 0.1}), {0.3, 0.1, 0.8}, 0};
    filter.filter(start, 0);
    Pose out;
    double halfway = 0;
    for (int i = 1; i <= 10 * 60; ++i) {
        out = filter.filter(end, i * kDt);
        if (i == 30) halfway = cv::norm(out.translation - end.translation);
    }
    EXPECT_GT(halfway, 1e-4);  // smoothing happened: the step was not taken at once
    EXPECT_LT(cv::norm(out.translation - end.translation), 1e-9);
    EXPECT_LT(rotationAngle(out.rotation, end.rotation), 1e-7);  // acos near 1 resolves no finer
}

TEST(PoseFilter, ReducesTheJitterOfANoisyStillPose) {
    PoseFilter filter(settings(1.0, 0.05));
    std::mt19937 random(7);
    std::normal_distribution<double> millimetre(0.0, 0.001), milliradian(0.0, 0.001);
    const Pose truth{rotationFromVector({2.5, 0.1, -0.2}), {0.05, 0.02, 0.6}, 0};
    std::vector<double> inX, outX, inAngle, outAngle;
    for (int i = 0; i < 3000; ++i) {
        Pose noisy = truth;
        noisy.translation += cv::Vec3d(millimetre(random), millimetre(random), millimetre(random));
        noisy.rotation = truth.rotation * rotationFromVector({milliradian(random), milliradian(random), milliradian(random)});
        const Pose out = filter.filter(noisy, i * kDt);
        if (i < 300) continue;
        inX.push_back(noisy.translation[0]);
        outX.push_back(out.translation[0]);
        inAngle.push_back(rotationAngle(noisy.rotation, truth.rotation));
        outAngle.push_back(rotationAngle(out.rotation, truth.rotation));
    }
    std::printf("translation jitter %.3f -> %.3f mm, rotation error %.3f -> %.3f mrad (RMS)\n", 1e3 * stddev(inX), 1e3 * stddev(outX),
                1e3 * std::sqrt(std::inner_product(inAngle.begin(), inAngle.end(), inAngle.begin(), 0.0) / static_cast<double>(inAngle.size())),
                1e3 * std::sqrt(std::inner_product(outAngle.begin(), outAngle.end(), outAngle.begin(), 0.0) / static_cast<double>(outAngle.size())));
    EXPECT_LT(stddev(outX), 0.5 * stddev(inX));
    auto rms = [](const std::vector<double>& v) { return std::sqrt(std::inner_product(v.begin(), v.end(), v.begin(), 0.0) / static_cast<double>(v.size())); };
    EXPECT_LT(rms(outAngle), 0.5 * rms(inAngle));
}

TEST(PoseFilter, DisabledPassesPosesThrough) {
    OneEuroSettings off = settings(1.0, 0.0);
    off.enabled = false;
    PoseFilter filter(off);
    const Pose a{rotationFromVector({0.1, 0.2, 0.3}), {1, 2, 3}, 0.25};
    const Pose b{rotationFromVector({-0.5, 0.0, 0.3}), {4, 5, 6}, 0.5};
    filter.filter(a, 0);
    const Pose out = filter.filter(b, kDt);
    EXPECT_EQ(out.translation, b.translation);
    EXPECT_EQ(cv::norm(out.rotation - b.rotation), 0.0);
}

TEST(PoseFilter, AfterAResetTheNextPosePassesThrough) {
    PoseFilter filter(settings(1.0, 0.0));
    filter.filter(Pose{cv::Matx33d::eye(), {0, 0, 1}, 0}, 0);
    filter.reset();
    const Pose b{rotationFromVector({0.4, 0.0, 0.0}), {1, 0, 2}, 0};
    const Pose out = filter.filter(b, 0.5);
    EXPECT_LT(cv::norm(out.translation - b.translation), 1e-15);
    EXPECT_LT(rotationAngle(out.rotation, b.rotation), 1e-12);
}

// R(t) = R0 exp([w t]x), t(t) = t0 + v t: the motion the prediction assumes.
Pose constantVelocityPose(double t) {
    const Pose start{rotationFromVector({0.4, -1.1, 0.2}), {0.05, -0.1, 0.7}, 0};
    return predictPose(start, PoseVelocity{{0.2, -0.1, 0.05}, {0.3, 0.8, -0.4}}, t);
}

TEST(PoseVelocity, IsTheExactVelocityOfAConstantVelocityMotion) {
    for (bool smoothing : {false, true}) {
        OneEuroSettings s = settings(1.0, 20.0);
        s.enabled = smoothing;
        PoseFilter filter(s);
        EXPECT_FALSE(filter.velocity().has_value());
        for (int i = 0; i <= 5 * 60; ++i) filter.filter(constantVelocityPose(i * kDt), i * kDt);
        ASSERT_TRUE(filter.velocity().has_value());
        // Smoothed, the poses lag but move at the same velocity once settled.
        const double tolerance = smoothing ? 1e-4 : 1e-9;
        EXPECT_LT(cv::norm(filter.velocity()->linear - cv::Vec3d(0.2, -0.1, 0.05)), tolerance) << smoothing;
        EXPECT_LT(cv::norm(filter.velocity()->angular - cv::Vec3d(0.3, 0.8, -0.4)), tolerance) << smoothing;
        filter.reset();
        EXPECT_FALSE(filter.velocity().has_value());
    }
}

TEST(PoseVelocity, PredictsAConstantVelocityMotionAhead) {
    PoseVelocityEstimator estimator(2.0);
    for (int i = 0; i <= 60; ++i) estimator.update(constantVelocityPose(i * kDt), i * kDt);
    const Pose predicted = predictPose(constantVelocityPose(1.0), *estimator.velocity(), 0.1);
    const Pose truth = constantVelocityPose(1.1);
    EXPECT_LT(cv::norm(predicted.translation - truth.translation), 1e-12);
    EXPECT_LT(rotationAngle(predicted.rotation, truth.rotation), 1e-7);
}

TEST(PoseVelocity, LowPassesANoisyVelocityAndRejectsBadInput) {
    // A still pose with 1 mm of noise at 60 Hz: raw finite differences scatter by sqrt(2) x 60 mm/s;
    // the 2 Hz low-pass keeps alpha / (2 - alpha) of the variance of that white noise (alpha 0.17).
    PoseVelocityEstimator estimator(2.0);
    std::mt19937 random(3);
    std::normal_distribution<double> millimetre(0.0, 0.001);
    std::vector<double> speeds;
    for (int i = 0; i < 3000; ++i) {
        estimator.update(Pose{cv::Matx33d::eye(), {millimetre(random), 0, 0.5}, 0}, i * kDt);
        if (i > 60) speeds.push_back(estimator.velocity()->linear[0]);
    }
    const double raw = std::sqrt(2.0) * 0.001 * kRate;
    const double alpha = oneEuroAlpha(2.0, kDt);
    std::printf("velocity noise %.2f mm/s from %.1f mm/s raw\n", 1e3 * stddev(speeds), 1e3 * raw);
    EXPECT_LT(stddev(speeds), 1.5 * raw * std::sqrt(alpha / (2 - alpha)));
    EXPECT_THROW(estimator.update(Pose{}, 0.0), std::invalid_argument);
    EXPECT_THROW(PoseVelocityEstimator(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::track
