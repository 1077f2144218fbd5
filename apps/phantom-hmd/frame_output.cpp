#include "apps/phantom-hmd/frame_output.h"

#include "apps/phantom-hmd/frame_sequence_output.h"
#include "apps/phantom-hmd/video_output.h"

#include <algorithm>

namespace phantom::apps {

namespace {

// Host frames beyond the slots: an encoder that is slow now and then (a keyframe, a disk flush)
// is absorbed here instead of in the render loop.
constexpr uint32_t kSpareHostFrames = 8;

}  // namespace

FrameOutput::FrameOutput(const FrameOutputOptions& options, uint32_t width, uint32_t height, uint32_t views, double fps,
                         uint32_t framesInFlight)
    : slotFrame_(framesInFlight) {
    std::vector<std::unique_ptr<FrameSink>> sinks;
    if (!options.video.empty()) sinks.push_back(std::make_unique<VideoOutput>(options.video, width * views, height, fps));
    if (!options.framesOut.empty()) {
        sinks.push_back(std::make_unique<FrameSequenceOutput>(options.framesOut, parseFrameFileFormat(options.framesFormat)));
    }
    if (sinks.empty()) return;
    writer_ = std::make_unique<FrameWriter>(std::move(sinks), width, height, views, framesInFlight + kSpareHostFrames);
}

void FrameOutput::slotBegun(uint32_t slot, const uint8_t* readback) {
    if (!writer_ || !slotFrame_[slot]) return;
    writer_->push(readback, *slotFrame_[slot]);
    slotFrame_[slot].reset();
}

void FrameOutput::slotSubmitted(uint32_t slot) {
    if (!writer_) return;
    slotFrame_[slot] = submitted_++;
}

void FrameOutput::finish(const std::function<const uint8_t*(uint32_t)>& readback, bool completed) {
    if (!writer_) return;
    while (completed) {
        const auto oldest = std::min_element(slotFrame_.begin(), slotFrame_.end(), [](const auto& a, const auto& b) {
            return a && (!b || *a < *b);
        });
        if (oldest == slotFrame_.end() || !*oldest) break;
        const auto slot = static_cast<uint32_t>(oldest - slotFrame_.begin());
        slotBegun(slot, readback(slot));
    }
    writer_->finish();
}

nlohmann::json FrameOutput::stats() const { return writer_ ? writer_->stats() : nlohmann::json(nullptr); }

}  // namespace phantom::apps
