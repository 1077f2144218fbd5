// Disparity from a rectified stereo pair on the CPU (issue 12, point 1): OpenCV's semi-global block
// matcher (Hirschmüller 2008, cv::StereoSGBM), with every pixel it cannot vouch for marked invalid
// (0), never filled in: the left-right consistency check (disp12MaxDiff), the uniqueness ratio
// (the best cost must beat the second best by this margin), speckle filtering (small islands of
// disparity unlike their surroundings), and a texture threshold of our own (StereoSGBM has none):
// a pixel whose block has too little horizontal gradient to match is invalid. Then depth in the
// rectified left camera, Z = f B / d.
#pragma once

#include <opencv2/core.hpp>

#include <stdexcept>

namespace phantom::track {

class DisparityError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct DisparitySettings {
    int maxDisparity = 128;    // numDisparities: a positive multiple of 16; disparities 0..maxDisparity-1
    int blockSize = 3;         // odd
    int uniquenessRatio = 10;  // percent
    int leftRightMaxDiff = 1;  // pixels; the left-right check
    int speckleWindow = 100;   // pixels; islands up to this size are removed
    int speckleRange = 2;      // pixels (OpenCV's unit is 16ths; converted)
    int preFilterCap = 63;
    // Mean |d/dx| of the 8-bit grey image over the block below which a pixel is textureless.
    double textureThreshold = 1.0;
    // cv::StereoSGBM::MODE_*: 0 SGBM (5 paths), 1 HH (8 paths), 2 SGBM_3WAY, 3 HH4. 3WAY: on Aloe
    // within 10% of HH's bad pixels at a seventh of its time (docs/bench/disparity.md).
    int mode = 2;
};

// Throws DisparityError for settings OpenCV would refuse or misread.
void validateDisparitySettings(const DisparitySettings& settings);

// `left`, `right`: a rectified pair (a left pixel (x, y) matches the right pixel (x - d, y)), the
// same size, 8-bit grey or BGR. Returns CV_32FC1 disparity of the left view in pixels, 0 where
// invalid. Throws DisparityError for images of different sizes or types, empty or too narrow.
cv::Mat computeDisparity(const cv::Mat& left, const cv::Mat& right, const DisparitySettings& settings);

// OpenCV's StereoSGBM alone at these settings (its own invalid pixels, 0 here; no texture mask):
// the matcher computeDisparity builds on, for comparison.
cv::Mat computeOpenCvSgbm(const cv::Mat& left, const cv::Mat& right, const DisparitySettings& settings);

// Depth (CV_32FC1, metres: Z in the rectified left camera) from disparity through Q, the
// rectification's disparity-to-depth matrix: Z = Q(2,3) / (Q(3,2) d + Q(3,3)), which is f B / d
// when both rectified principal points agree. 0 where the disparity is 0 (invalid).
cv::Mat depthFromDisparity(const cv::Mat& disparity, const cv::Matx44d& disparityToDepth);

}  // namespace phantom::track
