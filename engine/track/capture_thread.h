// Reads a capture source on its own thread so that the renderer never waits on the camera. The
// renderer always gets the newest frame (latest wins); a frame replaced before it was taken is
// counted as dropped.
//
// A live source (a camera) is read as fast as it delivers. A non-live source (a file) is read
// frame after frame, one frame ahead of the consumer, and nothing is dropped, unless `paceFps`
// asks for it to be played as a live camera at that rate.
#pragma once

#include "engine/track/capture.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace phantom::track {

struct CaptureThreadOptions {
    double paceFps = 0;  // > 0: deliver a non-live source at this rate whether or not frames are taken
};

class CaptureThread {
public:
    explicit CaptureThread(std::unique_ptr<CaptureSource> source, const CaptureThreadOptions& options = {});
    ~CaptureThread();  // stops the thread (after the read in progress, if any) and joins it
    CaptureThread(const CaptureThread&) = delete;
    CaptureThread& operator=(const CaptureThread&) = delete;

    // The newest frame not yet taken, or nullopt. Rethrows an exception the source threw.
    std::optional<CapturedFrame> takeLatest();
    // Waits up to `timeout` for a frame; nullopt on timeout or when the stream has ended and
    // nothing is left to take. Rethrows an exception the source threw.
    std::optional<CapturedFrame> waitLatest(std::chrono::milliseconds timeout);

    bool ended() const;  // the source reached its end (a last frame may still be waiting to be taken)
    uint64_t dropped() const;
    const CaptureSource& source() const { return *source_; }

private:
    void run();
    std::optional<CapturedFrame> takeLocked();

    std::unique_ptr<CaptureSource> source_;
    bool paced_;
    std::chrono::steady_clock::duration period_{};
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::optional<CapturedFrame> latest_;
    uint64_t dropped_ = 0;
    bool ended_ = false;
    bool stopping_ = false;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace phantom::track
