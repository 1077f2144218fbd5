// Stereo rectification (issue 12, point 1, the first step of depth from the stereo pair): the
// rotations and projections that make the two views' epipolar lines image rows (cv::stereoRectify,
// Bouguet's method), and the remap tables that take each camera's image there
// (cv::initUndistortRectifyMap). A point at depth Z in the rectified left camera is seen at the
// same row in both views, d = f B / Z pixels apart; Q maps (x, y, d, 1) to that point.
#pragma once

#include "engine/track/stereo_calibration.h"

#include <opencv2/core.hpp>

#include <vector>

namespace phantom::track {

struct StereoRectification {
    cv::Size size;                    // both views, before and after
    cv::Matx33d leftRotation, rightRotation;        // R1, R2: rectified-from-camera rotations
    cv::Matx34d leftProjection, rightProjection;    // P1, P2: the rectified cameras
    cv::Matx44d disparityToDepth;     // Q
    cv::Mat leftMapX, leftMapY, rightMapX, rightMapY;  // CV_32FC1 remap tables
    cv::Rect leftValid, rightValid;   // where every rectified pixel comes from inside the image

    double focalLength() const { return leftProjection(0, 0); }
    // f B, pixels times metres: Z = focalBaseline() / d.
    double focalBaseline() const;
};

// `alpha` is stereoRectify's free scaling: 0 keeps only valid pixels, 1 keeps every source pixel.
// Throws CalibrationError for a calibration validateStereoCalibration refuses, or a baseline that
// is not mostly horizontal (the rectified pair would be vertical and the matcher works on rows).
StereoRectification computeStereoRectification(const StereoCalibration& calibration, double alpha = 0);

// Both images through the tables (bilinear). Throws CalibrationError naming the side for an image
// that is not the calibration's size.
void rectifyPair(const StereoRectification& rectification, const cv::Mat& left, const cv::Mat& right, cv::Mat& leftOut, cv::Mat& rightOut);

// Distorted pixel coordinates of the left (or right) camera to the rectified view's.
std::vector<cv::Point2d> rectifyLeftPoints(const StereoCalibration& calibration, const StereoRectification& rectification,
                                           const std::vector<cv::Point2f>& points);
std::vector<cv::Point2d> rectifyRightPoints(const StereoCalibration& calibration, const StereoRectification& rectification,
                                            const std::vector<cv::Point2f>& points);

}  // namespace phantom::track
