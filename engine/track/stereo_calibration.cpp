#include "engine/track/stereo_calibration.h"

#include "engine/io/atomic_file.h"
#include "engine/track/camera_projection.h"
#include "engine/track/storage_text.h"

#include <cmath>
#include <set>

namespace phantom::track {

namespace {

// Far above the rounding of a rotation written with 17 significant digits, far below any real
// lens-mount error a user would mean.
constexpr double kRotationTolerance = 1e-6;
constexpr double kMinBaseline = 1e-6;  // metres

std::string where(const std::string& name, const std::string& field) { return "stereo calibration '" + name + "': " + field; }

bool allFinite(const cv::Mat& matrix) {
    for (auto value = matrix.begin<double>(); value != matrix.end<double>(); ++value) {
        if (!std::isfinite(*value)) return false;
    }
    return true;
}

cv::Mat readMatrix(const cv::FileStorage& file, const std::string& name, const std::string& field) {
    const cv::FileNode node = file[field];
    if (node.empty()) throw CalibrationError("stereo calibration '" + name + "' has no " + field);
    if (node.isMap()) checkStoredMatrixSize(node, where(name, field));
    cv::Mat matrix;
    try {
        node >> matrix;
    } catch (const std::exception&) {
        throw CalibrationError(where(name, field) + " is not a matrix (!!opencv-matrix)");
    }
    if (matrix.empty()) throw CalibrationError(where(name, field) + " is not a matrix (!!opencv-matrix)");
    if (matrix.channels() != 1) throw CalibrationError(where(name, field) + " has " + std::to_string(matrix.channels()) + " channels, not 1");
    matrix.convertTo(matrix, CV_64F);
    if (!allFinite(matrix)) throw CalibrationError(where(name, field) + " has a value that is not finite (NaN or infinity)");
    return matrix;
}

cv::Mat readSized(const cv::FileStorage& file, const std::string& name, const std::string& field, int rows, int cols) {
    cv::Mat matrix = readMatrix(file, name, field);
    // A vector may be stored as a row or a column.
    if (cols == 1 && matrix.rows == 1) matrix = matrix.t();
    if (matrix.rows != rows || matrix.cols != cols) {
        throw CalibrationError(where(name, field) + " is " + std::to_string(matrix.rows) + "x" + std::to_string(matrix.cols) +
                               ", not " + std::to_string(rows) + "x" + std::to_string(cols));
    }
    return matrix;
}

std::vector<double> readDistortion(const cv::FileStorage& file, const std::string& name, const std::string& field) {
    const cv::Mat matrix = readMatrix(file, name, field);
    if (matrix.rows != 1 && matrix.cols != 1) {
        throw CalibrationError(where(name, field) + " is " + std::to_string(matrix.rows) + "x" + std::to_string(matrix.cols) + ", not a vector");
    }
    return std::vector<double>(matrix.begin<double>(), matrix.end<double>());
}

int readPositive(const cv::FileStorage& file, const std::string& name, const std::string& field) {
    const cv::FileNode node = file[field];
    if (node.empty()) throw CalibrationError("stereo calibration '" + name + "' has no " + field);
    if (!node.isInt()) throw CalibrationError(where(name, field) + " is not an integer");
    return static_cast<int>(node);
}

void checkCamera(const Calibration& camera, const std::string& name, const std::string& matrixField, const std::string& distortionField) {
    const cv::Matx33d& k = camera.cameraMatrix;
    for (int i = 0; i < 9; ++i) {
        if (!std::isfinite(k.val[i])) throw CalibrationError(where(name, matrixField) + " has a value that is not finite (NaN or infinity)");
    }
    if (!(camera.fx() > 0) || !(camera.fy() > 0)) throw CalibrationError(where(name, matrixField) + " has a non-positive focal length");
    if (k(1, 0) != 0 || k(2, 0) != 0 || k(2, 1) != 0 || k(2, 2) != 1) {
        throw CalibrationError(where(name, matrixField) + " is not a camera matrix (its last row must be 0 0 1, and M[1][0] 0)");
    }
    static const std::set<size_t> kCounts = {4, 5, 8, 12, 14};
    if (!kCounts.count(camera.distortion.size())) {
        throw CalibrationError(where(name, distortionField) + " has " + std::to_string(camera.distortion.size()) +
                               " values (OpenCV takes 4, 5, 8, 12 or 14)");
    }
    for (double d : camera.distortion) {
        if (!std::isfinite(d)) throw CalibrationError(where(name, distortionField) + " has a value that is not finite (NaN or infinity)");
    }
}

}  // namespace

void validateStereoCalibration(const StereoCalibration& c, const std::string& name) {
    if (c.left.width <= 0 || c.left.height <= 0) throw CalibrationError(where(name, "image_width and image_height") + " must be positive");
    if (c.right.width != c.left.width || c.right.height != c.left.height) {
        throw CalibrationError(where(name, "the right camera") + " is " + std::to_string(c.right.width) + "x" + std::to_string(c.right.height) +
                               " but the left is " + std::to_string(c.left.width) + "x" + std::to_string(c.left.height));
    }
    checkCamera(c.left, name, "M1", "D1");
    checkCamera(c.right, name, "M2", "D2");
    for (int i = 0; i < 9; ++i) {
        if (!std::isfinite(c.rotation.val[i])) throw CalibrationError(where(name, "R") + " has a value that is not finite (NaN or infinity)");
    }
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(c.translation[i])) throw CalibrationError(where(name, "T") + " has a value that is not finite (NaN or infinity)");
    }
    const cv::Matx33d gram = c.rotation.t() * c.rotation - cv::Matx33d::eye();
    double worst = 0;
    for (int i = 0; i < 9; ++i) worst = std::max(worst, std::abs(gram.val[i]));
    if (worst > kRotationTolerance || cv::determinant(c.rotation) <= 0) {
        throw CalibrationError(where(name, "R") + " is not a rotation (R^T R differs from the identity by " + std::to_string(worst) +
                               ", det " + std::to_string(cv::determinant(c.rotation)) + ")");
    }
    if (c.baseline() < kMinBaseline) {
        throw CalibrationError(where(name, "T") + " has a zero baseline (|T| = " + std::to_string(c.baseline()) + " m): the cameras coincide");
    }
}

