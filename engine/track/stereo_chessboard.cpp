#include "engine/track/stereo_chessboard.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phantom::track {

namespace {

constexpr int kMaxIterations = 100;
// A pair's relative rotation further than this many median deviations from the mean is an outlier
// (a corner ordering flip, a blurred view); the floor keeps a set of near-identical pairs whole.
constexpr double kOutlierMedians = 3.0;
constexpr double kOutlierFloorRadians = 0.5 * std::numbers::pi / 180;

struct BoardPose {
    cv::Vec3d rvec, tvec;
};

BoardPose solveBoardPose(const std::vector<cv::Point3f>& board, const std::vector<cv::Point2f>& corners, const Calibration& camera) {
    BoardPose pose;
    cv::solvePnP(board, corners, cv::Mat(camera.cameraMatrix), cv::Mat(camera.distortion, true), pose.rvec, pose.tvec);
    return pose;
}

cv::Matx33d rotationOf(const cv::Vec3d& rvec) {
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    return r;
}

// The rotation nearest (Frobenius) to a matrix: U V^T of its SVD, with the sign fixed to det +1.
cv::Matx33d nearestRotation(const cv::Matx33d& m) {
    cv::Matx33d u, vt;
    cv::Matx31d w;
    cv::SVD::compute(m, w, u, vt);
    cv::Matx33d r = u * vt;
    if (cv::determinant(r) < 0) r = u * cv::Matx33d(1, 0, 0, 0, 1, 0, 0, 0, -1) * vt;
    return r;
}

double angleBetween(const cv::Matx33d& a, const cv::Matx33d& b) {
    const cv::Matx33d d = a.t() * b;
    return std::acos(std::clamp((cv::trace(d) - 1) / 2, -1.0, 1.0));
}

double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
    return values[values.size() / 2];
}

// Initial R, T: the chordal mean of the pairs' relative rotations and the component-wise median of
// their translations, over the pairs whose rotation is not an outlier. Returns the outliers.
std::vector<size_t> robustMean(const std::vector<cv::Matx33d>& rotations, const std::vector<cv::Vec3d>& translations, cv::Matx33d& rotation,
                               cv::Vec3d& translation) {
    cv::Matx33d sum = cv::Matx33d::zeros();
    for (const cv::Matx33d& r : rotations) sum += r;
    const cv::Matx33d first = nearestRotation(sum);
    std::vector<double> deviation;
    for (const cv::Matx33d& r : rotations) deviation.push_back(angleBetween(first, r));
    const double limit = std::max(kOutlierMedians * median(deviation), kOutlierFloorRadians);
    sum = cv::Matx33d::zeros();
    std::vector<double> tx, ty, tz;
    std::vector<size_t> outliers;
    for (size_t i = 0; i < rotations.size(); ++i) {
        if (deviation[i] > limit) {
            outliers.push_back(i);
            continue;
        }
        sum += rotations[i];
        tx.push_back(translations[i][0]);
        ty.push_back(translations[i][1]);
        tz.push_back(translations[i][2]);
    }
    rotation = nearestRotation(sum);
    translation = cv::Vec3d(median(tx), median(ty), median(tz));
    return outliers;
}

// The joint problem's parameters: [r_rel, T, (r_i, t_i) per pair] with r as rotation vectors.
class StereoProblem {
public:
    StereoProblem(const StereoBoardViews& views, const Calibration& left, const Calibration& right)
        : views_(views),
          k1_(left.cameraMatrix),
          k2_(right.cameraMatrix),
          d1_(left.distortion, true),
          d2_(right.distortion, true),
          board_(views.board.begin(), views.board.end()),
          points_(static_cast<int>(views.board.size())) {}

    int parameterCount() const { return 6 + 6 * static_cast<int>(views_.left.size()); }
    int residualCount() const { return 4 * points_ * static_cast<int>(views_.left.size()); }

