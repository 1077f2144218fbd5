#include "apps/phantom-hmd/video_output.h"

#include "engine/io/atomic_file.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace phantom::apps {

namespace {

struct Codec {
    const char* name;
    const char* fourcc;
};

// In order of preference; the first the backend opens is used.
constexpr Codec kCodecs[] = {{"h264", "avc1"}, {"mpeg4", "mp4v"}};

}  // namespace

VideoOutput::VideoOutput(const std::filesystem::path& path, uint32_t width, uint32_t height, double fps)
    : path_(path), temporary_(io::temporaryPathFor(path)), fps_(fps) {
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    // Odd sizes cannot be 4:2:0 chroma subsampled, which both codecs require.
    if (width % 2 != 0 || height % 2 != 0) {
        throw std::runtime_error("--video '" + path.string() + "': a " + std::to_string(width) + "x" + std::to_string(height) +
                                 " frame cannot be encoded: H.264 and MPEG-4 need an even width and height");
    }
    const cv::Size size(static_cast<int>(width), static_cast<int>(height));
    for (const Codec& codec : kCodecs) {
        const int fourcc = cv::VideoWriter::fourcc(codec.fourcc[0], codec.fourcc[1], codec.fourcc[2], codec.fourcc[3]);
        if (writer_.open(temporary_.string(), cv::CAP_FFMPEG, fourcc, fps, size)) {
            codec_ = codec.name;
            fourcc_ = codec.fourcc;
            break;
        }
    }
    if (!writer_.isOpened()) {
        std::error_code ignored;
        std::filesystem::remove(temporary_, ignored);
        throw std::runtime_error("--video '" + path.string() + "': OpenCV's FFmpeg backend opens neither an H.264 nor an "
                                 "MPEG-4 writer for '" + temporary_.string() + "' (no encoder, or the directory is not writable)");
    }
}

VideoOutput::~VideoOutput() {
    if (finished_) return;
    writer_.release();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
}

void VideoOutput::write(const HostFrame& frame) {
    const cv::Mat rgba(static_cast<int>(frame.height), static_cast<int>(frame.width), CV_8UC4,
                       const_cast<uint8_t*>(frame.rgba.data()));
    cv::cvtColor(rgba, bgr_, cv::COLOR_RGBA2BGR);
    writer_.write(bgr_);
    ++frames_;
}

void VideoOutput::finish() {
    // Release writes the container's index (the MP4 'moov' box): without it the file does not play.
    writer_.release();
    // VideoWriter reports no write error (a full disk, a file system gone), so the file is read
    // back: it is whole when its index holds every frame written.
    double indexed = 0;
    {
        cv::VideoCapture check(temporary_.string(), cv::CAP_FFMPEG);
        if (check.isOpened()) indexed = check.get(cv::CAP_PROP_FRAME_COUNT);
    }
    if (frames_ == 0 || indexed != static_cast<double>(frames_)) {
        std::error_code error;
        const std::filesystem::path directory = temporary_.has_parent_path() ? temporary_.parent_path() : ".";
        const std::filesystem::space_info space = std::filesystem::space(directory, error);
        std::filesystem::remove(temporary_, error);
        throw std::runtime_error("cannot write '" + path_.string() + "': its video holds " +
                                 std::to_string(static_cast<uint64_t>(indexed)) + " of the " + std::to_string(frames_) +
                                 " frames encoded (" + std::to_string(space.available) + " bytes left on its disk)");
    }
    io::commitTemporary(temporary_, path_);
    finished_ = true;
}

nlohmann::json VideoOutput::stats() const {
    return {{"video", path_.string()}, {"codec", codec_}, {"fourcc", fourcc_}, {"frames", frames_}, {"fps", fps_}};
}

}  // namespace phantom::apps
