// Tracking on its own thread, so that detection time is not frame time. The renderer submits each
// camera frame it draws; the thread tracks the newest one submitted (latest wins: a frame replaced
// before the thread got to it is skipped, and counted) and publishes its result. The renderer reads
// the newest result without waiting (latest()), or, where a run must repeat exactly, waits for the
// result of the frame it is about to draw (waitFor()).
//
// The thread runs at a lower scheduling priority (a higher nice value) than the renderer: on a
// machine whose cores the renderer keeps busy (lavapipe on 2 cores) a full-resolution detection
// would otherwise take its time from the frames; at low priority it takes the time the renderer
// leaves, and the pose gets older instead (the prediction bridges that, render_pose.h).
#pragma once

#include "engine/track/tracker.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace phantom::track {

struct TrackingJob {
    cv::Mat image;  // read, never written, by the tracking thread: the renderer may share it
    uint64_t sequence = 0;  // the capture's frame number; increases from job to job
    double seconds = 0;  // the tracker's clock for this frame (Tracker::track); increases from job to job
    std::chrono::steady_clock::time_point captureTime;
};

// The tracking of one captured frame.
struct TrackedFrame {
    uint64_t sequence = 0;
    double seconds = 0;
    std::chrono::steady_clock::time_point captureTime;
    std::chrono::steady_clock::time_point trackedTime;  // when the result was published
    TrackResult result;
};

struct TrackingCounts {
    uint64_t submitted = 0;
    uint64_t tracked = 0;  // results published
    uint64_t skipped = 0;  // submitted frames replaced by a newer one before tracking started
    double busySeconds = 0;  // time spent in Tracker::track
};

struct TrackingThreadOptions {
    int niceness = 10;  // added to the caller's nice value (Linux: per thread); 0 keeps the caller's priority
};

class TrackingThread {
public:
    // Throws std::invalid_argument for bad tracker settings (Tracker), on the caller's thread.
    TrackingThread(const TrackerSettings& settings, MarkerMap map, Calibration calibration, const TrackingThreadOptions& options = {});
    ~TrackingThread();  // stops the thread after the frame in progress, if any, and joins it
    TrackingThread(const TrackingThread&) = delete;
    TrackingThread& operator=(const TrackingThread&) = delete;

    // Hands the thread a frame to track; a frame submitted before and not yet started is skipped.
    void submit(TrackingJob job);
    // The newest result, or null before the first. Rethrows an exception the tracker threw.
    std::shared_ptr<const TrackedFrame> latest() const;
    // Waits up to `timeout` for a result of frame `sequence` or a later one; null on timeout.
    // Rethrows an exception the tracker threw.
    std::shared_ptr<const TrackedFrame> waitFor(uint64_t sequence, std::chrono::milliseconds timeout) const;
    TrackingCounts counts() const;

private:
    void run(int niceness);
    void rethrowLocked() const;

    Tracker tracker_;
    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    std::optional<TrackingJob> pending_;
    std::shared_ptr<const TrackedFrame> latest_;
    TrackingCounts counts_;
    bool stopping_ = false;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace phantom::track
