// A calibrated stereo camera pair in OpenCV's stereo format: the fields OpenCV's stereoCalibrate and
// its stereo_calib sample write (M1, D1, M2, D2: each camera's matrix and distortion; R, T: the
// right camera's pose relative to the left), in one YAML/XML file with the image size
// (image_width, image_height), read and written through cv::FileStorage.
//
// Convention (OpenCV's): a point x_left in the left camera's frame is x_right = R x_left + T in
// the right camera's, both frames OpenCV's camera frame (x right, y down, z forward, metres), so
// the right camera's centre is -R^T T in the left's and the baseline is |T|.
#pragma once

#include "engine/track/calibration.h"
#include "engine/track/tag_pose.h"

#include <glm/mat4x4.hpp>

#include <filesystem>

namespace phantom::track {

struct StereoCalibration {
    Calibration left;   // M1, D1; left.width/height = image_width/image_height
    Calibration right;  // M2, D2; the same size as the left
    cv::Matx33d rotation = cv::Matx33d::eye();  // R: right-from-left rotation
    cv::Vec3d translation{0, 0, 0};             // T: right-from-left translation, metres

    double baseline() const { return cv::norm(translation); }
};

// Throws CalibrationError naming the file and the field: a missing field, a matrix of the wrong
// size, a value that is not finite, an R that is not a rotation, a zero baseline, a non-positive
// size or focal length, a distortion count OpenCV does not take.
StereoCalibration readStereoCalibration(const std::filesystem::path& path);
// .yml/.yaml or .xml by the extension; written to a temporary name and renamed when whole. Throws
// CalibrationError (before writing anything) for a calibration readStereoCalibration would refuse.
void writeStereoCalibration(const std::filesystem::path& path, const StereoCalibration& calibration);

// The checks readStereoCalibration makes on the values, with `name` (a file, a flag) in the errors.
void validateStereoCalibration(const StereoCalibration& calibration, const std::string& name);

// The right camera's camera-from-world from the left's (Pose maps world points into OpenCV's
// camera frame): R_right = R R_left, t_right = R t_left + T.
Pose rightCameraFromWorld(const StereoCalibration& calibration, const Pose& leftCameraFromWorld);
// The same for the renderer's view matrices (camera_projection.h: view = camera-from-world).
glm::dmat4 rightViewFromLeftView(const StereoCalibration& calibration, const glm::dmat4& leftView);

}  // namespace phantom::track
