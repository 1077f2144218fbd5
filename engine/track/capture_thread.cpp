#include "engine/track/capture_thread.h"

#include <stdexcept>

namespace phantom::track {

CaptureThread::CaptureThread(std::unique_ptr<CaptureSource> source, const CaptureThreadOptions& options)
    : source_(std::move(source)), paced_(options.paceFps > 0) {
    if (!source_) throw std::invalid_argument("CaptureThread needs a source");
    if (!(options.paceFps >= 0)) throw std::invalid_argument("the capture pace must be a positive number of frames per second, or 0");
    if (paced_) period_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / options.paceFps));
    thread_ = std::thread([this] { run(); });
}

CaptureThread::~CaptureThread() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
}

void CaptureThread::run() {
    const bool dropsAllowed = paced_ || source_->live();
    auto due = std::chrono::steady_clock::now();
    try {
        for (;;) {
            {
                std::unique_lock lock(mutex_);
                // A file waits for its consumer: the frame in the slot is the one frame of look-ahead.
                changed_.wait(lock, [&] { return stopping_ || dropsAllowed || !latest_; });
                if (stopping_) return;
            }
            if (paced_) {
                std::unique_lock lock(mutex_);
                if (changed_.wait_until(lock, due, [&] { return stopping_; })) return;
                due += period_;
            }
            std::optional<CapturedFrame> frame = source_->read();
            std::lock_guard lock(mutex_);
            if (!frame) {
                ended_ = true;
                changed_.notify_all();
                return;
            }
            if (latest_) ++dropped_;
            latest_ = std::move(frame);
            changed_.notify_all();
        }
    } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        changed_.notify_all();
    }
}

std::optional<CapturedFrame> CaptureThread::takeLocked() {
    if (error_) std::rethrow_exception(error_);
    std::optional<CapturedFrame> frame = std::move(latest_);
    latest_.reset();
    if (frame) changed_.notify_all();
    return frame;
}

std::optional<CapturedFrame> CaptureThread::takeLatest() {
    std::lock_guard lock(mutex_);
    return takeLocked();
}

std::optional<CapturedFrame> CaptureThread::waitLatest(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return latest_.has_value() || ended_ || error_; });
    return takeLocked();
}

bool CaptureThread::ended() const {
    std::lock_guard lock(mutex_);
    return ended_;
}

uint64_t CaptureThread::dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
}

}  // namespace phantom::track
