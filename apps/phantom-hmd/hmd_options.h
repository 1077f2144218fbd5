// phantom-hmd's command line: its options and their CLI11 set-up, apart from running them, so
// that the fuzz build (tests/fuzz) parses argv exactly as the program does without a device.
#pragma once

#include "apps/common/cli_options.h"
#include "apps/phantom-hmd/frame_output.h"
#include "apps/phantom-hmd/stereo_input.h"
#include "engine/track/tag_detector.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace phantom::apps {

// A soak runs 10,000 frames; a count past this is a typo, not a run.
constexpr uint32_t kMaxFrames = 100'000'000;

struct HmdOptions {
    DeviceOptions device;
    uint32_t frames = 30;
    uint32_t framesInFlight = 2;
    std::string size = "640x480";
    std::string out = "phantom-out";
    std::string stats;
    std::string dumpGraph;
    FrameOutputOptions frameOutput;
    bool quiet = false;  // no progress line
    bool stereo = false;
    StereoInputOptions stereoInput;
    bool listDevices = false;
    std::string scene;
    std::string input;
    double paceFps = 0;
    std::string calib;
    std::string quality;
    std::string tracking;
    int trackingNice = 10;
    std::string onInputLoss = "end";
    double inputWait = 10;
    track::DetectorSettings detector;
    std::string compare;
};

struct SizeText {
    uint32_t width = 0, height = 0;
};

// WIDTHxHEIGHT, each 1 to 99999; nothing when `text` is not that.
std::optional<SizeText> parseSizeText(const std::string& text);

// Every option of phantom-hmd, bound to `options`.
void addHmdOptions(CLI::App& app, HmdOptions& options);

}  // namespace phantom::apps
