// Stereo calibration from left/right chessboard pairs. Each camera's intrinsics come from the mono
// calibration (calibration.h) of all its images that show the board; the extrinsics (R, T) are our
// own estimate: per pair, the right-from-left pose of the two solvePnP board poses, averaged
// robustly (chordal mean of the rotations without the outlying pairs, median translation), then
// refined by Levenberg-Marquardt over R, T and every remaining pair's left board pose, minimising
// the reprojection error of both cameras with the intrinsics fixed. An outlying pair (a board
// whose corners one camera ordered the other way round) is left out and listed as skipped.
#pragma once

#include "engine/track/stereo_calibration.h"

#include <filesystem>
#include <string>
#include <vector>

namespace phantom::track {

// The board's corners in the pairs where both cameras found it.
struct StereoBoardViews {
    std::vector<cv::Point3f> board;  // chessboardPoints()
    std::vector<std::vector<cv::Point2f>> left, right;  // per used pair
};

struct StereoExtrinsics {
    cv::Matx33d rotation = cv::Matx33d::eye();
    cv::Vec3d translation{0, 0, 0};
    double rmsLeft = 0, rmsRight = 0;  // reprojection RMS of each camera at the solution, pixels
    std::vector<size_t> outliers;  // pairs (indices into the views) left out: their relative rotation is far from the others
    int iterations = 0;
};

// Throws CalibrationError for no pair, or views of unequal counts or sizes.
StereoExtrinsics estimateStereoExtrinsics(const StereoBoardViews& views, const Calibration& left, const Calibration& right);

struct StereoChessboardResult {
    StereoCalibration calibration;  // left/right.rmsError: each camera's RMS under the stereo solution
    StereoBoardViews views;  // the pairs the extrinsics were estimated from
    double monoRmsLeft = 0, monoRmsRight = 0;  // each camera's own calibration RMS
    size_t pairs = 0;  // pairs given
    std::vector<std::string> skipped;  // one line per pair left out, naming the pair and the side(s)
};

// `leftImages[i]` and `rightImages[i]` are one pair. Throws CalibrationError naming the image for
// an unreadable image or one of another size, for lists of different lengths, and when fewer than
// three pairs show the board in both images.
StereoChessboardResult calibrateStereoFromChessboards(const std::vector<std::filesystem::path>& leftImages,
                                                      const std::vector<std::filesystem::path>& rightImages,
                                                      const ChessboardSpec& board);

}  // namespace phantom::track
