#include "engine/track/demo_camera.h"

#include "engine/track/synthetic_tag.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phantom::track {

namespace {

constexpr double kTableHalfWidth = 0.25;  // metres
constexpr unsigned char kBackground = 70, kTable = 200;
constexpr double kBlurPixels = 0.6;
constexpr double kNoiseLevels = 1.5;

cv::Vec3d orbitTarget(double seconds) {
    const double twoPi = 2 * std::numbers::pi;
    return {0.015 * std::sin(twoPi * seconds / 13), 0.015 * std::cos(twoPi * seconds / 11), 0};
}

class DemoCamera final : public CaptureSource {
public:
    explicit DemoCamera(cv::Size size) : size_(size) {}

    std::optional<CapturedFrame> read() override {
        CapturedFrame frame;
        frame.sequence = next_++;
        frame.image = renderDemoFrame(frame.sequence, size_);
        frame.captureTime = std::chrono::steady_clock::now();
        return frame;
    }

    std::string describe() const override {
        return "demo: synthetic camera orbiting a tag36h11 marker, " + std::to_string(size_.width) + "x" + std::to_string(size_.height);
    }
    bool live() const override { return false; }
    cv::Size frameSize() const override { return size_; }

private:
    cv::Size size_;
    uint64_t next_ = 0;
};

class StereoDemoCamera final : public CaptureSource {
public:
    explicit StereoDemoCamera(StereoCalibration calibration) : calibration_(std::move(calibration)) {}

    std::optional<CapturedFrame> read() override {
        CapturedFrame frame;
        frame.sequence = next_++;
        StereoImages images = renderDemoStereoFrame(frame.sequence, calibration_);
        frame.image = std::move(images.left);
        frame.right = std::move(images.right);
        frame.captureTime = std::chrono::steady_clock::now();
        return frame;
    }

    std::string describe() const override {
        return "demo: synthetic stereo camera orbiting a tag36h11 marker, " + std::to_string(calibration_.left.width) + "x" +
               std::to_string(calibration_.left.height) + " per eye, baseline " + std::to_string(calibration_.baseline()) + " m";
    }
    bool live() const override { return false; }
    cv::Size frameSize() const override { return {calibration_.left.width, calibration_.left.height}; }

private:
    StereoCalibration calibration_;
    uint64_t next_ = 0;
};

bool distorts(const Calibration& calibration) {
    return std::any_of(calibration.distortion.begin(), calibration.distortion.end(), [](double k) { return k != 0; });
}

}  // namespace

cv::Mat renderDemoFrame(uint64_t sequence, cv::Size size) {
    return renderDemoView(demoTruePose(sequence), demoCalibration(size), sequence + 1);
}

cv::Mat renderDemoView(const Pose& pose, const Calibration& calibration, uint64_t noiseSeed) {
    static const cv::Mat pattern = tag36h11Pattern(kDemoTagId);
    const cv::Size size(calibration.width, calibration.height);
    cv::Mat gray(size, CV_8UC1, cv::Scalar(kBackground));
    const std::array<cv::Point2d, 4> table = projectTagCorners(2 * kTableHalfWidth, pose, calibration);
    // fillConvexPoly takes fixed-point vertices: 4 fractional bits keep the edge sub-pixel.
    constexpr int kShift = 4;
    std::array<cv::Point, 4> vertices;
    for (size_t i = 0; i < table.size(); ++i) {
        vertices[i] = cv::Point(static_cast<int>(std::lround(table[i].x * (1 << kShift))), static_cast<int>(std::lround(table[i].y * (1 << kShift))));
    }
    cv::fillConvexPoly(gray, vertices.data(), static_cast<int>(vertices.size()), cv::Scalar(kTable), cv::LINE_AA, kShift);
    drawTag(gray, pattern, kDemoTagSize, pose, calibration);
    cv::GaussianBlur(gray, gray, cv::Size(0, 0), kBlurPixels);
    cv::Mat noise(size, CV_16SC1), noisy;
    cv::RNG rng(noiseSeed);
    rng.fill(noise, cv::RNG::NORMAL, 0, kNoiseLevels);
    gray.convertTo(noisy, CV_16SC1);
    noisy += noise;
    noisy.convertTo(gray, CV_8UC1);
    cv::Mat bgr;
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
}

