// The tracking speed/accuracy table (issue 3, bench): AprilTag detection plus pose per frame on
// synthetic sequences of a moving tag (libapriltag's tag36h11 bits warped with known poses, blurred
// 0.8 px and noised 2 grey levels, as in tests/track/pose_test.cpp) at 640x480 and 1280x720 for
// decimation 1, 2 and 4: median time, detection rate, corner error against the true projected
// corners, pose error against the true pose. Then the One-Euro filter's added latency (lag of the
// filtered translation behind a constant-velocity truth) and its jitter reduction on a still pose.
// Then the pose prediction (render_pose.h) on the demo camera against its true poses: a pose
// tracked h frames before the image it is drawn on, predicted by the tracked velocity or not.
// Prints markdown to stdout. Usage: phantom_tracking_bench [FRAMES]   (default 90 per sequence)
#include "engine/track/demo_camera.h"
#include "engine/track/pose_filter.h"
#include "engine/track/render_pose.h"
#include "engine/track/synthetic_tag.h"
#include "engine/track/tag_detector.h"
#include "engine/track/tag_pose.h"
#include "engine/track/tracker.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace phantom::track;

namespace {

constexpr double kTagSize = 0.1;
constexpr double kFps = 60.0;

double radians(double degrees) { return degrees * std::numbers::pi / 180; }

cv::Matx33d rotation(double tiltDegrees, double spinDegrees) {
    const double a = radians(180 + tiltDegrees), s = radians(spinDegrees);
    const cv::Matx33d tilt(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a));
    const cv::Matx33d spin(std::cos(s), -std::sin(s), 0, std::sin(s), std::cos(s), 0, 0, 0, 1);
    return tilt * spin;
}

Calibration cameraFor(cv::Size size) {
    Calibration c;
    // The same vertical field of view at both sizes (the sequence is framed for the height).
    const double focal = 1.2 * size.height;
    c.cameraMatrix = cv::Matx33d(focal, 0, (size.width - 1) / 2.0, 0, focal, (size.height - 1) / 2.0, 0, 0, 1);
    c.distortion = {0, 0, 0, 0, 0};
    c.width = size.width;
    c.height = size.height;
    return c;
}

// Frame i of the moving-tag sequence: the tag sweeps across the view, from 0.25 to 0.85 m away,
// tilted 10 to 60 degrees and spinning, so its image runs from about 70 to 230 px tall at 480 lines.
Pose truePose(int i, int frames) {
    const double phase = static_cast<double>(i) / frames;
    const double twoPi = 2 * std::numbers::pi;
    const double distance = 0.55 - 0.3 * std::cos(twoPi * phase);
    const double tilt = 35 - 25 * std::cos(2 * twoPi * phase);
    Pose pose;
    pose.rotation = rotation(tilt, 90 * std::sin(twoPi * phase));
    pose.translation = cv::Vec3d(0.25 * distance * std::sin(twoPi * phase), 0.15 * distance * std::sin(2 * twoPi * phase), distance);
    return pose;
}

cv::Mat photograph(const cv::Mat& pattern, const Pose& pose, const Calibration& calibration, unsigned seed) {
    cv::Mat image(calibration.height, calibration.width, CV_8UC1, cv::Scalar(220));
    drawTag(image, pattern, kTagSize, pose, calibration);
    cv::GaussianBlur(image, image, cv::Size(0, 0), 0.8);
    cv::Mat noise(image.size(), CV_16SC1), noisy;
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    image.convertTo(noisy, CV_16SC1);
    noisy += noise;
    noisy.convertTo(image, CV_8UC1);
    return image;
}

