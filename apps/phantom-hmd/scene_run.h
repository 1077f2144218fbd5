// phantom-hmd --scene: the runtime loop. A capture thread delivers camera frames (latest wins);
// each frame is tracked (markers, smoothing, hold-then-lost), drawn through the scene's graph at
// its camera pose, or with virtual content hidden when the track is lost.
#pragma once

#include "apps/common/cli.h"

#include <cstdint>
#include <optional>
#include <string>

namespace phantom::apps {

// Command-line values that take precedence over the scene file's (docs/scene-format.md).
struct SceneOverrides {
    std::string calib;  // an OpenCV calibration file instead of the scene's camera
    std::optional<std::string> quality;  // fast | balanced | reference
    std::optional<std::string> size;     // WIDTHxHEIGHT of the demo input
    std::optional<std::string> family;
    std::optional<float> decimate;
    std::optional<float> sigma;
    std::optional<bool> refineEdges;
    std::optional<double> sharpening;
    std::optional<int> threads;
};

struct SceneRunOptions {
    DeviceOptions device;
    std::string scene;
    std::string input;  // empty: the scene's
    uint32_t frames = 30;
    uint32_t framesInFlight = 2;
    double paceFps = 0;  // > 0: play a file input as a live camera at this rate
    std::string out = "phantom-out";
    std::string stats;
    std::string dumpGraph;
    SceneOverrides overrides;
};

int runScene(const SceneRunOptions& options);

}  // namespace phantom::apps