StereoCalibration readStereoCalibration(const std::filesystem::path& path) {
    const std::string name = path.string();
    cv::FileStorage file = openStorageText(path, "stereo calibration");
    StereoCalibration c;
    c.left.width = c.right.width = readPositive(file, name, "image_width");
    c.left.height = c.right.height = readPositive(file, name, "image_height");
    c.left.cameraMatrix = cv::Matx33d(readSized(file, name, "M1", 3, 3));
    c.left.distortion = readDistortion(file, name, "D1");
    c.right.cameraMatrix = cv::Matx33d(readSized(file, name, "M2", 3, 3));
    c.right.distortion = readDistortion(file, name, "D2");
    c.rotation = cv::Matx33d(readSized(file, name, "R", 3, 3));
    c.translation = cv::Vec3d(readSized(file, name, "T", 3, 1));
    if (!file["rms_left"].empty()) file["rms_left"] >> c.left.rmsError;
    if (!file["rms_right"].empty()) file["rms_right"] >> c.right.rmsError;
    validateStereoCalibration(c, name);
    return c;
}

void writeStereoCalibration(const std::filesystem::path& path, const StereoCalibration& c) {
    validateStereoCalibration(c, path.string());
    io::writeThroughTemporary(path, [&](const std::filesystem::path& temporary) {
        cv::FileStorage file(temporary.string(), cv::FileStorage::WRITE);
        if (!file.isOpened()) throw CalibrationError("cannot write stereo calibration '" + path.string() + "'");
        file << "image_width" << c.left.width << "image_height" << c.left.height;
        file << "M1" << cv::Mat(c.left.cameraMatrix) << "D1" << cv::Mat(c.left.distortion, true).reshape(1, 1);
        file << "M2" << cv::Mat(c.right.cameraMatrix) << "D2" << cv::Mat(c.right.distortion, true).reshape(1, 1);
        file << "R" << cv::Mat(c.rotation) << "T" << cv::Mat(c.translation);
        file << "rms_left" << c.left.rmsError << "rms_right" << c.right.rmsError;
    });
}

Pose rightCameraFromWorld(const StereoCalibration& c, const Pose& left) {
    Pose right;
    right.rotation = c.rotation * left.rotation;
    right.translation = c.rotation * left.translation + c.translation;
    return right;
}

glm::dmat4 rightViewFromLeftView(const StereoCalibration& c, const glm::dmat4& leftView) {
    return viewFromPose(c.rotation, c.translation) * leftView;
}

}  // namespace phantom::track