    // Residuals (projection minus observation, left then right per pair) and, when asked, their
    // Jacobian: projectPoints' derivatives chained through composeRT's for the right camera.
    void evaluate(const cv::Mat& p, cv::Mat& residuals, cv::Mat* jacobian) const {
        residuals.create(residualCount(), 1, CV_64F);
        if (jacobian) *jacobian = cv::Mat::zeros(residualCount(), parameterCount(), CV_64F);
        const cv::Mat rRel = p.rowRange(0, 3), tRel = p.rowRange(3, 6);
        for (int i = 0; i < static_cast<int>(views_.left.size()); ++i) {
            const cv::Mat ri = p.rowRange(6 + 6 * i, 9 + 6 * i), ti = p.rowRange(9 + 6 * i, 12 + 6 * i);
            const int leftRow = 4 * points_ * i, rightRow = leftRow + 2 * points_;
            std::vector<cv::Point2d> projected;
            cv::Mat j;
            cv::projectPoints(board_, ri, ti, k1_, d1_, projected, j);
            store(projected, views_.left[i], residuals, leftRow);
            if (jacobian) {
                j.colRange(0, 6).copyTo((*jacobian)(cv::Rect(6 + 6 * i, leftRow, 6, 2 * points_)));
            }
            cv::Mat r3, t3, dr3dr1, dr3dt1, dr3dr2, dr3dt2, dt3dr1, dt3dt1, dt3dr2, dt3dt2;
            cv::composeRT(ri, ti, rRel, tRel, r3, t3, dr3dr1, dr3dt1, dr3dr2, dr3dt2, dt3dr1, dt3dt1, dt3dr2, dt3dt2);
            cv::projectPoints(board_, r3, t3, k2_, d2_, projected, j);
            store(projected, views_.right[i], residuals, rightRow);
            if (jacobian) {
                const cv::Mat jr = j.colRange(0, 3), jt = j.colRange(3, 6);
                const cv::Rect rows(0, rightRow, 3, 2 * points_);
                cv::Mat(jr * dr3dr2 + jt * dt3dr2).copyTo((*jacobian)(rows + cv::Point(0, 0)));
                cv::Mat(jr * dr3dt2 + jt * dt3dt2).copyTo((*jacobian)(rows + cv::Point(3, 0)));
                cv::Mat(jr * dr3dr1 + jt * dt3dr1).copyTo((*jacobian)(rows + cv::Point(6 + 6 * i, 0)));
                cv::Mat(jr * dr3dt1 + jt * dt3dt1).copyTo((*jacobian)(rows + cv::Point(9 + 6 * i, 0)));
            }
        }
    }

    // RMS over each camera's points of the residual vectors' lengths.
    void rms(const cv::Mat& residuals, double& left, double& right) const {
        double sums[2] = {0, 0};
        for (int row = 0; row < residuals.rows; ++row) {
            const double value = residuals.at<double>(row);
            sums[(row / (2 * points_)) % 2] += value * value;
        }
        const double count = static_cast<double>(points_) * static_cast<double>(views_.left.size());
        left = std::sqrt(sums[0] / count);
        right = std::sqrt(sums[1] / count);
    }

private:
    static void store(const std::vector<cv::Point2d>& projected, const std::vector<cv::Point2f>& observed, cv::Mat& residuals, int row) {
        for (size_t k = 0; k < projected.size(); ++k) {
            residuals.at<double>(row + 2 * static_cast<int>(k)) = projected[k].x - observed[k].x;
            residuals.at<double>(row + 2 * static_cast<int>(k) + 1) = projected[k].y - observed[k].y;
        }
    }

    const StereoBoardViews& views_;
    cv::Mat k1_, k2_, d1_, d2_;
    std::vector<cv::Point3d> board_;  // double precision: projectPoints projects in the points' depth
    int points_;
};

