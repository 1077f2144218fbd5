// Disparity on Middlebury's Aloe (a real rectified pair with ground truth): our matcher's bad
// pixels within 1.2x of OpenCV's StereoSGBM at the settings of OpenCV's stereo_match sample, at no
// less than 80% of its density; invalid pixels are 0, never guessed; bad settings and pairs refused.
#include "engine/track/disparity.h"
#include "tests/track/aloe_pair.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <algorithm>

namespace phantom::track {
namespace {

const std::filesystem::path kAloe = PHANTOM_TEST_DATA "/stereo/aloe";

// OpenCV's samples/cpp/stereo_match.cpp defaults: block 3, P1 = 8 cn 3^2, P2 = 32 cn 3^2,
// preFilterCap 63, uniquenessRatio 10, speckleWindowSize 100, speckleRange 32 (2 px),
// disp12MaxDiff 1; the best of its three modes (SGBM, HH, SGBM_3WAY) on this pair.
testing::DisparityError bestOpenCvSample(const testing::AloePair& aloe) {
    testing::DisparityError best{1.0, 0.0};
    for (int mode : {cv::StereoSGBM::MODE_SGBM, cv::StereoSGBM::MODE_HH, cv::StereoSGBM::MODE_SGBM_3WAY}) {
        DisparitySettings sample;
        sample.blockSize = 3;
        sample.mode = mode;
        sample.textureThreshold = 0;
        const testing::DisparityError e = testing::measureDisparity(computeOpenCvSgbm(aloe.left, aloe.right, sample), aloe.truth);
        if (e.badFraction < best.badFraction) best = e;
    }
    return best;
}

TEST(Disparity, AloeBadPixelsWithinOnePointTwoOfOpenCvsSample) {
    const testing::AloePair aloe = testing::loadAloe640x480(kAloe);
    const testing::DisparityError reference = bestOpenCvSample(aloe);
    const cv::Mat disparity = computeDisparity(aloe.left, aloe.right, DisparitySettings{});
    const testing::DisparityError ours = testing::measureDisparity(disparity, aloe.truth);
    std::printf("Aloe 640x480: ours %.2f%% bad, %.1f%% dense; OpenCV sample %.2f%% bad, %.1f%% dense\n", 100 * ours.badFraction,
                100 * ours.density, 100 * reference.badFraction, 100 * reference.density);
    EXPECT_LE(ours.badFraction, 1.2 * reference.badFraction);
    EXPECT_GE(ours.density, 0.8 * reference.density);
    // The bad-pixel bound means something: a disparity shifted by 2 px fails it.
    cv::Mat shifted = disparity.clone();
    cv::add(disparity, 2.0, shifted, disparity > 0);
    EXPECT_GT(testing::measureDisparity(shifted, aloe.truth).badFraction, 0.5);
}

TEST(Disparity, TexturelessPixelsAreInvalidNotGuessed) {
    const testing::AloePair aloe = testing::loadAloe640x480(kAloe);
    cv::Mat left = aloe.left.clone(), right = aloe.right.clone();
    const cv::Rect wall(200, 150, 160, 120);
    left(wall).setTo(cv::Scalar(128, 128, 128));
    right(wall - cv::Point(60, 0)).setTo(cv::Scalar(128, 128, 128));
    const cv::Mat disparity = computeDisparity(left, right, DisparitySettings{});
    const cv::Rect inside(wall.x + 8, wall.y + 8, wall.width - 16, wall.height - 16);
    EXPECT_EQ(cv::countNonZero(disparity(inside)), 0);
    EXPECT_GT(cv::countNonZero(disparity), disparity.total() / 2);
    double smallest = 0;
    cv::minMaxLoc(disparity, &smallest);
    EXPECT_GE(smallest, 0.0);  // invalid is 0, not OpenCV's negative code
}

TEST(Disparity, RefusesBadSettingsAndPairs) {
    const cv::Mat image(480, 640, CV_8UC1, cv::Scalar(0));
    DisparitySettings settings;
    for (int n : {0, -16, 24, 100}) {
        settings.maxDisparity = n;
        EXPECT_THROW(computeDisparity(image, image, settings), DisparityError) << n;
    }
    settings = {};
    settings.blockSize = 4;
    EXPECT_THROW(computeDisparity(image, image, settings), DisparityError);
    EXPECT_THROW(computeDisparity(image, cv::Mat(240, 640, CV_8UC1), DisparitySettings{}), DisparityError);
    EXPECT_THROW(computeDisparity(image, cv::Mat(480, 640, CV_8UC3), DisparitySettings{}), DisparityError);
    EXPECT_THROW(computeDisparity(cv::Mat(480, 100, CV_8UC1), cv::Mat(480, 100, CV_8UC1), DisparitySettings{}), DisparityError);
}

}  // namespace
}  // namespace phantom::track
