// Stereo calibration from chessboard pairs: the extrinsics recovered exactly from synthetic views,
// and on OpenCV's own left/right set against OpenCV's stereoCalibrate with the same intrinsics on
// the same pairs (an independent solver of the same problem).
#include "engine/track/stereo_chessboard.h"
#include "engine/track/tag_pose.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace phantom::track {
namespace {

namespace fs = std::filesystem;
const fs::path kData = PHANTOM_TEST_DATA;

constexpr double kDegree = std::numbers::pi / 180;

cv::Matx33d rotationAbout(const cv::Vec3d& axisAngle) {
    cv::Matx33d r;
    cv::Rodrigues(axisAngle, r);
    return r;
}

std::vector<cv::Point2f> project(const std::vector<cv::Point3f>& board, const cv::Matx33d& r, const cv::Vec3d& t, const Calibration& camera,
                                 cv::RNG* noise, double sigma) {
    cv::Vec3d rvec;
    cv::Rodrigues(r, rvec);
    std::vector<cv::Point2d> projected;
    const std::vector<cv::Point3d> points(board.begin(), board.end());
    cv::projectPoints(points, rvec, t, cv::Mat(camera.cameraMatrix), cv::Mat(camera.distortion, true), projected);
    std::vector<cv::Point2f> corners;
    for (const cv::Point2d& p : projected) {
        const double dx = noise ? noise->gaussian(sigma) : 0, dy = noise ? noise->gaussian(sigma) : 0;
        corners.emplace_back(static_cast<float>(p.x + dx), static_cast<float>(p.y + dy));
    }
    return corners;
}

// Boards seen by a rig with a known R, T (and distorting lenses), projected with OpenCV's model.
TEST(StereoExtrinsics, RecoversAKnownRigFromSyntheticViews) {
    Calibration left, right;
    left.cameraMatrix = cv::Matx33d(700, 0, 330, 0, 702, 245, 0, 0, 1);
    left.distortion = {-0.2, 0.05, 0.001, -0.0005, 0};
    right.cameraMatrix = cv::Matx33d(690, 0, 315, 0, 689, 236, 0, 0, 1);
    right.distortion = {0.1, -0.1, 0, 0, 0};
    left.width = right.width = 640;
    left.height = right.height = 480;
    const cv::Matx33d rotation = rotationAbout({0.8 * kDegree, -2.0 * kDegree, 0.5 * kDegree});
    const cv::Vec3d translation(-0.1, 0.002, 0.004);

    for (const double sigma : {0.0, 0.2}) {
        cv::RNG rng(7);
        StereoBoardViews views;
        views.board = chessboardPoints({9, 6, 0.025});
        for (int i = 0; i < 8; ++i) {
            const cv::Matx33d boardRotation = rotationAbout({0.4 * std::sin(i), 0.5 * std::cos(1.3 * i), 0.2 * i});
            const cv::Vec3d boardTranslation(-0.1 + 0.01 * i, -0.07 + 0.005 * i, 0.45 + 0.03 * i);
            views.left.push_back(project(views.board, boardRotation, boardTranslation, left, sigma > 0 ? &rng : nullptr, sigma));
            views.right.push_back(project(views.board, rotation * boardRotation, rotation * boardTranslation + translation, right,
                                          sigma > 0 ? &rng : nullptr, sigma));
        }
        const StereoExtrinsics found = estimateStereoExtrinsics(views, left, right);
        const double rotationError = rotationAngle(found.rotation, rotation) / kDegree;
        const double translationError = cv::norm(found.translation - translation);
        if (sigma == 0) {
            // float corners: exact to their rounding (1e-5 px at 600 px).
            EXPECT_LT(rotationError, 1e-4) << "degrees";
            EXPECT_LT(translationError, 1e-6) << "metres";
            EXPECT_LT(found.rmsLeft, 1e-3);
            EXPECT_LT(found.rmsRight, 1e-3);
        } else {
            EXPECT_LT(rotationError, 0.05) << "degrees";
            EXPECT_LT(translationError, 5e-4) << "metres";
            EXPECT_NEAR(found.rmsLeft, sigma * std::sqrt(2.0), 0.05);
            EXPECT_NEAR(found.rmsRight, sigma * std::sqrt(2.0), 0.05);
        }
    }
}

// A 9x6 board turned half round looks the same: a camera may number its corners from the other
// end. Such a pair's relative pose is far off the others' and must not pull the solution.
TEST(StereoExtrinsics, LeavesOutAPairWithItsCornersNumberedTheOtherWay) {
    Calibration camera;
    camera.cameraMatrix = cv::Matx33d(650, 0, 320, 0, 650, 240, 0, 0, 1);
    camera.distortion = {0, 0, 0, 0, 0};
    camera.width = 640;
    camera.height = 480;
    const cv::Matx33d rotation = rotationAbout({0, 1.5 * kDegree, 0});
    const cv::Vec3d translation(-0.065, 0, 0);
    StereoBoardViews views;
    views.board = chessboardPoints({9, 6, 0.025});
    for (int i = 0; i < 6; ++i) {
        const cv::Matx33d boardRotation = rotationAbout({0.3 * std::cos(i), 0.4 * std::sin(i), 0.1 * i});
        const cv::Vec3d boardTranslation(-0.1, -0.06, 0.5 + 0.04 * i);
        views.left.push_back(project(views.board, boardRotation, boardTranslation, camera, nullptr, 0));
        views.right.push_back(project(views.board, rotation * boardRotation, rotation * boardTranslation + translation, camera, nullptr, 0));
    }
    std::reverse(views.right[2].begin(), views.right[2].end());
    const StereoExtrinsics found = estimateStereoExtrinsics(views, camera, camera);
    EXPECT_EQ(found.outliers, std::vector<size_t>{2});
    EXPECT_LT(rotationAngle(found.rotation, rotation) / kDegree, 1e-4);
    EXPECT_LT(cv::norm(found.translation - translation), 1e-6);
}

std::vector<fs::path> side(const char* name) {
    std::vector<fs::path> paths;
    for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
        char file[32];
        std::snprintf(file, sizeof file, "%s%02d.jpg", name, i);
        paths.push_back(kData / "calib" / file);
    }
    return paths;
}