// Levenberg-Marquardt with Marquardt's scaling (the damping multiplies the normal matrix's
// diagonal). Returns the iterations taken.
int levenbergMarquardt(const StereoProblem& problem, cv::Mat& p) {
    cv::Mat residuals, jacobian;
    problem.evaluate(p, residuals, &jacobian);
    double cost = residuals.dot(residuals);
    double lambda = 1e-3;
    int iteration = 0;
    for (; iteration < kMaxIterations; ++iteration) {
        const cv::Mat normal = jacobian.t() * jacobian, gradient = jacobian.t() * residuals;
        bool improved = false;
        while (lambda < 1e10) {
            cv::Mat damped = normal.clone();
            for (int d = 0; d < damped.rows; ++d) damped.at<double>(d, d) *= 1 + lambda;
            cv::Mat step;
            if (!cv::solve(damped, -gradient, step, cv::DECOMP_CHOLESKY)) {
                lambda *= 10;
                continue;
            }
            const cv::Mat candidate = p + step;
            cv::Mat candidateResiduals;
            problem.evaluate(candidate, candidateResiduals, nullptr);
            const double candidateCost = candidateResiduals.dot(candidateResiduals);
            if (candidateCost < cost) {
                const bool converged = cv::norm(step) < 1e-12 * (cv::norm(p) + 1e-12) || cost - candidateCost < 1e-14 * cost;
                p = candidate;
                cost = candidateCost;
                lambda = std::max(lambda / 10, 1e-12);
                improved = !converged;
                break;
            }
            lambda *= 10;
        }
        if (!improved) break;
        problem.evaluate(p, residuals, &jacobian);
    }
    return iteration;
}

}  // namespace

StereoExtrinsics estimateStereoExtrinsics(const StereoBoardViews& views, const Calibration& left, const Calibration& right) {
    if (views.left.empty() || views.left.size() != views.right.size()) {
        throw CalibrationError("stereo extrinsics need at least one pair of board views (left and right counts equal)");
    }
    for (size_t i = 0; i < views.left.size(); ++i) {
        if (views.left[i].size() != views.board.size() || views.right[i].size() != views.board.size()) {
            throw CalibrationError("stereo pair " + std::to_string(i) + " does not have one corner per board point in both images");
        }
    }
    std::vector<BoardPose> leftPoses;
    std::vector<cv::Matx33d> rotations;
    std::vector<cv::Vec3d> translations;
    for (size_t i = 0; i < views.left.size(); ++i) {
        const BoardPose l = solveBoardPose(views.board, views.left[i], left);
        const BoardPose r = solveBoardPose(views.board, views.right[i], right);
        const cv::Matx33d rl = rotationOf(l.rvec), rr = rotationOf(r.rvec);
        const cv::Matx33d relative = rr * rl.t();
        leftPoses.push_back(l);
        rotations.push_back(relative);
        translations.push_back(r.tvec - relative * l.tvec);
    }
    cv::Matx33d rotation;
    cv::Vec3d translation;
    StereoExtrinsics result;
    result.outliers = robustMean(rotations, translations, rotation, translation);
    StereoBoardViews inliers;
    inliers.board = views.board;
    std::vector<BoardPose> inlierPoses;
    for (size_t i = 0; i < views.left.size(); ++i) {
        if (std::find(result.outliers.begin(), result.outliers.end(), i) != result.outliers.end()) continue;
        inliers.left.push_back(views.left[i]);
        inliers.right.push_back(views.right[i]);
        inlierPoses.push_back(leftPoses[i]);
    }
    leftPoses = std::move(inlierPoses);

    const StereoProblem problem(inliers, left, right);
    cv::Mat p(problem.parameterCount(), 1, CV_64F);
    cv::Vec3d rvec;
    cv::Rodrigues(rotation, rvec);
    for (int k = 0; k < 3; ++k) {
        p.at<double>(k) = rvec[k];
        p.at<double>(3 + k) = translation[k];
    }
    for (size_t i = 0; i < leftPoses.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            p.at<double>(6 + 6 * static_cast<int>(i) + k) = leftPoses[i].rvec[k];
            p.at<double>(9 + 6 * static_cast<int>(i) + k) = leftPoses[i].tvec[k];
        }
    }
    result.iterations = levenbergMarquardt(problem, p);
    result.rotation = rotationOf(cv::Vec3d(p.at<double>(0), p.at<double>(1), p.at<double>(2)));
    result.translation = cv::Vec3d(p.at<double>(3), p.at<double>(4), p.at<double>(5));
    cv::Mat residuals;
    problem.evaluate(p, residuals, nullptr);
    problem.rms(residuals, result.rmsLeft, result.rmsRight);
    return result;
}

