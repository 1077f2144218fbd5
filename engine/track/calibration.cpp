#include "engine/track/calibration.h"

#include "engine/io/atomic_file.h"
#include "engine/track/storage_text.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace phantom::track {

Calibration readCalibration(const std::filesystem::path& path) {
    const std::string name = path.string();
    cv::FileStorage file = openStorageText(path, "calibration");
    Calibration calibration;
    cv::Mat matrix, distortion;
    // OpenCV checks a matrix's rows, cols and data against each other while reading it, and
    // throws its own exception when they disagree (found by tests/fuzz).
    try {
        checkStoredMatrixSize(file["camera_matrix"], "calibration '" + name + "': camera_matrix");
        checkStoredMatrixSize(file["distortion_coefficients"], "calibration '" + name + "': distortion_coefficients");
        file["camera_matrix"] >> matrix;
        file["distortion_coefficients"] >> distortion;
        if (!file["image_width"].empty()) file["image_width"] >> calibration.width;
        if (!file["image_height"].empty()) file["image_height"] >> calibration.height;
        if (!file["avg_reprojection_error"].empty()) file["avg_reprojection_error"] >> calibration.rmsError;
    } catch (const CalibrationError&) {
        throw;
    } catch (const cv::Exception& error) {
        throw CalibrationError("cannot parse calibration '" + name + "': " + error.err);
    } catch (const std::exception& error) {
        throw CalibrationError("cannot parse calibration '" + name + "': " + error.what());
    }
    if (matrix.empty()) throw CalibrationError("calibration '" + name + "' has no camera_matrix");
    if (matrix.rows != 3 || matrix.cols != 3 || matrix.channels() != 1) {
        throw CalibrationError("calibration '" + name + "': camera_matrix is not 3x3 with one channel");
    }
    if (!distortion.empty() && distortion.channels() != 1) {
        throw CalibrationError("calibration '" + name + "': distortion_coefficients has " + std::to_string(distortion.channels()) +
                               " channels, not one");
    }
    matrix.convertTo(matrix, CV_64F);
    calibration.cameraMatrix = cv::Matx33d(matrix);
    if (!distortion.empty()) {
        distortion.convertTo(distortion, CV_64F);
        calibration.distortion.assign(distortion.begin<double>(), distortion.end<double>());
    }
    const size_t count = calibration.distortion.size();
    if (count != 0 && count != 4 && count != 5 && count != 8 && count != 12 && count != 14) {
        throw CalibrationError("calibration '" + name + "': distortion_coefficients has " + std::to_string(count) +
                               " values (OpenCV takes 4, 5, 8, 12 or 14)");
    }
    if (file["image_width"].empty() || file["image_height"].empty()) {
        throw CalibrationError("calibration '" + name + "' has no image_width/image_height");
    }
    if (calibration.width <= 0 || calibration.height <= 0) {
        throw CalibrationError("calibration '" + name + "': image_width and image_height must be positive");
    }
    if (!(calibration.fx() > 0) || !(calibration.fy() > 0)) {
        throw CalibrationError("calibration '" + name + "': camera_matrix has a non-positive focal length");
    }
    return calibration;
}

void writeCalibration(const std::filesystem::path& path, const Calibration& calibration) {
    // Built in memory and written by writeFileAtomically: FileStorage ignores a failed write or
    // close, so a full disk would leave a cut calibration behind.
    // The name only picks the format (by its extension), as it did for a file.
    cv::FileStorage file(path.filename().string(), cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    if (!file.isOpened()) throw CalibrationError("cannot write calibration '" + path.string() + "'");
    file << "image_width" << calibration.width << "image_height" << calibration.height;
    file << "camera_matrix" << cv::Mat(calibration.cameraMatrix);
    file << "distortion_coefficients" << cv::Mat(calibration.distortion, true);
    file << "avg_reprojection_error" << calibration.rmsError;
    io::writeFileAtomically(path, file.releaseAndGetString());
}

void checkFrameSize(const Calibration& calibration, const std::string& source, int width, int height) {
    if (calibration.width != width || calibration.height != height) {
        throw CalibrationError("the frames of '" + source + "' are " + std::to_string(width) + "x" + std::to_string(height) +
                               " but the calibration is for " + std::to_string(calibration.width) + "x" +
                               std::to_string(calibration.height));
    }
}

std::vector<cv::Point3f> chessboardPoints(const ChessboardSpec& board) {
    std::vector<cv::Point3f> points;
    for (int r = 0; r < board.innerRows; ++r) {
        for (int c = 0; c < board.innerColumns; ++c) {
            points.emplace_back(static_cast<float>(c * board.squareSize), static_cast<float>(r * board.squareSize), 0.0f);
        }
    }
    return points;
}

std::optional<std::vector<cv::Point2f>> findChessboard(const cv::Mat& gray, const ChessboardSpec& board) {
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(gray, cv::Size(board.innerColumns, board.innerRows), corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
        return std::nullopt;
    }
    cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 30, 1e-3));
    return corners;
}

Calibration calibrateFromCorners(const std::vector<std::vector<cv::Point2f>>& corners, const ChessboardSpec& board, cv::Size size) {
    if (corners.size() < 3) {
        throw CalibrationError("the " + std::to_string(board.innerColumns) + "x" + std::to_string(board.innerRows) +
                               " board was found in " + std::to_string(corners.size()) + " image(s); at least 3 are needed");
    }
    const std::vector<std::vector<cv::Point3f>> objectPoints(corners.size(), chessboardPoints(board));
    cv::Mat matrix, distortion;
    std::vector<cv::Mat> rotations, translations;
    Calibration calibration;
    calibration.rmsError = cv::calibrateCamera(objectPoints, corners, size, matrix, distortion, rotations, translations);
    calibration.cameraMatrix = cv::Matx33d(matrix);
    calibration.distortion.assign(distortion.begin<double>(), distortion.end<double>());
    calibration.width = size.width;
    calibration.height = size.height;
    return calibration;
}

Calibration calibrateFromChessboards(const std::vector<std::filesystem::path>& images, const ChessboardSpec& board,
                                     std::vector<std::string>* skipped) {
    std::vector<std::vector<cv::Point2f>> imagePoints;
    cv::Size size;
    for (const std::filesystem::path& path : images) {
        const cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
        if (gray.empty()) throw CalibrationError("cannot read image '" + path.string() + "'");
        if (size.area() == 0) size = gray.size();
        if (gray.size() != size) {
            throw CalibrationError("image '" + path.string() + "' is " + std::to_string(gray.cols) + "x" +
                                   std::to_string(gray.rows) + ", the others are " + std::to_string(size.width) + "x" +
                                   std::to_string(size.height));
        }
        std::optional<std::vector<cv::Point2f>> corners = findChessboard(gray, board);
        if (!corners) {
            if (skipped) skipped->push_back(path.string());
            continue;
        }
        imagePoints.push_back(std::move(*corners));
    }
    return calibrateFromCorners(imagePoints, board, size);
}

}  // namespace phantom::track
