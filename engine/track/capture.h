// Frame sources for the runtime: a still image, an image sequence, a video file, a V4L2 camera and
// the synthetic `demo` camera (demo_camera.h). Every source gives 8-bit BGR frames of one size.
//
// Specs accepted by openCapture():
//   photo.png               the same still frame on every read (a camera looking at a still scene)
//   frames/img_%04d.png     an image sequence; the first index is 0 or 1, whichever exists; it ends
//                           after the last file; a file missing before it is a missing frame
//   clip.avi                a video file (OpenCV VideoCapture); its end is the end of the stream, and
//                           frames its header counts past the last readable one are missing (a
//                           file cut short)
//   cam:N                   V4L2 camera N; while it delivers nothing (unplugged, stalled) each read
//                           is a missing frame a frame period later, and it is reopened when back
//
// A missing frame is the camera going away: a black image, with `missing` saying why, so that the
// run goes on (tracking holds, then is lost) and decides whether to wait or end.
//   demo, demo:WxH          the synthetic orbiting camera (640x480 unless a size is given)
#pragma once

#include <opencv2/core.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace phantom::track {

class CaptureError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CapturedFrame {
    cv::Mat image;  // CV_8UC3, BGR; the left eye's of a stereo source
    uint64_t sequence = 0;  // 0, 1, 2, ... in the order the source delivered them
    std::chrono::steady_clock::time_point captureTime;  // when read() got the frame from the source
    std::string missing;  // non-empty: the source had no frame here (why); image is black
    cv::Mat right;  // a stereo source's right eye (stereo_capture.h), the size of `image`; empty for a mono source
};

class CaptureSource {
public:
    virtual ~CaptureSource();
    // nullopt: end of stream. Throws CaptureError when a frame cannot be read.
    virtual std::optional<CapturedFrame> read() = 0;
    virtual std::string describe() const = 0;
    // A live source produces frames whether or not they are read (a camera); a non-live one (a
    // file) produces the next frame only when asked.
    virtual bool live() const = 0;
    virtual cv::Size frameSize() const = 0;
};

// Throws CaptureError naming the spec and the problem: a missing or unreadable image, a pattern
// matching no file, a video that cannot be opened or has no frame, no camera N.
std::unique_ptr<CaptureSource> openCapture(const std::string& spec);

}  // namespace phantom::track
