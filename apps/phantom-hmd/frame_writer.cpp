#include "apps/phantom-hmd/frame_writer.h"

#include "apps/phantom-hmd/run_stats.h"

#include <chrono>
#include <cstring>

namespace phantom::apps {

FrameWriter::FrameWriter(std::vector<std::unique_ptr<FrameSink>> sinks, uint32_t width, uint32_t height, uint32_t views,
                         size_t hostFrames)
    : sinks_(std::move(sinks)), viewWidth_(width), height_(height), views_(views), hostFrames_(hostFrames) {
    for (size_t i = 0; i < hostFrames; ++i) {
        HostFrame frame;
        frame.width = width * views;
        frame.height = height;
        frame.rgba.resize(size_t{frame.width} * height * 4);
        free_.push_back(std::move(frame));
    }
    thread_ = std::thread([this] { run(); });
}

FrameWriter::~FrameWriter() {
    {
        std::lock_guard lock(mutex_);
        closing_ = true;
        queued_.clear();
    }
    changed_.notify_all();
    thread_.join();
}

void FrameWriter::push(const uint8_t* readback, uint64_t number) {
    std::unique_lock lock(mutex_);
    rethrowFailure();
    if (free_.empty()) {
        ++waits_;
        changed_.wait(lock, [&] { return !free_.empty() || failure_; });
        rethrowFailure();
    }
    HostFrame frame = std::move(free_.back());
    free_.pop_back();
    lock.unlock();

    frame.number = number;
    const size_t viewRow = size_t{viewWidth_} * 4;
    for (uint32_t view = 0; view < views_; ++view) {
        const uint8_t* source = readback + view * viewRow * height_;
        for (uint32_t y = 0; y < height_; ++y) {
            std::memcpy(frame.rgba.data() + (size_t{y} * views_ + view) * viewRow, source + y * viewRow, viewRow);
        }
    }

    lock.lock();
    queued_.push_back(std::move(frame));
    lock.unlock();
    changed_.notify_all();
}

void FrameWriter::finish() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (queued_.empty() && !busy_) || failure_; });
    rethrowFailure();
    // The writer thread is idle now and touches no sink until the next push.
    for (const std::unique_ptr<FrameSink>& sink : sinks_) sink->finish();
}

void FrameWriter::rethrowFailure() {
    if (failure_) std::rethrow_exception(failure_);
}

void FrameWriter::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return closing_ || !queued_.empty(); });
        if (closing_) return;
        HostFrame frame = std::move(queued_.front());
        queued_.pop_front();
        busy_ = true;
        lock.unlock();
        const auto start = std::chrono::steady_clock::now();
        std::exception_ptr failed;
        try {
            for (const std::unique_ptr<FrameSink>& sink : sinks_) sink->write(frame);
        } catch (...) {
            failed = std::current_exception();
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        lock.lock();
        busy_ = false;
        if (failed) {
            failure_ = failed;
            queued_.clear();
            changed_.notify_all();
            return;
        }
        encodeMs_.push_back(ms);
        ++written_;
        free_.push_back(std::move(frame));
        changed_.notify_all();
    }
}

nlohmann::json FrameWriter::stats() const {
    nlohmann::json json = nlohmann::json::array();
    for (const std::unique_ptr<FrameSink>& sink : sinks_) json.push_back(sink->stats());
    return {{"outputs", json},
            {"frames_written", written_},
            {"host_frames", hostFrames_},
            {"render_waits_for_writer", waits_},
            {"encode_ms", {{"median", percentile(encodeMs_, 0.5)}, {"p95", percentile(encodeMs_, 0.95)}}}};
}

}  // namespace phantom::apps
