#include "engine/track/synthetic_tag.h"

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace phantom::track {

cv::Mat tag36h11Pattern(int id) {
    apriltag_family_t* family = tag36h11_create();
    if (id < 0 || static_cast<uint32_t>(id) >= family->ncodes) {
        const uint32_t codes = family->ncodes;
        tag36h11_destroy(family);
        throw std::invalid_argument("tag36h11 has ids 0.." + std::to_string(codes - 1) + ", not " + std::to_string(id));
    }
    // White margin, black border square, then the code's bits (most significant first) at the
    // family's bit positions, which count from the border square's corner; a set bit is white.
    const int total = family->total_width;
    const int borderStart = (total - family->width_at_border) / 2;
    cv::Mat pattern(total, total, CV_8UC1, cv::Scalar(255));
    pattern(cv::Rect(borderStart, borderStart, family->width_at_border, family->width_at_border)).setTo(0);
    const uint64_t code = family->codes[id];
    for (uint32_t bit = 0; bit < family->nbits; ++bit) {
        if ((code >> (family->nbits - 1 - bit)) & 1u) {
            pattern.at<uint8_t>(borderStart + static_cast<int>(family->bit_y[bit]), borderStart + static_cast<int>(family->bit_x[bit])) = 255;
        }
    }
    tag36h11_destroy(family);
    return pattern;
}

void drawTag(cv::Mat& image, const cv::Mat& pattern, double tagSize, const Pose& cameraFromTag, const Calibration& calibration) {
    if (pattern.empty() || pattern.type() != CV_8UC1 || pattern.rows != pattern.cols || pattern.rows < 3) {
        throw std::invalid_argument("drawTag needs a square 8-bit grey pattern with a border ring");
    }
    for (double k : calibration.distortion) {
        if (k != 0) throw std::invalid_argument("drawTag models no lens distortion but the calibration has some");
    }
    // Nearest-neighbour magnification first keeps the bits' edges sharp under the bilinear warp.
    constexpr int kTexelPixels = 40;
    cv::Mat texture;
    cv::resize(pattern, texture, cv::Size(pattern.cols * kTexelPixels, pattern.rows * kTexelPixels), 0, 0, cv::INTER_NEAREST);
    if (image.channels() == 3) cv::cvtColor(texture, texture, cv::COLOR_GRAY2BGR);
    // The black square spans all texels but the outer ring; with texel centres at integers (the
    // warp's convention) its outer edges lie half a pixel outside the first and last of them.
    const double squarePixels = (pattern.cols - 2) * kTexelPixels;
    const double centre = (texture.cols - 1) / 2.0;
    const double scale = tagSize / squarePixels;
    const cv::Matx33d textureToTag(scale, 0, -centre * scale, 0, -scale, centre * scale, 0, 0, 1);
    const cv::Matx33d& r = cameraFromTag.rotation;
    const cv::Vec3d& t = cameraFromTag.translation;
    const cv::Matx33d plane(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
    const cv::Matx33d homography = calibration.cameraMatrix * plane * textureToTag;
    cv::warpPerspective(texture, image, cv::Mat(homography), image.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
}

std::array<cv::Point2d, 4> projectTagCorners(double tagSize, const Pose& cameraFromTag, const Calibration& calibration) {
    const std::array<cv::Point3d, 4> corners = tagCorners(tagSize);
    cv::Mat rvec;
    cv::Rodrigues(cv::Mat(cameraFromTag.rotation), rvec);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(std::vector<cv::Point3d>(corners.begin(), corners.end()), rvec, cv::Mat(cameraFromTag.translation),
                      cv::Mat(calibration.cameraMatrix), cv::Mat(calibration.distortion, true), projected);
    return {projected[0], projected[1], projected[2], projected[3]};
}

}  // namespace phantom::track
