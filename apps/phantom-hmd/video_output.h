// --video FILE.mp4: every frame into one video through OpenCV's VideoWriter (its FFmpeg backend),
// H.264 ('avc1') where the FFmpeg build has an encoder for it, else MPEG-4 part 2 ('mp4v'). The
// file is written under a temporary name beside FILE and renamed when the run finishes it, so a
// run killed outright leaves nothing under FILE.
#pragma once

#include "apps/phantom-hmd/frame_writer.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <string>

namespace phantom::apps {

class VideoOutput final : public FrameSink {
public:
    // Opens the temporary now, so that an unwritable FILE or a missing encoder fails before the
    // first frame. `width` x `height` is the frame as the host frames hold it.
    VideoOutput(const std::filesystem::path& path, uint32_t width, uint32_t height, double fps);
    ~VideoOutput() override;

    void write(const HostFrame& frame) override;
    void finish() override;
    // {"video": FILE, "codec": "h264" | "mpeg4", "fourcc", "frames", "fps"}
    nlohmann::json stats() const override;

private:
    std::filesystem::path path_, temporary_;
    double fps_;
    std::string codec_, fourcc_;
    cv::VideoWriter writer_;
    cv::Mat bgr_;
    uint64_t frames_ = 0;
    bool finished_ = false;
};

}  // namespace phantom::apps