double median(std::vector<double> values) {
    if (values.empty()) return NAN;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

double mean(const std::vector<double>& values) {
    double sum = 0;
    for (double v : values) sum += v;
    return values.empty() ? NAN : sum / static_cast<double>(values.size());
}

double maximum(const std::vector<double>& values) { return values.empty() ? NAN : *std::max_element(values.begin(), values.end()); }

void detectionTable(int frames) {
    std::printf("## Detection + pose per frame\n\n");
    std::printf("%d frames per sequence: a tag of 0.1 m moving from 0.25 to 0.85 m, tilted 10-60 degrees, blur 0.8 px, noise 2 grey "
                "levels; fx = fy = 1.2 x height; libapriltag defaults otherwise (edge refinement on, sigma 0, sharpening 0.25), 1 thread. "
                "Pose: IPPE_SQUARE, the candidate closer to the previous frame's.\n\n",
                frames);
    std::printf("| size | decimate | median ms/frame | detection rate | corner error mean px | corner error max px | rotation error "
                "median deg | rotation error max deg | translation error median %% | translation error max %% |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    const cv::Mat pattern = tag36h11Pattern(0);
    for (const cv::Size size : {cv::Size(640, 480), cv::Size(1280, 720)}) {
        const Calibration calibration = cameraFor(size);
        std::vector<cv::Mat> images;
        for (int i = 0; i < frames; ++i) images.push_back(photograph(pattern, truePose(i, frames), calibration, static_cast<unsigned>(i + 1)));
        for (const float decimate : {1.0f, 2.0f, 4.0f}) {
            DetectorSettings settings;
            settings.decimate = decimate;
            const TagDetector detector(settings);
            std::vector<double> times, cornerErrors, rotationErrors, translationErrors;
            int detected = 0;
            std::optional<Pose> previous;
            for (int i = 0; i < frames; ++i) {
                const auto start = std::chrono::steady_clock::now();
                const std::vector<TagDetection> found = detector.detect(images[static_cast<size_t>(i)]);
                std::optional<TagPose> pose;
                if (found.size() == 1 && found[0].id == 0) pose = estimateTagPose(found[0], calibration, {kTagSize, 1.0}, previous);
                times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
                if (!pose) {
                    previous.reset();
                    continue;
                }
                ++detected;
                previous = pose->chosen;
                const Pose truth = truePose(i, frames);
                const std::array<cv::Point2d, 4> corners = projectTagCorners(kTagSize, truth, calibration);
                for (size_t k = 0; k < corners.size(); ++k) cornerErrors.push_back(cv::norm(found[0].corners[k] - corners[k]));
                rotationErrors.push_back(rotationAngle(pose->chosen.rotation, truth.rotation) * 180 / std::numbers::pi);
                translationErrors.push_back(100 * cv::norm(pose->chosen.translation - truth.translation) / cv::norm(truth.translation));
            }
            std::printf("| %dx%d | %.0f | %.2f | %d/%d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", size.width, size.height, decimate,
                        median(times), detected, frames, mean(cornerErrors), maximum(cornerErrors), median(rotationErrors),
                        maximum(rotationErrors), median(translationErrors), maximum(translationErrors));
        }
    }
    std::printf("\n");
}

double stddev(const std::vector<double>& values) {
    const double m = mean(values);
    double sum = 0;
    for (double v : values) sum += (v - m) * (v - m);
    return std::sqrt(sum / static_cast<double>(values.size()));
}

void smoothingTable() {
    constexpr double kSpeed = 0.2;  // m/s
    constexpr double kNoise = 0.001;  // m, per axis
    constexpr int kSamples = 60 * 60;
    constexpr int kSettle = 5 * 60;
    std::printf("## One-Euro smoothing: added latency and jitter\n\n");
    std::printf("Translation x at %.0f Hz, derivative cutoff 1 Hz. Lag: how far the filtered value trails a truth moving at %.1f m/s "
                "(mean of (truth - filtered) / speed over %d s after %d s of settling), without and with %.0f mm of white noise on the "
                "input; for beta = 0 the filter is a first-order low-pass whose lag is 1 / (2 pi minCutoff). Jitter: standard deviation of "
                "the filtered value of a still pose with %.0f mm of noise, against the input's.\n\n",
                kFps, kSpeed, (kSamples - kSettle) / 60, kSettle / 60, kNoise * 1e3, kNoise * 1e3);
    std::printf("| minCutoff Hz | beta | lag ms (clean ramp) | lag ms (noisy ramp) | low-pass lag ms | still jitter mm (input %.2f) | jitter reduction |\n",
                kNoise * 1e3);
    std::printf("|---|---|---|---|---|---|---|\n");
    const std::pair<double, double> settings[] = {{0.5, 0}, {1, 0}, {2, 0}, {5, 0}, {0.5, 5}, {1, 5}, {1, 20}, {0.5, 50}};
    for (const auto& [minCutoff, beta] : settings) {
        const OneEuroSettings s{true, minCutoff, beta, 1.0};
        auto lag = [&](double noise) {
            OneEuroFilter filter(s);
            std::mt19937 random(1);
            std::normal_distribution<double> jitter(0.0, noise > 0 ? noise : 1.0);
            std::vector<double> lags;
            for (int i = 0; i < kSamples; ++i) {
                const double t = i / kFps, truth = kSpeed * t;
                const double out = filter.filter(truth + (noise > 0 ? jitter(random) : 0.0), t);
                if (i >= kSettle) lags.push_back((truth - out) / kSpeed);
            }
            return 1e3 * mean(lags);
        };
        OneEuroFilter still(s);
        std::mt19937 random(2);
        std::normal_distribution<double> jitter(0.0, kNoise);
        std::vector<double> in, out;
        for (int i = 0; i < kSamples; ++i) {
            const double x = jitter(random);
            const double y = still.filter(x, i / kFps);
            if (i < kSettle) continue;
            in.push_back(x);
            out.push_back(y);
        }
        std::printf("| %.1f | %.0f | %.1f | %.1f | %.1f | %.3f | %.1fx |\n", minCutoff, beta, lag(0), lag(kNoise),
                    1e3 / (2 * std::numbers::pi * minCutoff), 1e3 * stddev(out), stddev(in) / stddev(out));
    }
    std::printf("\n");
}

double percentileOf(std::vector<double> values, double fraction) {
    if (values.empty()) return NAN;
    std::sort(values.begin(), values.end());
    const double position = fraction * static_cast<double>(values.size() - 1);
    const auto below = static_cast<size_t>(std::floor(position));
    const size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

struct PredictionErrors {
    std::vector<double> heldMm, heldDeg, predictedMm, predictedDeg;
};

// The camera's position in the world (mm): what a pose error moves the virtual content by, at the
// camera, independent of how the rotation error is split into the translation.
double positionErrorMm(const Pose& a, const Pose& b) { return 1e3 * cv::norm(a.rotation.t() * a.translation - b.rotation.t() * b.translation); }
double degreesBetween(const Pose& a, const Pose& b) { return rotationAngle(a.rotation, b.rotation) * 180 / std::numbers::pi; }

// Demo frames 0, h, 2h, ... tracked (tracking at 1/h of the frame rate), each result drawn on the
// image h frames newer: the largest age a pose has when tracking takes h frame times.
PredictionErrors predictDemo(const std::vector<cv::Mat>& frames, const TrackerSettings& settings, uint64_t h, uint64_t settle) {
    const cv::Size size = frames.front().size();
    Tracker tracker(settings, MarkerMap::singleTag(kDemoTagId, kDemoTagSize), demoCalibration(size));
    PredictionErrors errors;
    for (uint64_t k = 0; k + h < frames.size(); k += std::max<uint64_t>(h, 1)) {
        TrackedFrame tracked;
        tracked.sequence = k;
        tracked.seconds = static_cast<double>(k) / kDemoFps;
        tracked.result = tracker.track(frames[k], tracked.seconds);
        if (k < settle || !tracked.result.cameraFromWorld) continue;
        const RenderPose pose = renderPose(&tracked, {cv::Mat(), k + h, static_cast<double>(k + h) / kDemoFps, {}});
        const Pose truth = demoTruePose(k + h);
        errors.heldMm.push_back(positionErrorMm(*tracked.result.cameraFromWorld, truth));
        errors.heldDeg.push_back(degreesBetween(*tracked.result.cameraFromWorld, truth));
        errors.predictedMm.push_back(positionErrorMm(*pose.cameraFromWorld, truth));
        errors.predictedDeg.push_back(degreesBetween(*pose.cameraFromWorld, truth));
    }
    return errors;
}

void predictionTable(int seconds) {
    constexpr uint64_t kSettle = 30;  // 1 s for the velocity to settle
    const cv::Size size(640, 480);
    const auto frameCount = static_cast<uint64_t>(seconds * kDemoFps) + kSettle;
    std::vector<cv::Mat> frames;
    for (uint64_t k = 0; k < frameCount + 8; ++k) frames.push_back(renderDemoFrame(k, size));
    TrackerSettings demo;  // apps/phantom-hmd/scenes/demo.json
    demo.detector.decimate = 2.0f;
    demo.detector.refineEdges = true;
    demo.smoothing = {true, 1.0, 20.0, 1.0};
    TrackerSettings raw = demo;
    raw.smoothing.enabled = false;
    std::printf("## Pose prediction on the demo camera\n\n");
    std::printf("The demo camera (engine/track/demo_camera.h: a slow orbit of its tag, 30 fps) at %dx%d, %d s after 1 s of settling, "
                "tracked with the demo scene's settings (decimate 2, edge refinement; One-Euro smoothing min cutoff 1 Hz, beta 20, or "
                "none). Every h-th frame is tracked and its pose drawn on the image h frames newer (tracking at 1/h of the frame "
                "rate, the pose's largest age then), against that image's true pose: held (the tracked pose as it is) or predicted "
                "(moved on by the tracked velocity, low-passed at %.1f Hz, to the image's capture time: render_pose.h). Position: the "
                "camera's position in the world, mm; rotation: degrees. h = 0 is the tracking's own error.\n\n",
                size.width, size.height, seconds, kDefaultVelocityCutoffHz);
    std::printf("| smoothing | h (frames) | position held median / p95 mm | position predicted median / p95 mm | rotation held median / "
                "p95 deg | rotation predicted median / p95 deg |\n|---|---|---|---|---|---|\n");
    for (const auto& [name, settings] : {std::pair{"One-Euro 1 Hz, beta 20", demo}, std::pair{"none", raw}}) {
        for (const uint64_t h : {0, 1, 2, 3, 4, 6}) {
            const PredictionErrors e = predictDemo(frames, settings, h, kSettle);
            std::printf("| %s | %lu | %.2f / %.2f | %.2f / %.2f | %.3f / %.3f | %.3f / %.3f |\n", name, static_cast<unsigned long>(h),
                        percentileOf(e.heldMm, 0.5), percentileOf(e.heldMm, 0.95), percentileOf(e.predictedMm, 0.5),
                        percentileOf(e.predictedMm, 0.95), percentileOf(e.heldDeg, 0.5), percentileOf(e.heldDeg, 0.95),
                        percentileOf(e.predictedDeg, 0.5), percentileOf(e.predictedDeg, 0.95));
        }
    }
    std::printf("\nThe velocity's low-pass, h = 3, One-Euro smoothing as above:\n\n| velocity cutoff Hz | position predicted median / p95 mm "
                "| rotation predicted median / p95 deg |\n|---|---|---|\n");
    for (const double cutoff : {0.5, 1.0, 2.0, 4.0, 8.0}) {
        TrackerSettings settings = demo;
        settings.velocityCutoffHz = cutoff;
        const PredictionErrors e = predictDemo(frames, settings, 3, kSettle);
        std::printf("| %.1f | %.2f / %.2f | %.3f / %.3f |\n", cutoff, percentileOf(e.predictedMm, 0.5), percentileOf(e.predictedMm, 0.95),
                    percentileOf(e.predictedDeg, 0.5), percentileOf(e.predictedDeg, 0.95));
    }
    std::printf("\n");
}

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    }
    return "unknown CPU";
}

}  // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::atoi(argv[1]) : 90;
    if (frames < 1) {
        std::fprintf(stderr, "phantom_tracking_bench: FRAMES must be a positive number, got '%s'\n", argv[1]);
        return 2;
    }
    std::printf("# Tracking: speed and accuracy\n\nMeasured on %s, by `phantom_tracking_bench %d` (Release).\n\n", cpuModel().c_str(), frames);
    detectionTable(frames);
    smoothingTable();
    predictionTable(20);
    return 0;
}
