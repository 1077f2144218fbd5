// Tag pose on synthetic photos of the real tag36h11 bit pattern (tests/data/apriltag/tag36h11),
// warped with known poses, blurred (sigma 0.8 px) and noised (sigma 2 grey levels), detected at
// full resolution without edge refinement: rotation within
// 0.5 degrees and translation within 1% of the distance, from frontal (the ambiguous case) to 75
// degrees of tilt and from 20 pixels to most of the frame. The choice between the two planar
// candidates starts, as in the tracker, from the previous pose predicted to this frame, so from a
// prior that is off by the prediction's measured error (docs/bench/tracking.md), turned towards the
// wrong candidate (the worst direction); a prior turned past half-way picks the wrong one, so the
// choice is the prior's. And the projection matrix against OpenCV's own projection.
#include "engine/track/camera_projection.h"
#include "engine/track/pose_velocity.h"
#include "engine/track/tag_pose.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <glm/vec4.hpp>

#include <cmath>
#include <numbers>

namespace phantom::track {
namespace {

const std::filesystem::path kData = PHANTOM_TEST_DATA;
constexpr double kTagSize = 0.1;
constexpr int kWidth = 640, kHeight = 480;

Calibration camera() {
    Calibration c;
    c.cameraMatrix = cv::Matx33d(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    c.width = kWidth;
    c.height = kHeight;
    return c;
}

cv::Matx33d rotationX(double degrees) {
    const double a = degrees * std::numbers::pi / 180;
    return {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)};
}

// The tag seen by the camera at `pose`: the 10 x 10 bit pattern (black square: texels 1..8) scaled
// up, warped by the plane's homography, on a light background, then blurred and noised.
cv::Mat photograph(const cv::Matx33d& r, const cv::Vec3d& t, unsigned seed) {
    cv::Mat pattern = cv::imread((kData / "apriltag" / "tag36h11" / "tag36_11_00000.png").string(), cv::IMREAD_GRAYSCALE);
    cv::Mat texture;
    cv::resize(pattern, texture, cv::Size(400, 400), 0, 0, cv::INTER_NEAREST);
    // The black square spans texels 40..359, whose outer edges lie at 39.5 and 359.5 with texel
    // centres at integers (warpPerspective's convention): its centre is 199.5.
    const double scale = kTagSize / 320.0;
    const cv::Matx33d textureToTag(scale, 0, -199.5 * scale, 0, -scale, 199.5 * scale, 0, 0, 1);
    const cv::Matx33d plane(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
    const cv::Matx33d homography = camera().cameraMatrix * plane * textureToTag;
    cv::Mat image(kHeight, kWidth, CV_8UC1, cv::Scalar(220));
    cv::warpPerspective(texture, image, cv::Mat(homography), image.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
    cv::GaussianBlur(image, image, cv::Size(0, 0), 0.8);
    cv::Mat noise(image.size(), CV_16SC1);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    cv::Mat noisy;
    image.convertTo(noisy, CV_16SC1);
    noisy += noise;
    noisy.convertTo(image, CV_8UC1);
    return image;
}

// The error of the pose the tracker's candidate choice starts from: the previous pose predicted to
// this frame by the tracked velocity. The largest p95 of the bench's prediction table on the demo
// camera (docs/bench/tracking.md, "Pose prediction": up to 6 frames old, smoothed or not; 0.43
// degrees and 4.75 mm), rounded up.
constexpr double kPriorErrorDegrees = 0.5;
constexpr double kPriorErrorMm = 5.0;

struct PoseError {
    double degrees;
    double relativeTranslation;
};

// The true pose turned by `degrees` towards `wrong` (about any axis when the two coincide) and
// moved by `mm` along the line of sight.
Pose priorOff(const Pose& truth, const Pose& wrong, double degrees, double mm) {
    cv::Vec3d axis = rotationVector(truth.rotation.t() * wrong.rotation);
    axis = cv::norm(axis) > 1e-9 ? axis / cv::norm(axis) : cv::Vec3d(0.6, 0.8, 0);
    Pose prior = truth;
    prior.rotation = truth.rotation * rotationFromVector(axis * (degrees * std::numbers::pi / 180));
    prior.translation += truth.translation * (1e-3 * mm / cv::norm(truth.translation));
    return prior;
}

struct Measurement {
    PoseError error;
    bool ambiguous;
    double separationDegrees;  // between the two planar candidates
};

// The tag at `tiltDegrees` and `pixels` wide, its pose chosen from a prior `priorDegrees` off the
// truth towards the wrong candidate. nullopt: the tag was not found.
std::optional<Measurement> measure(double tiltDegrees, double pixels, unsigned seed, double priorDegrees = kPriorErrorDegrees) {
    const cv::Matx33d r = rotationX(180 + tiltDegrees);  // the tag faces the camera: its z towards -z_camera
    const double distance = camera().fx() * kTagSize / pixels;
    const cv::Vec3d t(0.01, -0.005, distance);
    const cv::Mat image = photograph(r, t, seed);
    DetectorSettings settings;  // full resolution; apriltag's edge refinement biases corners here by ~0.3 px
    settings.decimate = 1.0f;
    settings.refineEdges = false;
    const std::vector<TagDetection> found = TagDetector(settings).detect(image);
    if (found.size() != 1 || found[0].id != 0) return std::nullopt;
    const Pose truth{r, t, 0};
    const TagPose candidates = estimateTagPose(found[0], camera(), {kTagSize, 1.0});
    const bool chosenIsRight = rotationAngle(candidates.chosen.rotation, r) <= rotationAngle(candidates.other.rotation, r);
    const Pose& wrong = chosenIsRight ? candidates.other : candidates.chosen;
    const TagPose pose = estimateTagPose(found[0], camera(), {kTagSize, 1.0}, priorOff(truth, wrong, priorDegrees, kPriorErrorMm));
    return Measurement{{rotationAngle(pose.chosen.rotation, r) * 180 / std::numbers::pi, cv::norm(pose.chosen.translation - t) / cv::norm(t)},
                       pose.ambiguous,
                       rotationAngle(candidates.chosen.rotation, candidates.other.rotation) * 180 / std::numbers::pi};
}

TEST(TagPose, TiltSweepFromFrontalToSeventyFiveDegrees) {
    for (double tilt : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0}) {
        const std::optional<Measurement> m = measure(tilt, 160, static_cast<unsigned>(tilt) + 1);
        ASSERT_TRUE(m.has_value()) << "tag not found at " << tilt << " degrees";
        std::printf("tilt %2.0f deg: rotation %.3f deg, translation %.3f%%, candidates %.2f deg apart%s\n", tilt, m->error.degrees,
                    100 * m->error.relativeTranslation, m->separationDegrees, m->ambiguous ? " (ambiguous)" : "");
        EXPECT_LT(m->error.degrees, 0.5) << tilt;
        EXPECT_LT(m->error.relativeTranslation, 0.01) << tilt;
    }
}

TEST(TagPose, SizeSweepFromTwentyPixelsToMostOfTheFrame) {
    // The tilt of a small tag is known only through its foreshortening: with corner noise sigma the
    // edge ratio is known to about sigma sqrt(2) / N, so at 30 degrees the tilt to about
    // 2 sqrt(2) sigma / N radians; for the ~0.25 px corners of this blurred, noisy image that is
    // about 40 degrees / N. Below 100 px no detector reaches 0.5 degrees: there the bound is
    // 100 degrees / N (2.5 times the estimate), and 0.5 degrees from 100 px up.
    for (double pixels : {20.0, 40.0, 100.0, 200.0, 380.0}) {
        const std::optional<Measurement> m = measure(30, pixels, static_cast<unsigned>(pixels));
        ASSERT_TRUE(m.has_value()) << "tag not found at " << pixels << " px";
        std::printf("size %3.0f px: rotation %.3f deg, translation %.3f%%\n", pixels, m->error.degrees, 100 * m->error.relativeTranslation);
        EXPECT_LT(m->error.degrees, pixels >= 100 ? 0.5 : 100.0 / pixels) << pixels;
        EXPECT_LT(m->error.relativeTranslation, 0.01) << pixels;
    }
}

TEST(TagPose, AFrontalViewIsFlaggedAmbiguousAndATiltedOneIsNot) {
    const std::optional<Measurement> frontal = measure(0, 160, 3), tilted = measure(45, 160, 4);
    ASSERT_TRUE(frontal.has_value());
    ASSERT_TRUE(tilted.has_value());
    EXPECT_TRUE(frontal->ambiguous);
    EXPECT_FALSE(tilted->ambiguous);
}

TEST(TagPose, APriorTurnedPastHalfWayPicksTheOtherCandidate) {
    // The choice is the prior's: at 30 degrees of tilt the candidates are far apart, and a prior
    // turned three quarters of the way towards the wrong one gets the wrong one.
    const std::optional<Measurement> right = measure(30, 160, 5);
    ASSERT_TRUE(right.has_value());
    ASSERT_GT(right->separationDegrees, 8 * kPriorErrorDegrees);
    const std::optional<Measurement> wrong = measure(30, 160, 5, 0.75 * right->separationDegrees);
    ASSERT_TRUE(wrong.has_value());
    EXPECT_LT(right->error.degrees, 0.5);
    EXPECT_GT(wrong->error.degrees, 0.5 * right->separationDegrees);
}

TEST(CameraProjection, LandsExactlyWhereOpenCvProjects) {
    const cv::Matx33d k(612.3, 0, 331.7, 0, 608.9, 244.2, 0, 0, 1);
    const glm::dmat4 projection = projectionFromIntrinsics(k, kWidth, kHeight, 0.05);
    const cv::Matx33d r = rotationX(200);
    const cv::Vec3d t(0.1, -0.2, 1.5);
    const glm::dmat4 view = viewFromPose(r, t);
    const std::array<cv::Point3d, 4> corners = tagCorners(kTagSize);
    std::vector<cv::Point2d> expected;
    cv::Mat rvec;
    cv::Rodrigues(cv::Mat(r), rvec);
    cv::projectPoints(std::vector<cv::Point3d>(corners.begin(), corners.end()), rvec, cv::Mat(t), cv::Mat(k), cv::noArray(), expected);
    for (size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec4 clip = projection * view * glm::dvec4(corners[i].x, corners[i].y, corners[i].z, 1.0);
        const double u = (clip.x / clip.w + 1) / 2 * kWidth - 0.5, v = (clip.y / clip.w + 1) / 2 * kHeight - 0.5;
        EXPECT_NEAR(u, expected[i].x, 1e-9);
        EXPECT_NEAR(v, expected[i].y, 1e-9);
        const double depth = clip.z / clip.w;
        EXPECT_GT(depth, 0.0);
        EXPECT_LT(depth, 1.0);
    }
    // The far plane is at infinity: a point at w = 0 (a direction) has depth 1.
    const glm::dvec4 direction = projection * glm::dvec4(0.1, 0.2, 1.0, 0.0);
    EXPECT_DOUBLE_EQ(direction.z / direction.w, 1.0);
}

}  // namespace
}  // namespace phantom::track
