// Stereo input: both eyes' camera images of one capture, from two sources (one per eye: images,
// sequences, videos or cameras as openCapture takes them) or from one source whose frames hold
// the two eyes side by side (left half: left eye). The stereo demo camera (demo_camera.h) is the
// third way: `demo` or `demo:WxH` as the left input with no right one.
//
// The source's frames carry the left eye in CapturedFrame::image and the right eye in
// CapturedFrame::right, each the calibration's image size, so a CaptureThread delivers them as
// it delivers mono frames, and tracking reads the left eye as it reads a mono frame.
#pragma once

#include "engine/track/capture.h"
#include "engine/track/demo_camera.h"
#include "engine/track/stereo_calibration.h"

#include <memory>
#include <string>

namespace phantom::track {

enum class StereoLayout {
    TwoSources,  // `left` and `right` are separate sources
    SideBySide,  // `left` is one source, each frame twice the eye's width: left half | right half
};

struct StereoInput {
    std::string left;   // a capture spec (capture.h); for SideBySide the one source
    std::string right;  // TwoSources only; empty with `left` = demo[:WxH]: the stereo demo camera
    StereoLayout layout = StereoLayout::TwoSources;
};

// `calibrationName` names the calibration in errors (its file, or "the demo's"). Throws
// CaptureError naming the input and the problem: a right source given with SideBySide or missing
// with a non-demo TwoSources, a side-by-side frame of odd width, an eye whose frames are not the
// calibration's size; and whatever openCapture throws for either source. Frames read later fail
// the same way (CaptureError) when a source changes size.
//
// Two sources are read one after the other for each frame: for files they are the same index;
// live cameras are not synchronised by this reader (the capture time is the later read's).
std::unique_ptr<CaptureSource> openStereoCapture(const StereoInput& input, const StereoCalibration& calibration,
                                                 const std::string& calibrationName);

// The two eyes of a side-by-side frame (copies, each continuous). Throws CaptureError naming
// `source` for an odd width.
StereoImages splitSideBySide(const cv::Mat& frame, const std::string& source);

}  // namespace phantom::track
