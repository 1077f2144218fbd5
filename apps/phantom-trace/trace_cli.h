// phantom-trace's command line: the detect, calibrate, phantom, truth and disparity subcommands and their options,
// set up apart from running them, so that the fuzz build (tests/fuzz) parses argv exactly as the
// program does.
#pragma once

#include "apps/common/cli_options.h"
#include "engine/track/tag_detector.h"

#include <CLI/CLI.hpp>

#include <cstdint>

#include <string>
#include <vector>

namespace phantom::apps {

// Bounds on the numbers a user gives: far beyond real cameras and tags, far inside what the pose
// solver keeps finite.
constexpr double kMaxPixels = 1e6;
constexpr double kMaxTagSize = 10.0;  // metres
constexpr double kMaxSquare = 10.0;   // metres

struct CameraOptions {
    std::string calib;
    double fx = 0, fy = 0, cx = 0, cy = 0;
};

// phantom-trace truth: the captured video and the ground truth of a synthetic real world.
struct TruthOptions {
    std::string scene, out, size;  // size: WxH, empty for the scene's calibration
    int frames = 1;
    int samples = 64;
    uint64_t seed = 1;
    int threads = 0;  // 0: the hardware's
};

// phantom-trace disparity: the left view's disparity of a rectified pair.
struct DisparityOptions {
    std::string left, right, out, matcher = "sgbm";
    int maxDisparity = 0;
    int blockSize = 3;
};

struct TraceCli {
    std::string image, out, polygon, board = "9x6";
    double tagSize = 0, square = 0.025, subdivide = 0;
    bool interactive = false;
    CameraOptions camera;
    track::DetectorSettings detector;
    std::vector<std::string> images, leftImages, rightImages;
    bool stereo = false;
    CLI::App* detect = nullptr;
    CLI::App* calibrate = nullptr;
    CLI::App* trace = nullptr;
    TruthOptions truthOptions;
    CLI::App* truth = nullptr;
    DisparityOptions disparityOptions;
    CLI::App* disparity = nullptr;
};

void addTraceCli(CLI::App& app, TraceCli& cli);

}  // namespace phantom::apps
