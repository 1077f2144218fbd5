// phantom-hmd's stereo input flags: --input-right, --input-layout and --stereo-calibration, and
// what they resolve to (track::StereoInput and the calibration its eyes must fit).
#pragma once

#include "engine/track/stereo_capture.h"

#include <CLI/CLI.hpp>

#include <string>

namespace phantom::apps {

struct StereoInputOptions {
    std::string right;         // --input-right: the right eye's source
    std::string layout = "separate";  // --input-layout: separate | side-by-side
    std::string calibration;   // --stereo-calibration: OpenCV's stereo format (stereo_calibration.h)

    bool given() const { return !right.empty() || layout != "separate" || !calibration.empty(); }
};

// Adds the three flags to `app`; each needs `stereo` (the --stereo flag) and `scene`.
void addStereoInputOptions(CLI::App& app, StereoInputOptions& options, CLI::Option* stereo, CLI::Option* scene);

struct StereoInputPlan {
    track::StereoInput input;
    track::StereoCalibration calibration;
    std::string calibrationName;  // "'FILE'" or "of the demo camera", for errors
};

// `left`: the left (or side-by-side) source, --input or the scene's input. Reads the calibration
// (CalibrationError naming the file and field); with none given, the demo camera takes
// demoStereoCalibration at its size and any other input is a usage error (CLI::ValidationError).
StereoInputPlan resolveStereoInput(const StereoInputOptions& options, const std::string& left);

// The plan's source (CapturedFrame::right holds the right eye); a CaptureError when an eye does not fit.
std::unique_ptr<track::CaptureSource> openStereoInput(const StereoInputPlan& plan);

}  // namespace phantom::apps
