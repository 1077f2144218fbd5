// Camera intrinsics in OpenCV's calibration format (the YAML/XML that OpenCV's and ROS's
// calibration tools write: camera_matrix, distortion_coefficients, image_width, image_height),
// and calibration from chessboard photos.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace phantom::track {

class CalibrationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Calibration {
    cv::Matx33d cameraMatrix = cv::Matx33d::eye();
    std::vector<double> distortion;  // k1 k2 p1 p2 [k3 [k4 k5 k6]], OpenCV's order
    int width = 0;
    int height = 0;
    double rmsError = 0.0;  // from calibrate(); 0 when read from a file without it

    double fx() const { return cameraMatrix(0, 0); }
    double fy() const { return cameraMatrix(1, 1); }
    double cx() const { return cameraMatrix(0, 2); }
    double cy() const { return cameraMatrix(1, 2); }
};

// Throws CalibrationError naming the file and the missing or malformed field.
Calibration readCalibration(const std::filesystem::path& path);
// Written to a temporary name and renamed when whole; .yml/.yaml or .xml by the extension.
void writeCalibration(const std::filesystem::path& path, const Calibration& calibration);

// Throws CalibrationError when the frames are not the size the calibration was made for.
void checkFrameSize(const Calibration& calibration, const std::string& source, int width, int height);

struct ChessboardSpec {
    int innerColumns = 9;
    int innerRows = 6;
    double squareSize = 0.025;  // metres
};

// The board's inner corners in the board's frame (metres, z = 0), row after row: OpenCV's order.
std::vector<cv::Point3f> chessboardPoints(const ChessboardSpec& board);
// The board's inner corners in an 8-bit grey image, sub-pixel refined, or nullopt when not found.
std::optional<std::vector<cv::Point2f>> findChessboard(const cv::Mat& gray, const ChessboardSpec& board);
// Calibrates from the corners found in several images of `size` (at least three).
Calibration calibrateFromCorners(const std::vector<std::vector<cv::Point2f>>& corners, const ChessboardSpec& board, cv::Size size);

// Finds the board's inner corners in each image (sub-pixel refined) and calibrates. Images where
// the board is not found are skipped and listed in `skipped`; fewer than three usable images is
// an error.
Calibration calibrateFromChessboards(const std::vector<std::filesystem::path>& images, const ChessboardSpec& board,
                                     std::vector<std::string>* skipped = nullptr);

}  // namespace phantom::track
