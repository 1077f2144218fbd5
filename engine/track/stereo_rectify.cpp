#include "engine/track/stereo_rectify.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace phantom::track {

double StereoRectification::focalBaseline() const {
    // P2 = [f 0 cx' Tx f; ...]: its (0, 3) entry is -f B for a right camera to the left's right.
    return std::abs(rightProjection(0, 3));
}

StereoRectification computeStereoRectification(const StereoCalibration& calibration, double alpha) {
    validateStereoCalibration(calibration, "the stereo calibration");
    const cv::Vec3d& t = calibration.translation;
    if (std::abs(t[0]) < std::abs(t[1])) {
        throw CalibrationError("the stereo calibration's baseline is vertical (T = " + std::to_string(t[0]) + ", " + std::to_string(t[1]) +
                               ", " + std::to_string(t[2]) + "): disparity is matched along rows of a side-by-side pair");
    }
    StereoRectification r;
    r.size = cv::Size(calibration.left.width, calibration.left.height);
    const cv::Mat m1(calibration.left.cameraMatrix), m2(calibration.right.cameraMatrix);
    const cv::Mat d1(calibration.left.distortion, true), d2(calibration.right.distortion, true);
    cv::Mat r1, r2, p1, p2, q;
    cv::stereoRectify(m1, d1, m2, d2, r.size, cv::Mat(calibration.rotation), cv::Mat(calibration.translation), r1, r2, p1, p2, q,
                      cv::CALIB_ZERO_DISPARITY, alpha, r.size, &r.leftValid, &r.rightValid);
    r.leftRotation = r1;
    r.rightRotation = r2;
    r.leftProjection = p1;
    r.rightProjection = p2;
    r.disparityToDepth = q;
    cv::initUndistortRectifyMap(m1, d1, r1, p1, r.size, CV_32FC1, r.leftMapX, r.leftMapY);
    cv::initUndistortRectifyMap(m2, d2, r2, p2, r.size, CV_32FC1, r.rightMapX, r.rightMapY);
    return r;
}

void rectifyPair(const StereoRectification& rectification, const cv::Mat& left, const cv::Mat& right, cv::Mat& leftOut, cv::Mat& rightOut) {
    for (const auto& [image, side] : {std::pair{&left, "left"}, std::pair{&right, "right"}}) {
        if (image->size() != rectification.size) {
            throw CalibrationError(std::string("the ") + side + " image is " + std::to_string(image->cols) + "x" + std::to_string(image->rows) +
                                   ", the stereo calibration's size is " + std::to_string(rectification.size.width) + "x" +
                                   std::to_string(rectification.size.height));
        }
    }
    cv::remap(left, leftOut, rectification.leftMapX, rectification.leftMapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::remap(right, rightOut, rectification.rightMapX, rectification.rightMapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

namespace {

std::vector<cv::Point2d> rectifyPoints(const Calibration& camera, const cv::Matx33d& rotation, const cv::Matx34d& projection,
                                       const std::vector<cv::Point2f>& points) {
    std::vector<cv::Point2d> in(points.begin(), points.end()), out;
    if (in.empty()) return out;
    cv::undistortPoints(in, out, cv::Mat(camera.cameraMatrix), cv::Mat(camera.distortion, true), cv::Mat(rotation), cv::Mat(projection));
    return out;
}

}  // namespace

std::vector<cv::Point2d> rectifyLeftPoints(const StereoCalibration& calibration, const StereoRectification& rectification,
                                           const std::vector<cv::Point2f>& points) {
    return rectifyPoints(calibration.left, rectification.leftRotation, rectification.leftProjection, points);
}

std::vector<cv::Point2d> rectifyRightPoints(const StereoCalibration& calibration, const StereoRectification& rectification,
                                            const std::vector<cv::Point2f>& points) {
    return rectifyPoints(calibration.right, rectification.rightRotation, rectification.rightProjection, points);
}

}  // namespace phantom::track
