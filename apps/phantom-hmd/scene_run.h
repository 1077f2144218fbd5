// phantom-hmd --scene: the runtime loop. A capture thread delivers camera frames (latest wins);
// each frame is tracked (markers, smoothing, hold-then-lost), drawn through the scene's graph at
// its camera pose, or with virtual content hidden when the track is lost.
#pragma once

#include "apps/common/cli.h"

#include <cstdint>
#include <string>

namespace phantom::apps {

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
};

int runScene(const SceneRunOptions& options);

}  // namespace phantom::apps
