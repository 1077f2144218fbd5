// phantom-hmd --scene: the runtime loop. A capture thread delivers camera frames (latest wins); a
// tracking thread tracks the newest of the frames drawn (markers, smoothing, hold-then-lost); each
// frame is drawn through the scene's graph at the newest tracked pose, predicted to the capture
// time of the camera image it shows, or with virtual content hidden when the track is lost.
#pragma once

#include "apps/common/cli.h"
#include "apps/phantom-hmd/frame_output.h"
#include "apps/phantom-hmd/input_loss.h"
#include "apps/phantom-hmd/stereo_input.h"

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

// How a frame gets its pose. Latest: the newest tracking result there is, never waiting (an HMD's
// way: detection time is not frame time). EachFrame: the renderer waits for the tracking of the
// camera image it draws, so that a run repeats exactly.
enum class TrackingWait { Latest, EachFrame };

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
    // Unset: EachFrame for a file or the demo camera read frame by frame (such a run is repeatable
    // by design), Latest for a live camera or a file played --pace'd as one.
    std::optional<TrackingWait> trackingWait;
    int trackingNice = 10;  // the tracking thread's nice value above the renderer's with Latest (TrackingThreadOptions)
    InputLossOptions inputLoss{};  // what a camera that goes away mid-run does (input_loss.h)
    FrameOutputOptions frameOutput{};  // --video, --frames-out
    bool quiet = false;                // no progress line
    // --stereo: both eyes through one graph of two views (scene_frame.h); the tracked camera is the
    // stereo calibration's left one, in place of the scene's camera.
    std::optional<StereoInputOptions> stereo{};
    std::string compare{};  // phantom-trace truth's DIR/truth: every frame's error against it (frame_compare.h)
};

int runScene(const SceneRunOptions& options);

}  // namespace phantom::apps
