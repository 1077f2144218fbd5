#include "engine/track/disparity.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <string>

namespace phantom::track {

void validateDisparitySettings(const DisparitySettings& s) {
    if (s.maxDisparity <= 0 || s.maxDisparity % 16 != 0) {
        throw DisparityError("the maximum disparity " + std::to_string(s.maxDisparity) + " is not a positive multiple of 16");
    }
    if (s.blockSize < 1 || s.blockSize % 2 == 0 || s.blockSize > 31) {
        throw DisparityError("the block size " + std::to_string(s.blockSize) + " is not an odd number from 1 to 31");
    }
    if (s.uniquenessRatio < 0 || s.uniquenessRatio > 100) throw DisparityError("the uniqueness ratio must be 0..100 percent");
    if (s.speckleWindow < 0 || s.speckleRange < 0) throw DisparityError("the speckle window and range must not be negative");
    if (s.textureThreshold < 0) throw DisparityError("the texture threshold must not be negative");
    if (s.mode < cv::StereoSGBM::MODE_SGBM || s.mode > cv::StereoSGBM::MODE_HH4) throw DisparityError("unknown StereoSGBM mode");
}

namespace {

cv::Mat gray(const cv::Mat& image) {
    if (image.channels() == 1) return image;
    cv::Mat g;
    cv::cvtColor(image, g, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    return g;
}

void checkPair(const cv::Mat& left, const cv::Mat& right, const DisparitySettings& s) {
    validateDisparitySettings(s);
    if (left.empty() || right.empty()) throw DisparityError("an image of the pair is empty");
    if (left.size() != right.size()) {
        throw DisparityError("the left image is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) + " and the right " +
                             std::to_string(right.cols) + "x" + std::to_string(right.rows) + ": a rectified pair has one size");
    }
    if (left.type() != right.type() || left.depth() != CV_8U) throw DisparityError("the pair must be 8-bit images of the same type");
    if (left.cols <= s.maxDisparity) {
        throw DisparityError("the images are " + std::to_string(left.cols) + " pixels wide, no wider than the maximum disparity " +
                             std::to_string(s.maxDisparity));
    }
}

}  // namespace

cv::Mat computeOpenCvSgbm(const cv::Mat& left, const cv::Mat& right, const DisparitySettings& s) {
    checkPair(left, right, s);
    const int channels = left.channels();
    const int area = s.blockSize * s.blockSize;
    // P1, P2: the smoothness penalties the stereo_match sample uses, scaled with the block.
    auto sgbm = cv::StereoSGBM::create(0, s.maxDisparity, s.blockSize, 8 * channels * area, 32 * channels * area, s.leftRightMaxDiff,
                                       s.preFilterCap, s.uniquenessRatio, s.speckleWindow, 16 * s.speckleRange, s.mode);
    cv::Mat fixedPoint;
    sgbm->compute(left, right, fixedPoint);
    cv::Mat disparity;
    fixedPoint.convertTo(disparity, CV_32F, 1.0 / 16);
    // Invalid pixels come back as (minDisparity - 1) * 16; disparity 0 (at infinity) is no depth either.
    disparity.setTo(0, disparity <= 0);
    return disparity;
}

cv::Mat computeDisparity(const cv::Mat& left, const cv::Mat& right, const DisparitySettings& s) {
    cv::Mat disparity = computeOpenCvSgbm(left, right, s);
    if (s.textureThreshold > 0) {
        cv::Mat gradient, texture;
        cv::Sobel(gray(left), gradient, CV_32F, 1, 0, 1);
        gradient = cv::abs(gradient);
        cv::boxFilter(gradient, texture, CV_32F, cv::Size(s.blockSize, s.blockSize));
        disparity.setTo(0, texture < s.textureThreshold);
    }
    return disparity;
}

cv::Mat depthFromDisparity(const cv::Mat& disparity, const cv::Matx44d& q) {
    if (disparity.type() != CV_32FC1) throw DisparityError("disparity must be a one-channel float image");
    cv::Mat depth(disparity.size(), CV_32FC1, cv::Scalar(0));
    for (int y = 0; y < disparity.rows; ++y) {
        const float* d = disparity.ptr<float>(y);
        float* z = depth.ptr<float>(y);
        for (int x = 0; x < disparity.cols; ++x) {
            if (d[x] <= 0) continue;
            const double w = q(3, 2) * d[x] + q(3, 3);
            if (w > 0) z[x] = static_cast<float>(q(2, 3) / w);
        }
    }
    return depth;
}

}  // namespace phantom::track
