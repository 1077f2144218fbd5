// Every frame's pixels out of the run (--video, --frames-out) without the GPU waiting for an
// encoder. The frame slots' readback buffers are the ring the GPU writes into (output_slots.h);
// once a slot's frame completed, the render thread copies it into one of a few host frames and
// goes on, and a writer thread hands the host frames, in frame order, to each sink. The render
// thread waits only when every host frame is still queued (an encoder slower than the frames, on
// average, over the whole queue), and counts those waits.
#pragma once

#include <nlohmann/json.hpp>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace phantom::apps {

// sRGB RGBA8, rows top to bottom; with several views they stand side by side (view 0 left).
struct HostFrame {
    uint64_t number = 0;  // frames before it in the run
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

class FrameSink {
public:
    virtual ~FrameSink() = default;
    virtual void write(const HostFrame& frame) = 0;
    // Completes the output under its final name. A sink destroyed unfinished leaves nothing
    // under the final name.
    virtual void finish() = 0;
    virtual nlohmann::json stats() const = 0;
};

class FrameWriter {
public:
    // `views` images of width x height each, as the readback holds them: view after view.
    FrameWriter(std::vector<std::unique_ptr<FrameSink>> sinks, uint32_t width, uint32_t height, uint32_t views,
                size_t hostFrames);
    ~FrameWriter();
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // Copies a completed frame's readback into a host frame and queues it. Rethrows an error of
    // the writer thread (a full disk, an encoder failure), which then writes nothing more.
    void push(const uint8_t* readback, uint64_t number);
    // Waits for every queued frame, then finishes the sinks; rethrows a writer error.
    void finish();
    // Per sink its own figures, and the writer's: frames written, the render thread's waits for
    // a free host frame, and the encode time per frame.
    nlohmann::json stats() const;

private:
    void run();
    void rethrowFailure();

    std::vector<std::unique_ptr<FrameSink>> sinks_;
    uint32_t viewWidth_, height_, views_;
    size_t hostFrames_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<HostFrame> free_;
    std::deque<HostFrame> queued_;
    bool busy_ = false;  // the writer thread holds a frame
    bool closing_ = false;
    std::exception_ptr failure_;
    uint64_t written_ = 0, waits_ = 0;
    std::vector<double> encodeMs_;
    std::thread thread_;
};

}  // namespace phantom::apps
