// --frames-out DIR: every frame as its own file, DIR/frame_000000.png and on. PNG keeps the
// output's sRGB 8-bit values; EXR (--frames-format exr) stores them decoded to linear light as
// half floats (RGBA, OpenEXR), for compositing tools that expect linear input. Each file is
// written under a temporary name and renamed when whole.
#pragma once

#include "apps/phantom-hmd/frame_writer.h"

#include <filesystem>
#include <string>

namespace phantom::apps {

enum class FrameFileFormat { Png, Exr };

// "png" or "exr" (checked by the command line).
FrameFileFormat parseFrameFileFormat(const std::string& name);

// The name of frame `number` in `directory`.
std::filesystem::path frameFilePath(const std::filesystem::path& directory, uint64_t number, FrameFileFormat format);

// The linear value of an sRGB-encoded 8-bit level (IEC 61966-2-1's decoding curve).
float linearFromSrgb(uint8_t level);

class FrameSequenceOutput final : public FrameSink {
public:
    // Creates `directory` now, so that an unwritable one fails before the first frame.
    FrameSequenceOutput(const std::filesystem::path& directory, FrameFileFormat format);

    void write(const HostFrame& frame) override;
    void finish() override {}
    // {"frames_out": DIR, "format": "png" | "exr", "frames"}
    nlohmann::json stats() const override;

private:
    std::filesystem::path directory_;
    FrameFileFormat format_;
    uint64_t frames_ = 0;
};

}  // namespace phantom::apps