Calibration demoCalibration(cv::Size size) {
    Calibration calibration;
    const double focal = 0.9 * size.width;
    calibration.cameraMatrix = cv::Matx33d(focal, 0, (size.width - 1) / 2.0, 0, focal, (size.height - 1) / 2.0, 0, 0, 1);
    calibration.distortion = {0, 0, 0, 0, 0};
    calibration.width = size.width;
    calibration.height = size.height;
    return calibration;
}

Pose demoTruePose(uint64_t sequence) {
    // A slow orbit: once round in 40 s, tilted 25 to 45 degrees from the table's normal (never
    // frontal, where a single tag's pose is ambiguous), 0.52 to 0.68 m from the tag.
    const double twoPi = 2 * std::numbers::pi;
    const double seconds = static_cast<double>(sequence) / kDemoFps;
    const double azimuth = twoPi * seconds / 40;
    const double elevation = (55 + 10 * std::sin(twoPi * seconds / 23)) * std::numbers::pi / 180;
    const double distance = 0.6 + 0.08 * std::sin(twoPi * seconds / 17);
    const cv::Vec3d target = orbitTarget(seconds);
    const cv::Vec3d eye = target + distance * cv::Vec3d(std::cos(elevation) * std::cos(azimuth),
                                                        std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    // OpenCV's camera frame: z forward, y down the image (the table's normal appears up), x = y cross z.
    const cv::Vec3d forward = cv::normalize(target - eye);
    const cv::Vec3d up(0, 0, 1);
    const cv::Vec3d down = -cv::normalize(up - up.dot(forward) * forward);
    const cv::Vec3d right = down.cross(forward);
    Pose pose;
    pose.rotation = cv::Matx33d(right[0], right[1], right[2], down[0], down[1], down[2], forward[0], forward[1], forward[2]);
    pose.translation = -(pose.rotation * eye);
    return pose;
}

StereoCalibration demoStereoCalibration(cv::Size size) {
    StereoCalibration stereo;
    stereo.left = stereo.right = demoCalibration(size);
    stereo.translation = cv::Vec3d(-kDemoBaseline, 0, 0);  // the right camera's centre is at +x in the left's frame
    return stereo;
}

StereoImages renderDemoStereoFrame(uint64_t sequence, const StereoCalibration& calibration) {
    const Pose left = demoTruePose(sequence);
    // The right sensor's noise is its own: a seed no left frame uses.
    const uint64_t rightSeed = sequence + 1 + (uint64_t{1} << 62);
    return {renderDemoView(left, calibration.left, sequence + 1),
            renderDemoView(rightCameraFromWorld(calibration, left), calibration.right, rightSeed)};
}

std::unique_ptr<CaptureSource> openDemoCamera(cv::Size size) {
    if (size.width < 64 || size.height < 64) {
        throw CaptureError("demo:" + std::to_string(size.width) + "x" + std::to_string(size.height) +
                           ": the demo camera needs at least 64x64 pixels");
    }
    return std::make_unique<DemoCamera>(size);
}

}  // namespace phantom::track

namespace phantom::track {

std::unique_ptr<CaptureSource> openStereoDemoCamera(const StereoCalibration& calibration) {
    const int width = calibration.left.width, height = calibration.left.height;
    if (width < 64 || height < 64) {
        throw CaptureError("demo:" + std::to_string(width) + "x" + std::to_string(height) + ": the demo camera needs at least 64x64 pixels");
    }
    if (distorts(calibration.left) || distorts(calibration.right)) {
        throw CaptureError("the stereo demo camera renders no lens distortion, but the stereo calibration has D1 or D2 non-zero");
    }
    return std::make_unique<StereoDemoCamera>(calibration);
}

}  // namespace phantom::track
