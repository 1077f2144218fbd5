// The tracker on the demo camera's frames against the demo's true poses (an orbit computed in
// closed form, rendered by warping libapriltag's own tag36h11 bits), the demo's pattern against the
// real tag image in tests/data, and tracking loss on frames without a tag.
#include "engine/track/tracker.h"

#include "engine/track/capture_thread.h"
#include "engine/track/demo_camera.h"
#include "engine/track/synthetic_tag.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <numbers>

namespace phantom::track {
namespace {

const std::filesystem::path kData = PHANTOM_TEST_DATA;

TEST(SyntheticTag, LibapriltagsPatternIsTheRealTagImage) {
    for (int id = 0; id < 4; ++id) {
        const cv::Mat real = cv::imread((kData / "apriltag" / "tag36h11" / cv::format("tag36_11_%05d.png", id)).string(), cv::IMREAD_GRAYSCALE);
        ASSERT_FALSE(real.empty()) << id;
        const cv::Mat drawn = tag36h11Pattern(id);
        ASSERT_EQ(drawn.size(), real.size()) << id;
        EXPECT_EQ(cv::norm(drawn, real, cv::NORM_INF), 0.0) << id;
    }
    EXPECT_THROW(tag36h11Pattern(100000), std::invalid_argument);
}

struct DemoRun {
    double worstDegrees = 0, worstRelative = 0;
    int tracked = 0;
};

DemoRun trackDemo(const TrackerSettings& settings, cv::Size size, int frames, int stride) {
    Tracker tracker(settings, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(size));
    DemoRun run;
    for (int i = 0; i < frames; ++i) {
        const uint64_t sequence = static_cast<uint64_t>(i * stride);
        const TrackResult result = tracker.track(renderDemoFrame(sequence, size), static_cast<double>(sequence) / kDemoFps);
        if (result.status != TrackingStatus::Tracked) continue;
        ++run.tracked;
        const Pose truth = demoTruePose(sequence);
        run.worstDegrees = std::max(run.worstDegrees, rotationAngle(result.cameraFromWorld->rotation, truth.rotation) * 180 / std::numbers::pi);
        run.worstRelative = std::max(run.worstRelative, cv::norm(result.cameraFromWorld->translation - truth.translation) / cv::norm(truth.translation));
        EXPECT_EQ(result.idsUsed, std::vector<int>{kDemoTagId});
        EXPECT_FALSE(result.ambiguous) << sequence;
    }
    return run;
}

TEST(Tracker, RecoversTheDemoCamerasTruePose) {
    // 24 frames spread over 96 s of the orbit (every 120th frame): every azimuth, the whole range
    // of tilt and distance.
    TrackerSettings settings;
    settings.detector.decimate = 1.0f;
    settings.detector.refineEdges = false;
    const DemoRun run = trackDemo(settings, {640, 480}, 24, 120);
    std::printf("demo 640x480, decimate 1: %d/24 tracked, worst %.3f deg, %.3f%% of the distance\n", run.tracked, run.worstDegrees,
                100 * run.worstRelative);
    EXPECT_EQ(run.tracked, 24);
    EXPECT_LT(run.worstDegrees, 0.5);
    EXPECT_LT(run.worstRelative, 0.01);
}

TEST(Tracker, RecoversTheDemoPoseWithTheDefaultDetectorSettings) {
    const DemoRun run = trackDemo(TrackerSettings{}, {640, 480}, 12, 240);
    std::printf("demo 640x480, default settings (decimate 2, edge refinement): %d/12 tracked, worst %.3f deg, %.3f%%\n", run.tracked,
                run.worstDegrees, 100 * run.worstRelative);
    EXPECT_EQ(run.tracked, 12);
    EXPECT_LT(run.worstDegrees, 0.5);
    EXPECT_LT(run.worstRelative, 0.01);
}

TEST(Tracker, TracksTheDemoCameraThroughTheCaptureThread) {
    // The runtime's path: demo source -> capture thread -> tracker, frame after frame. At 320x240
    // the tag is about 75 px across, below the ~100 px where 0.5 degrees holds (pose_test's size
    // sweep): 1 degree here.
    const cv::Size size(320, 240);
    CaptureThread capture(openCapture("demo:320x240"));
    Tracker tracker(TrackerSettings{}, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(size));
    for (uint64_t expected = 0; expected < 8; ++expected) {
        const std::optional<CapturedFrame> frame = capture.waitLatest(std::chrono::seconds(10));
        ASSERT_TRUE(frame.has_value());
        EXPECT_EQ(frame->sequence, expected);
        const TrackResult result = tracker.track(frame->image, static_cast<double>(frame->sequence) / kDemoFps);
        ASSERT_EQ(result.status, TrackingStatus::Tracked) << expected;
        const Pose truth = demoTruePose(frame->sequence);
        EXPECT_LT(rotationAngle(result.cameraFromWorld->rotation, truth.rotation) * 180 / std::numbers::pi, 1.0) << expected;
        EXPECT_LT(cv::norm(result.cameraFromWorld->translation - truth.translation) / cv::norm(truth.translation), 0.01) << expected;
    }
    EXPECT_EQ(capture.dropped(), 0u);
}

TEST(Tracker, HoldsThenLosesThePoseWhenTheTagDisappears) {
    TrackerSettings settings;
    settings.holdFrames = 2;
    const cv::Size size(320, 240);
    Tracker tracker(settings, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(size));
    std::unique_ptr<CaptureSource> demo = openCapture("demo:320x240");
    const TrackResult seen = tracker.track(demo->read()->image, 0.0);
    ASSERT_EQ(seen.status, TrackingStatus::Tracked);
    const cv::Mat empty(size, CV_8UC3, cv::Scalar::all(128));
    const std::vector<TrackingStatus> expected = {TrackingStatus::Held, TrackingStatus::Held, TrackingStatus::Lost, TrackingStatus::Lost};
    for (size_t i = 0; i < expected.size(); ++i) {
        const TrackResult result = tracker.track(empty, 0.1 * static_cast<double>(i + 1));
        EXPECT_EQ(result.status, expected[i]) << i;
        EXPECT_EQ(result.cameraFromWorld.has_value(), expected[i] == TrackingStatus::Held) << i;
        if (result.cameraFromWorld) {
            EXPECT_EQ(result.cameraFromWorld->translation, seen.cameraFromWorld->translation);
        }
        EXPECT_TRUE(result.idsUsed.empty());
        EXPECT_EQ(result.framesSinceSeen, i + 1);
    }
    EXPECT_EQ(tracker.track(demo->read()->image, 1.0).status, TrackingStatus::Tracked);
}

TEST(Tracker, AFrameOfTheWrongSizeIsAnError) {
    Tracker tracker(TrackerSettings{}, MarkerMap::singleTag(0, 0.1), demoCalibration({320, 240}));
    try {
        tracker.track(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0)), 0);
        ADD_FAILURE() << "no error";
    } catch (const CalibrationError& e) {
        EXPECT_NE(std::string(e.what()).find("640x480"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace phantom::track
