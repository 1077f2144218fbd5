// The synthetic camera of the runtime demo: a tag36h11 marker (id 0, drawn from libapriltag's own
// family bits) lying on a light table, seen from a camera that slowly orbits it. Deterministic: frame
// n is a function of n alone. Its calibration and the true camera-from-world pose of every frame
// are known, so tracking can be checked against the truth. The world is the marker's frame
// (tag_pose.h): the table is the plane z = 0 and the camera stays above it.
#pragma once

#include "engine/track/calibration.h"
#include "engine/track/capture.h"
#include "engine/track/stereo_calibration.h"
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

// The demo world (the light table and the marker, which never move) seen by any camera without
// lens distortion, with sensor noise drawn from `noiseSeed`. renderDemoFrame(n, size) is this with
// demoTruePose(n), demoCalibration(size) and the seed n + 1.
cv::Mat renderDemoView(const Pose& cameraFromWorld, const Calibration& calibration, uint64_t noiseSeed);

// The demo camera as a stereo pair: the left eye is the mono demo camera, the right one the same
// camera 64 mm to its right (an adult's mean interpupillary distance), parallel to it.
constexpr double kDemoBaseline = 0.064;
StereoCalibration demoStereoCalibration(cv::Size size);

struct StereoImages {
    cv::Mat left, right;  // 8-bit BGR
};
// Frame `sequence` of the stereo demo camera: the left eye at demoTruePose(sequence) with
// calibration.left (the mono frame when that is demoCalibration), the right eye at
// rightCameraFromWorld of it with calibration.right, with its own sensor noise.
StereoImages renderDemoStereoFrame(uint64_t sequence, const StereoCalibration& calibration);

// A source whose frames carry both eyes (CapturedFrame::right). Throws CaptureError for an image
// below 64x64 or a calibration with lens distortion (the demo renders none).
std::unique_ptr<CaptureSource> openStereoDemoCamera(const StereoCalibration& calibration);

}  // namespace phantom::track
