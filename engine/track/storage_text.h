// Opening an OpenCV FileStorage file (YAML, XML or JSON) of outside input: the file is read and
// checked as text first, then parsed from memory.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <string>

namespace phantom::track {

// The largest FileStorage file read; calibrations are a few kB.
constexpr size_t kMaxStorageTextBytes = 1 << 20;

// Opens `path` for reading. `what` names the kind of file in messages ("calibration", "stereo
// calibration"). Throws CalibrationError naming the file when it is missing, larger than
// kMaxStorageTextBytes, holds a NUL or another control byte (tab, line feed and carriage return
// aside), or does not parse.
cv::FileStorage openStorageText(const std::filesystem::path& path, const std::string& what);

// The largest rows or cols a stored matrix may state. OpenCV allocates the matrix a file states
// before it reads the data (a damaged count asked for 48 GB; found by tests/fuzz).
constexpr int kMaxStoredMatrixSide = 16;

// Throws CalibrationError("<where> is not an opencv-matrix with rows and cols from 1 to 16") unless
// `node` is empty or an opencv-matrix map whose integer rows and cols lie in [1, kMaxStoredMatrixSide].
// `where` names the file and the field, e.g. "calibration 'left.yml': camera_matrix".
void checkStoredMatrixSize(const cv::FileNode& node, const std::string& where);

}  // namespace phantom::track
