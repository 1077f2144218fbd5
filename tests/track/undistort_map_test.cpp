// The GPU undistortion's remap table against the distortion model applied forward, independently
// of cv::initUndistortRectifyMap: each undistorted pixel, back-projected through K to a ray, goes
// through cv::projectPoints with the calibration's distortion and must land on the table's source
// position. Because the table keeps K as the undistorted image's camera matrix, a pixel at the
// principal point maps onto itself.
#include "engine/track/undistort_map.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

namespace phantom::track {
namespace {

TEST(UndistortMap, MatchesTheDistortionModelAppliedForwardOnOpenCvsReferenceCalibration) {
    const Calibration calibration = readCalibration(std::string(PHANTOM_TEST_DATA) + "/calib/left_intrinsics.yml");
    const UndistortMap map = computeUndistortMap(calibration);
    ASSERT_EQ(map.width, 640);
    ASSERT_EQ(map.height, 480);
    ASSERT_EQ(map.sourcePositions.size(), size_t{640} * 480 * 2);

    std::vector<cv::Point3d> rays;
    std::vector<cv::Point2i> pixels;
    for (int y = 0; y < map.height; y += 7) {
        for (int x = 0; x < map.width; x += 7) {
            rays.emplace_back((x - calibration.cx()) / calibration.fx(), (y - calibration.cy()) / calibration.fy(), 1.0);
            pixels.emplace_back(x, y);
        }
    }
    std::vector<cv::Point2d> projected;
    cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), calibration.cameraMatrix, calibration.distortion,
                      projected);
    double worst = 0;
    for (size_t i = 0; i < pixels.size(); ++i) {
        const size_t index = 2 * (size_t(pixels[i].y) * map.width + size_t(pixels[i].x));
        worst = std::max(worst, std::hypot(map.sourcePositions[index] - projected[i].x,
                                           map.sourcePositions[index + 1] - projected[i].y));
    }
    EXPECT_LT(worst, 1e-3) << "pixels";

    const int cx = int(std::lround(calibration.cx())), cy = int(std::lround(calibration.cy()));
    const size_t centre = 2 * (size_t(cy) * map.width + size_t(cx));
    EXPECT_NEAR(map.sourcePositions[centre], cx, 0.05);
    EXPECT_NEAR(map.sourcePositions[centre + 1], cy, 0.05);
}

TEST(UndistortMap, ACalibrationWithoutImageSizeIsAnError) {
    Calibration calibration;
    calibration.cameraMatrix = cv::Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1);
    EXPECT_THROW(computeUndistortMap(calibration), CalibrationError);
}

}  // namespace
}  // namespace phantom::track
