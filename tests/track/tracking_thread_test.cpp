// The tracking thread on the demo camera's frames: waiting for each frame gives exactly the poses a
// synchronous tracker gives; frames submitted faster than they are tracked are each either tracked
// or counted as skipped, results come newest-first in ascending order and stay accurate against the
// true poses; a reader polling latest() while frames are submitted (a ThreadSanitizer target) only
// ever sees ascending results; a tracker error reaches the renderer.
#include "engine/track/tracking_thread.h"

#include "engine/track/demo_camera.h"

#include <gtest/gtest.h>

#include <atomic>
#include <numbers>
#include <thread>
#include <vector>

namespace phantom::track {
namespace {

using namespace std::chrono_literals;

const cv::Size kSize(320, 240);

TrackingJob demoJob(uint64_t sequence) {
    return {renderDemoFrame(sequence, kSize), sequence, static_cast<double>(sequence) / kDemoFps, std::chrono::steady_clock::now()};
}

TEST(TrackingThread, WaitingForEachFrameGivesTheSynchronousTrackersPoses) {
    TrackingThread thread(TrackerSettings{}, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(kSize));
    Tracker reference(TrackerSettings{}, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(kSize));
    for (uint64_t k = 0; k < 6; ++k) {
        const TrackingJob job = demoJob(k * 7);
        thread.submit(job);
        const std::shared_ptr<const TrackedFrame> result = thread.waitFor(job.sequence, 10s);
        ASSERT_NE(result, nullptr);
        EXPECT_EQ(result->sequence, job.sequence);
        const TrackResult expected = reference.track(job.image, job.seconds);
        ASSERT_EQ(result->result.status, expected.status);
        ASSERT_TRUE(result->result.cameraFromWorld.has_value());
        EXPECT_EQ(result->result.cameraFromWorld->translation, expected.cameraFromWorld->translation);
        EXPECT_EQ(cv::norm(result->result.cameraFromWorld->rotation - expected.cameraFromWorld->rotation), 0.0);
        EXPECT_EQ(result->result.velocity.has_value(), k > 0);
    }
    const TrackingCounts counts = thread.counts();
    EXPECT_EQ(counts.submitted, 6u);
    EXPECT_EQ(counts.tracked, 6u);
    EXPECT_EQ(counts.skipped, 0u);
}

TEST(TrackingThread, FramesSubmittedFasterThanTrackedAreSkippedAndCounted) {
    constexpr uint64_t kFrames = 40;
    std::vector<TrackingJob> jobs;
    for (uint64_t k = 0; k < kFrames; ++k) jobs.push_back(demoJob(k));
    TrackingThread thread(TrackerSettings{}, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(kSize));
    std::vector<uint64_t> seen;
    for (const TrackingJob& job : jobs) {
        thread.submit(job);
        // The renderer's way: whatever is newest, without waiting.
        if (const auto newest = thread.latest(); newest && (seen.empty() || seen.back() != newest->sequence)) {
            EXPECT_LE(newest->sequence, job.sequence);
            seen.push_back(newest->sequence);
        }
        std::this_thread::sleep_for(5ms);  // a renderer's frame, shorter than a tracking
    }
    const std::shared_ptr<const TrackedFrame> last = thread.waitFor(kFrames - 1, 10s);
    ASSERT_NE(last, nullptr);
    EXPECT_EQ(last->sequence, kFrames - 1);
    const TrackingCounts counts = thread.counts();
    std::printf("%lu submitted: %lu tracked, %lu skipped; the renderer saw %zu distinct results\n",
                static_cast<unsigned long>(counts.submitted), static_cast<unsigned long>(counts.tracked),
                static_cast<unsigned long>(counts.skipped), seen.size());
    EXPECT_EQ(counts.submitted, kFrames);
    EXPECT_EQ(counts.tracked + counts.skipped, kFrames);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    ASSERT_EQ(last->result.status, TrackingStatus::Tracked);
    const Pose truth = demoTruePose(last->sequence);
    EXPECT_LT(rotationAngle(last->result.cameraFromWorld->rotation, truth.rotation) * 180 / std::numbers::pi, 1.0);
    EXPECT_LT(cv::norm(last->result.cameraFromWorld->translation - truth.translation) / cv::norm(truth.translation), 0.01);
}

TEST(TrackingThread, AReaderPollingWhileFramesArriveSeesAscendingResults) {
    constexpr uint64_t kFrames = 24;
    std::vector<TrackingJob> jobs;
    for (uint64_t k = 0; k < kFrames; ++k) jobs.push_back(demoJob(k));
    TrackingThread thread(TrackerSettings{}, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(kSize));
    std::atomic<bool> done = false;
    std::atomic<bool> ascending = true;
    std::atomic<uint64_t> polls = 0;
    std::thread reader([&] {
        uint64_t newest = 0;
        while (!done) {
            if (const auto result = thread.latest()) {
                if (result->sequence < newest) ascending = false;
                newest = result->sequence;
                if (result->result.cameraFromWorld) (void)cv::norm(result->result.cameraFromWorld->translation);
            }
            ++polls;
        }
    });
    for (const TrackingJob& job : jobs) {
        thread.submit(job);
        std::this_thread::sleep_for(2ms);
    }
    EXPECT_NE(thread.waitFor(kFrames - 1, 10s), nullptr);
    done = true;
    reader.join();
    EXPECT_TRUE(ascending);
    EXPECT_GT(polls.load(), 0u);
    const TrackingCounts counts = thread.counts();
    EXPECT_EQ(counts.tracked + counts.skipped, kFrames);
}

TEST(TrackingThread, ATrackerErrorReachesTheRenderer) {
    TrackingThread thread(TrackerSettings{}, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(kSize));
    thread.submit({cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0)), 0, 0.0, std::chrono::steady_clock::now()});
    EXPECT_THROW(thread.waitFor(0, 10s), CalibrationError);
    EXPECT_THROW(thread.latest(), CalibrationError);
}

TEST(TrackingThread, BadSettingsFailOnTheCallersThread) {
    TrackerSettings bad;
    bad.detector.family = "tag99h99";
    EXPECT_THROW(TrackingThread(bad, MarkerMap::singleTag(0, 0.1), demoCalibration(kSize)), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::track
