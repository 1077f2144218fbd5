// What a run writes of every frame (--video, --frames-out), fed slot by slot from the frame loop:
// a slot's readback holds the frame it last rendered until the slot is begun again, so that is
// when the frame is taken (frames complete in slot order: the executor cycles the slots).
#pragma once

#include "apps/phantom-hmd/frame_writer.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phantom::apps {

struct FrameOutputOptions {
    std::string video;         // FILE.mp4, or empty
    std::string framesOut;     // a directory, or empty
    std::string framesFormat = "png";  // png | exr
};

class FrameOutput {
public:
    // Opens the outputs (an error names the option and the file); nothing when neither is asked.
    FrameOutput(const FrameOutputOptions& options, uint32_t width, uint32_t height, uint32_t views, double fps,
                uint32_t framesInFlight);

    // Right after Executor::beginFrame() returned `slot`: the frame the slot rendered before is
    // complete and `readback` holds it.
    void slotBegun(uint32_t slot, const uint8_t* readback);
    // After the slot's frame was submitted.
    void slotSubmitted(uint32_t slot);
    // After every frame completed: takes the frames still in the slots, in order (none when
    // `completed` is false: a lost device left them undefined), waits for the writer and puts the
    // files under their final names.
    void finish(const std::function<const uint8_t*(uint32_t slot)>& readback, bool completed);
    // For --stats: null when nothing is written.
    nlohmann::json stats() const;

private:
    std::unique_ptr<FrameWriter> writer_;
    std::vector<std::optional<uint64_t>> slotFrame_;  // the frame each slot holds, not yet taken
    uint64_t submitted_ = 0;
};

}  // namespace phantom::apps
