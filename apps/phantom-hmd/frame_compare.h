// phantom-hmd --compare TRUTH_DIR: every output frame against the ground truth phantom-trace truth
// wrote for the camera image it shows (TRUTH_DIR/%04d.exr by the image's sequence, the regions in
// TRUTH_DIR/../masks/%04d.png), in linear light (engine/reference/frame_error.h). The frames' errors
// are pooled: the mean absolute error and SSIM over every compared pixel, PSNR from the pooled
// squared error. For --stats: `error` {frame, virtual, changed_real, untouched_real}, each
// {psnr_db (null when identical), ssim, mae, pixels}, and `frames_compared`.
#pragma once

#include "engine/reference/frame_error.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>

namespace phantom::apps {

class FrameComparison {
public:
    explicit FrameComparison(std::filesystem::path truthDirectory);

    // The camera image `sequence` is drawn into `slot`.
    void submitted(uint32_t slot, uint64_t sequence) { pending_[slot] = sequence; }
    // The slot's frame completed: its readback (sRGB RGBA8) is compared with its truth. Throws
    // std::runtime_error naming the truth file that is missing or of another size.
    void completed(uint32_t slot, const uint8_t* rgba, uint32_t width, uint32_t height);

    nlohmann::json json() const;

private:
    struct Pooled {
        size_t pixels = 0;
        double squared = 0, absolute = 0, ssim = 0;
        void add(const reference::RegionError& e);
        nlohmann::json json() const;
    };
    std::filesystem::path truth_, masks_;
    std::map<uint32_t, uint64_t> pending_;
    Pooled frame_, virtual_, changed_, untouched_;
    uint64_t compared_ = 0;
};

}  // namespace phantom::apps
