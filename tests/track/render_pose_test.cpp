// The pose a frame renders with: no result yet gives no pose; a tracked result is moved on from its
// frame's time to the shown frame's, by its velocity, at most kMaxPredictionSeconds; a held pose is
// not moved; the record says which captured frame gave the pose. And on the demo camera, against
// its true poses: a pose tracked three frames before the image shown, predicted, is closer to that
// image's true pose than the unpredicted one.
#include "engine/track/render_pose.h"

#include "engine/track/demo_camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

namespace phantom::track {
namespace {

TrackedFrame trackedAt(uint64_t sequence, TrackingStatus status, const Pose& pose, std::optional<PoseVelocity> velocity) {
    TrackedFrame frame;
    frame.sequence = sequence;
    frame.seconds = static_cast<double>(sequence) / 30;
    frame.captureTime = std::chrono::steady_clock::time_point(std::chrono::milliseconds(100 * sequence));
    frame.result.status = status;
    frame.result.cameraFromWorld = pose;
    frame.result.velocity = velocity;
    return frame;
}

TrackingJob shownAt(uint64_t sequence) {
    return {cv::Mat(), sequence, static_cast<double>(sequence) / 30, std::chrono::steady_clock::time_point(std::chrono::milliseconds(100 * sequence))};
}

TEST(RenderPose, BeforeTheFirstResultThereIsNoPose) {
    const RenderPose pose = renderPose(nullptr, shownAt(3));
    EXPECT_FALSE(pose.cameraFromWorld.has_value());
    EXPECT_FALSE(pose.poseSequence.has_value());
    EXPECT_EQ(pose.imageSequence, 3u);
}

TEST(RenderPose, ATrackedPoseIsMovedOnByItsVelocityToTheShownFrame) {
    const Pose start{rotationFromVector({0.3, -0.2, 0.1}), {0.1, 0.2, 0.6}, 0};
    const PoseVelocity velocity{{0.3, 0.0, -0.6}, {0.0, 1.5, 0.0}};
    const TrackedFrame tracked = trackedAt(10, TrackingStatus::Tracked, start, velocity);
    const RenderPose pose = renderPose(&tracked, shownAt(13));
    ASSERT_TRUE(pose.cameraFromWorld.has_value());
    EXPECT_EQ(pose.poseSequence, 10u);
    EXPECT_EQ(pose.imageSequence, 13u);
    EXPECT_NEAR(pose.predictedSeconds, 0.1, 1e-12);
    EXPECT_NEAR(pose.ageMs, 300.0, 1e-9);
    // 0.1 s at the velocity: translation (0.03, 0, -0.06), and 0.15 rad about the rotation's own y.
    EXPECT_LT(cv::norm(pose.cameraFromWorld->translation - cv::Vec3d(0.13, 0.2, 0.54)), 1e-12);
    const cv::Matx33d step = start.rotation.t() * pose.cameraFromWorld->rotation;
    EXPECT_LT(cv::norm(rotationVector(step) - cv::Vec3d(0, 0.15, 0)), 1e-12);
}

TEST(RenderPose, ALongGapIsBridgedOnlyUpToTheLimit) {
    const TrackedFrame tracked = trackedAt(0, TrackingStatus::Tracked, Pose{}, PoseVelocity{{1, 0, 0}, {0, 0, 0}});
    const RenderPose pose = renderPose(&tracked, shownAt(300));
    EXPECT_EQ(pose.predictedSeconds, kMaxPredictionSeconds);
    EXPECT_NEAR(pose.cameraFromWorld->translation[0], kMaxPredictionSeconds, 1e-12);
}

TEST(RenderPose, AHeldPoseOrTheSameFrameIsNotMoved) {
    const Pose start{rotationFromVector({0.3, -0.2, 0.1}), {0.1, 0.2, 0.6}, 0};
    const TrackedFrame held = trackedAt(4, TrackingStatus::Held, start, std::nullopt);
    RenderPose pose = renderPose(&held, shownAt(6));
    EXPECT_EQ(pose.status, TrackingStatus::Held);
    EXPECT_EQ(pose.predictedSeconds, 0.0);
    EXPECT_EQ(pose.cameraFromWorld->translation, start.translation);
    const TrackedFrame tracked = trackedAt(6, TrackingStatus::Tracked, start, PoseVelocity{{1, 1, 1}, {1, 1, 1}});
    pose = renderPose(&tracked, shownAt(6));
    EXPECT_EQ(pose.predictedSeconds, 0.0);
    EXPECT_EQ(pose.cameraFromWorld->translation, start.translation);
}

double positionErrorMm(const Pose& a, const Pose& b) {
    return 1e3 * cv::norm(a.rotation.t() * a.translation - b.rotation.t() * b.translation);
}

TEST(RenderPose, OnTheDemoCameraPredictionBeatsThePoseItStartsFrom) {
    // Tracked every 3rd frame (tracking at a third of the frame rate), each pose drawn on the image
    // 3 frames newer; 3 s of the orbit after 1 s for the velocity to settle.
    const cv::Size size(640, 480);
    Tracker tracker(TrackerSettings{}, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(size));
    std::vector<double> predicted, unpredicted, predictedDeg, unpredictedDeg;
    for (uint64_t k = 0; k < 120; k += 3) {
        TrackedFrame frame;
        frame.sequence = k;
        frame.seconds = static_cast<double>(k) / kDemoFps;
        frame.result = tracker.track(renderDemoFrame(k, size), frame.seconds);
        ASSERT_EQ(frame.result.status, TrackingStatus::Tracked) << k;
        if (k < 30) continue;
        const Pose truth = demoTruePose(k + 3);
        const RenderPose pose = renderPose(&frame, {cv::Mat(), k + 3, static_cast<double>(k + 3) / kDemoFps, {}});
        ASSERT_GT(pose.predictedSeconds, 0.0);
        predicted.push_back(positionErrorMm(*pose.cameraFromWorld, truth));
        unpredicted.push_back(positionErrorMm(*frame.result.cameraFromWorld, truth));
        predictedDeg.push_back(rotationAngle(pose.cameraFromWorld->rotation, truth.rotation) * 180 / std::numbers::pi);
        unpredictedDeg.push_back(rotationAngle(frame.result.cameraFromWorld->rotation, truth.rotation) * 180 / std::numbers::pi);
    }
    auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    std::printf("3 frames ahead: camera position error median %.2f mm predicted, %.2f mm not; rotation %.3f deg, %.3f deg\n",
                median(predicted), median(unpredicted), median(predictedDeg), median(unpredictedDeg));
    EXPECT_LT(median(predicted), 0.5 * median(unpredicted));
    EXPECT_LT(median(predictedDeg), median(unpredictedDeg));
}

}  // namespace
}  // namespace phantom::track