TEST(StereoChessboard, AgreesWithOpenCvStereoCalibrateOnOpenCvsSet) {
    const ChessboardSpec board{9, 6, 0.025};
    const StereoChessboardResult ours = calibrateStereoFromChessboards(side("left"), side("right"), board);
    const StereoCalibration& c = ours.calibration;
    EXPECT_EQ(ours.pairs, 13u);
    EXPECT_EQ(ours.views.left.size() + ours.skipped.size(), 13u);
    EXPECT_GE(ours.views.left.size(), 10u);

    const std::vector<std::vector<cv::Point3f>> objects(ours.views.left.size(), ours.views.board);
    cv::Mat k1(c.left.cameraMatrix), d1(c.left.distortion, true), k2(c.right.cameraMatrix), d2(c.right.distortion, true);
    cv::Mat rotation, translation, essential, fundamental;
    const double openCvRms = cv::stereoCalibrate(objects, ours.views.left, ours.views.right, k1, d1, k2, d2, cv::Size(640, 480), rotation,
                                                 translation, essential, fundamental, cv::CALIB_FIX_INTRINSIC,
                                                 cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-10));
    const cv::Vec3d openCvT(translation);
    const double baselineRatio = c.baseline() / cv::norm(openCvT);
    // The difference's angle from its antisymmetric part (|axis| sin angle): exact for small angles,
    // where acos of the trace (and cv::Rodrigues below 1e-5 rad) rounds to 0.
    const cv::Matx33d d = c.rotation.t() * cv::Matx33d(rotation);
    const double sine = 0.5 * cv::norm(cv::Vec3d(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1)));
    const double rotationDegrees = std::asin(std::min(sine, 1.0)) / kDegree;
    EXPECT_NEAR(rotationDegrees, rotationAngle(c.rotation, cv::Matx33d(rotation)) / kDegree, 1e-3);
    std::printf("ours: baseline %.6f m, RMS left %.4f right %.4f px (mono %.4f %.4f); OpenCV: baseline %.6f m, RMS %.4f; "
                "baseline ratio %.9f, rotation difference %.2e deg, skipped %zu\n",
                c.baseline(), c.left.rmsError, c.right.rmsError, ours.monoRmsLeft, ours.monoRmsRight, cv::norm(openCvT), openCvRms,
                baselineRatio, rotationDegrees, ours.skipped.size());
    EXPECT_NEAR(baselineRatio, 1.0, 0.01);
    EXPECT_LT(rotationDegrees, 0.15);
    // The set's cameras stand side by side, about 3.3 squares apart (OpenCV's sample).
    EXPECT_GT(c.baseline(), 0.05);
    EXPECT_LT(c.baseline(), 0.12);
    EXPECT_LT(c.left.rmsError, 1.0);
    EXPECT_LT(c.right.rmsError, 1.0);
}

TEST(StereoChessboard, SkipsAndCountsPairsWithoutTheBoard) {
    const fs::path blank = fs::temp_directory_path() / "phantom-stereo-blank.png";
    cv::imwrite(blank.string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
    std::vector<fs::path> left = side("left"), right = side("right");
    left.resize(5);
    right.resize(5);
    right[1] = blank;
    left[3] = blank;
    const StereoChessboardResult result = calibrateStereoFromChessboards(left, right, {9, 6, 0.025});
    EXPECT_EQ(result.pairs, 5u);
    ASSERT_EQ(result.skipped.size(), 2u);
    EXPECT_NE(result.skipped[0].find("left02.jpg / "), std::string::npos) << result.skipped[0];
    EXPECT_NE(result.skipped[0].find("board not found in the right image"), std::string::npos) << result.skipped[0];
    EXPECT_NE(result.skipped[1].find("the left image"), std::string::npos) << result.skipped[1];
    EXPECT_EQ(result.views.left.size(), 3u);
}

TEST(StereoChessboard, BadInputIsNamed) {
    std::vector<fs::path> left = side("left"), right = side("right");
    right.pop_back();
    EXPECT_THROW(calibrateStereoFromChessboards(left, right, {9, 6, 0.025}), CalibrationError);
    right = side("right");
    right[2] = kData / "calib" / "missing.jpg";
    try {
        calibrateStereoFromChessboards(left, right, {9, 6, 0.025});
        ADD_FAILURE() << "no error";
    } catch (const CalibrationError& error) {
        EXPECT_NE(std::string(error.what()).find("missing.jpg"), std::string::npos) << error.what();
    }
    // The 9x6 board is not a 7x5 one: no pair is usable.
    left.resize(3);
    right = side("right");
    right.resize(3);
    EXPECT_THROW(calibrateStereoFromChessboards(left, right, {7, 5, 0.025}), CalibrationError);
}

}  // namespace
}  // namespace phantom::track
