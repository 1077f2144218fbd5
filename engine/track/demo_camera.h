// The synthetic camera of the runtime demo: a tag36h11 marker (id 0, drawn from libapriltag's own
// family bits) lying on a light table, seen from a camera that slowly orbits it. Deterministic: frame
// n is a function of n alone. Its calibration and the true camera-from-world pose of every frame
// are known, so tracking can be checked against the truth. The world is the marker's frame
// (tag_pose.h): the table is the plane z = 0 and the camera stays above it.
#pragma once

#include "engine/track/calibration.h"
#include "engine/track/capture.h"
#include "engine/track/tag_pose.h"

#include <cstdint>
#include <memory>

namespace phantom::track {

constexpr double kDemoTagSize = 0.16;  // metres, edge of the black square
constexpr int kDemoTagId = 0;
constexpr double kDemoFps = 30.0;  // the rate the orbit is designed for: frame n shows time n / kDemoFps

// No lens distortion; focal length 0.9 times the width, principal point at the image centre.
Calibration demoCalibration(cv::Size size);

// Camera-from-world of frame `sequence` (the same at every image size).
Pose demoTruePose(uint64_t sequence);

// Frame `sequence` of the demo camera at `size` (8-bit BGR), what its source's read() gives.
cv::Mat renderDemoFrame(uint64_t sequence, cv::Size size);

// Throws CaptureError for a size below 64x64.
std::unique_ptr<CaptureSource> openDemoCamera(cv::Size size);

}  // namespace phantom::track
