// AprilTag detection (libapriltag) with its settings exposed: family, decimation (a speed/accuracy
// knob), blur sigma, edge refinement, decode sharpening, threads.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace phantom::track {

struct DetectorSettings {
    std::string family = "tag36h11";
    float decimate = 2.0f;
    float sigma = 0.0f;
    bool refineEdges = true;
    double sharpening = 0.25;
    int threads = 1;
};

struct TagDetection {
    int id = 0;
    // apriltag's order (counter-clockwise in the image, from the printed tag's bottom-left), in
    // OpenCV's pixel coordinates: the centre of pixel (0, 0) is (0, 0). apriltag's own output is
    // half a pixel larger in x and y.
    std::array<cv::Point2d, 4> corners;
    double decisionMargin = 0;
    int hamming = 0;
};

// apriltag thresholds the decimated image in tiles of 4x4 pixels and reads outside its arrays when
// a side has no whole tile, so a smaller image is refused before it gets there: each side must be
// at least 8 pixels and 4 x the decimation (rounded up).
int minimumDetectableSide(const DetectorSettings& settings);
// Throws std::invalid_argument naming `source`, its size and the bound when a side is shorter.
void checkDetectableSize(const DetectorSettings& settings, const std::string& source, int width, int height);

class TagDetector {
public:
    explicit TagDetector(const DetectorSettings& settings);  // throws std::invalid_argument for an unknown family
    ~TagDetector();
    TagDetector(const TagDetector&) = delete;
    TagDetector& operator=(const TagDetector&) = delete;

    // `gray` is 8-bit single channel, each side at least minimumDetectableSide. Detections sorted by
    // id, then by first corner.
    std::vector<TagDetection> detect(const cv::Mat& gray) const;

private:
    DetectorSettings settings_;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace phantom::track
