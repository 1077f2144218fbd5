#include "engine/track/tracking_thread.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>

namespace phantom::track {

namespace {

// Linux gives each thread its own nice value: this lowers the calling thread's priority only. A
// failure (a sandbox refusing it) leaves the priority as it was, which costs frame time, not
// correctness.
void lowerPriority(int niceness) {
    if (niceness <= 0) return;
    const auto thread = static_cast<id_t>(syscall(SYS_gettid));
    errno = 0;
    const int current = getpriority(PRIO_PROCESS, thread);
    if (errno == 0) setpriority(PRIO_PROCESS, thread, current + niceness);
}

}  // namespace

TrackingThread::TrackingThread(const TrackerSettings& settings, MarkerMap map, Calibration calibration,
                               const TrackingThreadOptions& options)
    : tracker_(settings, std::move(map), std::move(calibration)) {
    thread_ = std::thread([this, niceness = options.niceness] { run(niceness); });
}

TrackingThread::~TrackingThread() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
}

void TrackingThread::submit(TrackingJob job) {
    {
        std::lock_guard lock(mutex_);
        if (pending_) ++counts_.skipped;
        pending_ = std::move(job);
        ++counts_.submitted;
    }
    changed_.notify_all();
}

void TrackingThread::run(int niceness) {
    lowerPriority(niceness);
    for (;;) {
        TrackingJob job;
        {
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [&] { return stopping_ || pending_.has_value(); });
            if (stopping_) return;
            job = std::move(*pending_);
            pending_.reset();
        }
        auto frame = std::make_shared<TrackedFrame>();
        frame->sequence = job.sequence;
        frame->seconds = job.seconds;
        frame->captureTime = job.captureTime;
        const auto start = std::chrono::steady_clock::now();
        try {
            frame->result = tracker_.track(job.image, job.seconds);
        } catch (...) {
            std::lock_guard lock(mutex_);
            error_ = std::current_exception();
            changed_.notify_all();
            return;
        }
        frame->trackedTime = std::chrono::steady_clock::now();
        std::lock_guard lock(mutex_);
        counts_.busySeconds += std::chrono::duration<double>(frame->trackedTime - start).count();
        ++counts_.tracked;
        latest_ = std::move(frame);
        changed_.notify_all();
    }
}

void TrackingThread::rethrowLocked() const {
    if (error_) std::rethrow_exception(error_);
}

std::shared_ptr<const TrackedFrame> TrackingThread::latest() const {
    std::lock_guard lock(mutex_);
    rethrowLocked();
    return latest_;
}

std::shared_ptr<const TrackedFrame> TrackingThread::waitFor(uint64_t sequence, std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    const bool arrived = changed_.wait_for(lock, timeout, [&] { return error_ || (latest_ && latest_->sequence >= sequence); });
    rethrowLocked();
    return arrived ? latest_ : nullptr;
}

TrackingCounts TrackingThread::counts() const {
    std::lock_guard lock(mutex_);
    return counts_;
}

}  // namespace phantom::track
