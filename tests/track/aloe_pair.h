// Middlebury's Aloe pair (tests/data/stereo/aloe, MANIFEST: ground truth at scale 1, 0 = unknown)
// at half size and cropped to 640x480, as the disparity test and bench use it, and the error
// measure of the Middlebury benchmark: bad pixels, |d - d_true| > 1 px where the truth is known.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <stdexcept>

namespace phantom::testing {

struct AloePair {
    cv::Mat left, right;  // 8-bit BGR, 640x480
    cv::Mat truth;        // CV_32FC1 disparity at this scale, 0 where unknown
};

// Halving: each 2x2 block of the truth averaged and halved where all four are known, else unknown
// (an average across an unknown pixel or a depth edge would be a disparity nobody measured).
inline AloePair loadAloe640x480(const std::filesystem::path& dir) {
    const cv::Mat left = cv::imread((dir / "aloeL.jpg").string(), cv::IMREAD_COLOR);
    const cv::Mat right = cv::imread((dir / "aloeR.jpg").string(), cv::IMREAD_COLOR);
    const cv::Mat truth = cv::imread((dir / "aloeGT.png").string(), cv::IMREAD_GRAYSCALE);
    if (left.empty() || right.empty() || truth.empty()) throw std::runtime_error("cannot read the Aloe pair in " + dir.string());
    const cv::Size half(left.cols / 2, left.rows / 2);
    const cv::Rect crop((half.width - 640) / 2, (half.height - 480) / 2, 640, 480);
    AloePair pair;
    cv::Mat l, r;
    cv::resize(left, l, half, 0, 0, cv::INTER_AREA);
    cv::resize(right, r, half, 0, 0, cv::INTER_AREA);
    pair.left = l(crop).clone();
    pair.right = r(crop).clone();
    cv::Mat halfTruth(half, CV_32FC1, cv::Scalar(0));
    for (int y = 0; y < half.height; ++y) {
        for (int x = 0; x < half.width; ++x) {
            const int a = truth.at<uchar>(2 * y, 2 * x), b = truth.at<uchar>(2 * y, 2 * x + 1);
            const int c = truth.at<uchar>(2 * y + 1, 2 * x), d = truth.at<uchar>(2 * y + 1, 2 * x + 1);
            if (a && b && c && d) halfTruth.at<float>(y, x) = static_cast<float>(a + b + c + d) / 8.0f;
        }
    }
    pair.truth = halfTruth(crop).clone();
    return pair;
}

struct DisparityError {
    double badFraction = 0;  // of the pixels with known truth and a valid estimate: |d - d_true| > 1
    double density = 0;      // of the pixels with known truth: a valid estimate
};

inline DisparityError measureDisparity(const cv::Mat& disparity, const cv::Mat& truth) {
    size_t known = 0, valid = 0, bad = 0;
    for (int y = 0; y < truth.rows; ++y) {
        for (int x = 0; x < truth.cols; ++x) {
            const float t = truth.at<float>(y, x), d = disparity.at<float>(y, x);
            if (t <= 0) continue;
            ++known;
            if (d <= 0) continue;
            ++valid;
            if (std::abs(d - t) > 1.0f) ++bad;
        }
    }
    DisparityError e;
    e.density = known ? static_cast<double>(valid) / static_cast<double>(known) : 0;
    e.badFraction = valid ? static_cast<double>(bad) / static_cast<double>(valid) : 1;
    return e;
}

}  // namespace phantom::testing