StereoChessboardResult calibrateStereoFromChessboards(const std::vector<std::filesystem::path>& leftImages,
                                                      const std::vector<std::filesystem::path>& rightImages,
                                                      const ChessboardSpec& board) {
    if (leftImages.size() != rightImages.size()) {
        throw CalibrationError("stereo calibration takes pairs: " + std::to_string(leftImages.size()) + " left image(s) but " +
                               std::to_string(rightImages.size()) + " right image(s)");
    }
    StereoChessboardResult result;
    result.pairs = leftImages.size();
    result.views.board = chessboardPoints(board);
    std::vector<std::vector<cv::Point2f>> allLeft, allRight;
    std::vector<size_t> usedPairs;  // per entry of result.views, its index in the image lists
    cv::Size size;
    auto detect = [&](const std::filesystem::path& path, std::vector<std::vector<cv::Point2f>>& all) {
        const cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
        if (gray.empty()) throw CalibrationError("cannot read image '" + path.string() + "'");
        if (size.area() == 0) size = gray.size();
        if (gray.size() != size) {
            throw CalibrationError("image '" + path.string() + "' is " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                                   ", the others are " + std::to_string(size.width) + "x" + std::to_string(size.height));
        }
        std::optional<std::vector<cv::Point2f>> corners = findChessboard(gray, board);
        if (corners) all.push_back(*corners);
        return corners;
    };
    for (size_t i = 0; i < leftImages.size(); ++i) {
        const auto l = detect(leftImages[i], allLeft);
        const auto r = detect(rightImages[i], allRight);
        if (l && r) {
            usedPairs.push_back(i);
            result.views.left.push_back(*l);
            result.views.right.push_back(*r);
            continue;
        }
        const std::string sides = !l && !r ? "either image" : !l ? "the left image" : "the right image";
        result.skipped.push_back(leftImages[i].string() + " / " + rightImages[i].string() + ": board not found in " + sides);
    }
    if (result.views.left.size() < 3) {
        throw CalibrationError("the " + std::to_string(board.innerColumns) + "x" + std::to_string(board.innerRows) + " board was found in both images of " +
                               std::to_string(result.views.left.size()) + " pair(s); at least 3 are needed");
    }
    StereoCalibration& c = result.calibration;
    c.left = calibrateFromCorners(allLeft, board, size);
    c.right = calibrateFromCorners(allRight, board, size);
    result.monoRmsLeft = c.left.rmsError;
    result.monoRmsRight = c.right.rmsError;
    const StereoExtrinsics extrinsics = estimateStereoExtrinsics(result.views, c.left, c.right);
    for (auto outlier = extrinsics.outliers.rbegin(); outlier != extrinsics.outliers.rend(); ++outlier) {
        const size_t pair = usedPairs[*outlier];
        result.skipped.push_back(leftImages[pair].string() + " / " + rightImages[pair].string() +
                                 ": the two board poses disagree with the other pairs' (corners flipped or misdetected)");
        result.views.left.erase(result.views.left.begin() + static_cast<long>(*outlier));
        result.views.right.erase(result.views.right.begin() + static_cast<long>(*outlier));
    }
    c.rotation = extrinsics.rotation;
    c.translation = extrinsics.translation;
    c.left.rmsError = extrinsics.rmsLeft;
    c.right.rmsError = extrinsics.rmsRight;
    return result;
}

}  // namespace phantom::track
