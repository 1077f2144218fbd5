#include "apps/phantom-hmd/stereo_input.h"

#include "engine/track/demo_camera.h"

namespace phantom::apps {

void addStereoInputOptions(CLI::App& app, StereoInputOptions& options, CLI::Option* stereo, CLI::Option* scene) {
    app.add_option("--input-right", options.right, "with --stereo: the right eye's source (as --input takes); --input is the left's")
        ->needs(stereo)
        ->needs(scene);
    app.add_option("--input-layout", options.layout,
                   "with --stereo: separate (--input and --input-right, or the demo camera) or side-by-side (--input holds both "
                   "eyes, left half | right half)")
        ->check(CLI::IsMember({"separate", "side-by-side"}))
        ->needs(stereo)
        ->needs(scene);
    app.add_option("--stereo-calibration", options.calibration,
                   "with --stereo: both cameras and their extrinsics, OpenCV's stereo format (M1 D1 M2 D2 R T, YAML/XML; "
                   "phantom-trace calibrate --stereo writes it)")
        ->needs(stereo)
        ->needs(scene);
}

StereoInputPlan resolveStereoInput(const StereoInputOptions& options, const std::string& left) {
    StereoInputPlan plan;
    plan.input = {left, options.right, options.layout == "side-by-side" ? track::StereoLayout::SideBySide : track::StereoLayout::TwoSources};
    if (plan.input.layout == track::StereoLayout::SideBySide && !options.right.empty()) {
        throw CLI::ValidationError("--input-right", "a side-by-side input holds both eyes; --input-right cannot go with it");
    }
    const bool demo = left == "demo" || left.rfind("demo:", 0) == 0;
    if (!options.calibration.empty()) {
        plan.calibration = track::readStereoCalibration(options.calibration);
        plan.calibrationName = "'" + options.calibration + "'";
        return plan;
    }
    if (!demo || !options.right.empty() || plan.input.layout == track::StereoLayout::SideBySide) {
        throw CLI::ValidationError("--stereo-calibration", "stereo input '" + left + "' needs --stereo-calibration FILE (only the demo camera has its own)");
    }
    const cv::Size size = track::openCapture(left)->frameSize();
    plan.calibration = track::demoStereoCalibration(size);
    plan.calibrationName = "of the demo camera";
    return plan;
}

std::unique_ptr<track::CaptureSource> openStereoInput(const StereoInputPlan& plan) {
    return track::openStereoCapture(plan.input, plan.calibration, plan.calibrationName);
}

}  // namespace phantom::apps
