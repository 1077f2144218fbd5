#include "engine/track/undistort_map.h"

#include <opencv2/calib3d.hpp>

#include <cstring>

namespace phantom::track {

UndistortMap computeUndistortMap(const Calibration& calibration) {
    if (calibration.width <= 0 || calibration.height <= 0) {
        throw CalibrationError("undistortion map: the calibration has no image size (image_width, image_height)");
    }
    cv::Mat positions;
    cv::Mat unused;
    cv::initUndistortRectifyMap(calibration.cameraMatrix, calibration.distortion, cv::noArray(), calibration.cameraMatrix,
                                cv::Size(calibration.width, calibration.height), CV_32FC2, positions, unused);
    UndistortMap map;
    map.width = calibration.width;
    map.height = calibration.height;
    map.sourcePositions.resize(size_t(map.width) * map.height * 2);
    for (int y = 0; y < map.height; ++y) {
        std::memcpy(&map.sourcePositions[size_t(y) * map.width * 2], positions.ptr<float>(y),
                    size_t(map.width) * 2 * sizeof(float));
    }
    return map;
}

}  // namespace phantom::track
