// Rectification: on OpenCV's left/right chessboard set, calibrated by stereo_chessboard, every
// pair's corresponding corners land on the same rectified row (the epipolar geometry made
// horizontal), and the rectified images carry the corners there too; depth through Q is f B / d.
#include "engine/track/disparity.h"
#include "engine/track/stereo_chessboard.h"
#include "engine/track/stereo_rectify.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phantom::track {
namespace {

namespace fs = std::filesystem;
const fs::path kData = PHANTOM_TEST_DATA;
const std::vector<int> kPairs = {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14};

fs::path image(const char* side, int index) {
    char file[32];
    std::snprintf(file, sizeof file, "%s%02d.jpg", side, index);
    return kData / "calib" / file;
}

std::vector<fs::path> side(const char* name) {
    std::vector<fs::path> paths;
    for (int i : kPairs) paths.push_back(image(name, i));
    return paths;
}

// |y_left - y_right| of each corresponding corner.
std::vector<double> rowGaps(const std::vector<cv::Point2d>& left, const std::vector<cv::Point2d>& right) {
    std::vector<double> gaps;
    for (size_t i = 0; i < left.size(); ++i) gaps.push_back(std::abs(left[i].y - right[i].y));
    return gaps;
}

double quantile(std::vector<double> values, double q) {
    std::sort(values.begin(), values.end());
    return values[static_cast<size_t>(q * static_cast<double>(values.size() - 1))];
}

// A few corners of this set are misdetected by cornerSubPix in one view (pairs 02 and 05 hold
// single corners 2.7 and 3.7 px off their row under our calibration and under OpenCV's joint
// stereoCalibrate alike), so the bound holds for 95% of all corners and for every pair's median.
TEST(StereoRectify, PutsCorrespondingChessboardCornersOnTheSameRow) {
    const StereoChessboardResult calibrated = calibrateStereoFromChessboards(side("left"), side("right"), {9, 6, 0.025});
    const StereoCalibration& c = calibrated.calibration;
    const StereoRectification r = computeStereoRectification(c);
    ASSERT_GE(calibrated.views.left.size(), 10u);
    std::vector<double> rectified, raw;
    for (size_t i = 0; i < calibrated.views.left.size(); ++i) {
        const std::vector<cv::Point2f>& left = calibrated.views.left[i];
        const std::vector<cv::Point2f>& right = calibrated.views.right[i];
        const std::vector<cv::Point2d> rectifiedLeft = rectifyLeftPoints(c, r, left), rectifiedRight = rectifyRightPoints(c, r, right);
        const std::vector<double> gaps = rowGaps(rectifiedLeft, rectifiedRight);
        EXPECT_LT(quantile(gaps, 0.5), 0.5) << "pair " << i;
        EXPECT_GT(rectifiedLeft[0].x, rectifiedRight[0].x);  // the right view sees it further left: positive disparity
        rectified.insert(rectified.end(), gaps.begin(), gaps.end());
        const std::vector<double> rawGaps = rowGaps({left.begin(), left.end()}, {right.begin(), right.end()});
        raw.insert(raw.end(), rawGaps.begin(), rawGaps.end());
    }
    std::printf("rectified row gap: median %.3f px, 95%% %.3f px, max %.3f px; raw median %.3f px\n", quantile(rectified, 0.5),
                quantile(rectified, 0.95), quantile(rectified, 1.0), quantile(raw, 0.5));
    EXPECT_LT(quantile(rectified, 0.95), 0.5);
    EXPECT_GT(quantile(raw, 0.5), 2.0);  // the raw pairs are far from rectified: the bound has something to fix
    EXPECT_NEAR(r.focalBaseline(), r.focalLength() * c.baseline(), 1e-9 * r.focalBaseline());
}

// The images through the remap tables, with the corners found again in the rectified images.
TEST(StereoRectify, RectifiedImagesShowTheCornersOnTheSameRow) {
    const StereoChessboardResult calibrated = calibrateStereoFromChessboards(side("left"), side("right"), {9, 6, 0.025});
    const StereoRectification r = computeStereoRectification(calibrated.calibration);
    std::vector<double> gaps;
    for (int i : {1, 3, 12}) {
        cv::Mat left, right;
        rectifyPair(r, cv::imread(image("left", i).string(), cv::IMREAD_GRAYSCALE), cv::imread(image("right", i).string(), cv::IMREAD_GRAYSCALE),
                    left, right);
        std::vector<cv::Point2f> cornersLeft, cornersRight;
        ASSERT_TRUE(cv::findChessboardCorners(left, {9, 6}, cornersLeft)) << "left " << i;
        ASSERT_TRUE(cv::findChessboardCorners(right, {9, 6}, cornersRight)) << "right " << i;
        const cv::TermCriteria until(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01);
        cv::cornerSubPix(left, cornersLeft, {11, 11}, {-1, -1}, until);
        cv::cornerSubPix(right, cornersRight, {11, 11}, {-1, -1}, until);
        const std::vector<double> pair = rowGaps({cornersLeft.begin(), cornersLeft.end()}, {cornersRight.begin(), cornersRight.end()});
        gaps.insert(gaps.end(), pair.begin(), pair.end());
    }
    EXPECT_LT(quantile(gaps, 0.95), 0.5);
}

TEST(StereoRectify, RefusesImagesOfAnotherSizeAndAVerticalBaseline) {
    const StereoChessboardResult calibrated = calibrateStereoFromChessboards(side("left"), side("right"), {9, 6, 0.025});
    const StereoRectification r = computeStereoRectification(calibrated.calibration);
    cv::Mat out1, out2;
    EXPECT_THROW(rectifyPair(r, cv::Mat(480, 640, CV_8UC1), cv::Mat(240, 320, CV_8UC1), out1, out2), CalibrationError);
    StereoCalibration vertical = calibrated.calibration;
    vertical.translation = {0.001, -0.1, 0};
    EXPECT_THROW(computeStereoRectification(vertical), CalibrationError);
}

// Q from stereoRectify against the pinhole relation Z = f B / d of the rectified pair.
TEST(DepthFromDisparity, AgreesWithFocalLengthTimesBaselineOverDisparity) {
    StereoCalibration c;
    c.left.cameraMatrix = c.right.cameraMatrix = cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1);
    c.left.distortion = c.right.distortion = {0, 0, 0, 0, 0};
    c.left.width = c.right.width = 640;
    c.left.height = c.right.height = 480;
    c.translation = {-0.064, 0, 0};
    const StereoRectification r = computeStereoRectification(c);
    cv::Mat disparity(2, 3, CV_32FC1);
    const float values[] = {0, 4, 16, 32, 64, 100.5f};
    std::copy(std::begin(values), std::end(values), disparity.ptr<float>());
    const cv::Mat depth = depthFromDisparity(disparity, r.disparityToDepth);
    EXPECT_EQ(depth.at<float>(0, 0), 0.0f);
    for (int i = 1; i < 6; ++i) EXPECT_NEAR(depth.ptr<float>()[i], 500 * 0.064 / values[i], 1e-5) << values[i];
}

}  // namespace
}  // namespace phantom::track
