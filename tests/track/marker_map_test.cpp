// Marker maps on synthetic photos of four real tag36h11 patterns (tests/data/apriltag/tag36h11) at
// known world poses, three on a table and one tilted on a stand, blurred (0.8 px) and noised (2
// grey levels): the one camera pose from all corners against the true pose, and against the pose
// each tag alone gives.
#include "engine/track/marker_map.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

namespace phantom::track {
namespace {

const std::filesystem::path kData = PHANTOM_TEST_DATA;
constexpr int kWidth = 640, kHeight = 480;
constexpr double kTagSize = 0.08;

Calibration camera() {
    Calibration c;
    c.cameraMatrix = cv::Matx33d(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    c.width = kWidth;
    c.height = kHeight;
    return c;
}

double radians(double degrees) { return degrees * std::numbers::pi / 180; }

cv::Matx33d rotationX(double degrees) {
    const double a = radians(degrees);
    return {1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)};
}

cv::Matx33d rotationZ(double degrees) {
    const double a = radians(degrees);
    return {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1};
}

// Camera-from-world of a camera at `eye` looking at `target`, the world's +z appearing up.
Pose lookAt(const cv::Vec3d& eye, const cv::Vec3d& target) {
    const cv::Vec3d z = cv::normalize(target - eye);
    const cv::Vec3d y = -cv::normalize(cv::Vec3d(0, 0, 1) - z[2] * z);
    const cv::Vec3d x = y.cross(z);
    Pose pose;
    pose.rotation = cv::Matx33d(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
    pose.translation = -(pose.rotation * eye);
    return pose;
}

std::vector<MappedTag> worldTags() {
    return {
        {0, kTagSize, Pose{cv::Matx33d::eye(), {-0.12, -0.09, 0}, 0}},
        {1, kTagSize, Pose{rotationZ(20), {0.12, -0.08, 0}, 0}},
        {2, kTagSize, Pose{rotationZ(-35), {-0.10, 0.10, 0}, 0}},
        {3, kTagSize, Pose{rotationX(40), {0.11, 0.10, 0.05}, 0}},  // on a stand, tilted towards the camera
    };
}

// Each tag's pattern (10 x 10 texels, black square 1..8) scaled up and warped by the homography of
// its plane in the camera, on a light background, then blurred and noised.
cv::Mat photograph(const std::vector<MappedTag>& tags, const Pose& cameraFromWorld, unsigned seed) {
    cv::Mat image(kHeight, kWidth, CV_8UC1, cv::Scalar(190));
    for (const MappedTag& tag : tags) {
        const cv::Mat pattern = cv::imread((kData / "apriltag" / "tag36h11" / cv::format("tag36_11_%05d.png", tag.id)).string(), cv::IMREAD_GRAYSCALE);
        EXPECT_FALSE(pattern.empty()) << tag.id;
        cv::Mat texture;
        cv::resize(pattern, texture, cv::Size(400, 400), 0, 0, cv::INTER_NEAREST);
        const double scale = tag.size / 320.0;
        const cv::Matx33d textureToTag(scale, 0, -199.5 * scale, 0, -scale, 199.5 * scale, 0, 0, 1);
        const cv::Matx33d r = cameraFromWorld.rotation * tag.worldFromTag.rotation;
        const cv::Vec3d t = cameraFromWorld.rotation * tag.worldFromTag.translation + cameraFromWorld.translation;
        const cv::Matx33d plane(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
        cv::warpPerspective(texture, image, cv::Mat(camera().cameraMatrix * plane * textureToTag), image.size(), cv::INTER_LINEAR,
                            cv::BORDER_TRANSPARENT);
    }
    cv::GaussianBlur(image, image, cv::Size(0, 0), 0.8);
    cv::Mat noise(image.size(), CV_16SC1), noisy;
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    image.convertTo(noisy, CV_16SC1);
    noisy += noise;
    noisy.convertTo(image, CV_8UC1);
    return image;
}

std::vector<TagDetection> detect(const cv::Mat& image) {
    DetectorSettings settings;
    settings.decimate = 1.0f;
    settings.refineEdges = false;
    return TagDetector(settings).detect(image);
}

struct PoseError {
    double degrees;
    double relativeTranslation;
};

// Compares camera positions in the world: what a virtual object's placement depends on.
PoseError error(const Pose& estimate, const Pose& truth) {
    const cv::Vec3d eye = inverse(estimate).translation, trueEye = inverse(truth).translation;
    return {rotationAngle(estimate.rotation, truth.rotation) * 180 / std::numbers::pi, cv::norm(eye - trueEye) / cv::norm(trueEye)};
}

TEST(MarkerMap, AllCornersTogetherBeatEveryTagAlone) {
    const std::vector<MappedTag> tags = worldTags();
    const MarkerMap map(tags);
    for (const cv::Vec3d& eye : {cv::Vec3d(0.05, -0.45, 0.45), cv::Vec3d(-0.3, -0.3, 0.5), cv::Vec3d(0.25, -0.35, 0.35)}) {
        const Pose truth = lookAt(eye, {0, 0, 0});
        const std::vector<TagDetection> found = detect(photograph(tags, truth, static_cast<unsigned>(eye[0] * 100 + 7)));
        const std::optional<CameraPose> pose = estimateCameraPose(found, map, camera(), std::nullopt);
        ASSERT_TRUE(pose.has_value());
        EXPECT_EQ(pose->idsUsed, (std::vector<int>{0, 1, 2, 3}));
        EXPECT_FALSE(pose->ambiguous);
        const PoseError all = error(pose->cameraFromWorld, truth);
        std::printf("eye (%.2f %.2f %.2f): all tags %.3f deg %.3f%%, rms %.3f px;", eye[0], eye[1], eye[2], all.degrees,
                    100 * all.relativeTranslation, pose->cameraFromWorld.reprojectionError);
        double bestDegrees = 1e9, bestTranslation = 1e9;
        for (const MappedTag& tag : tags) {
            // Each tag alone, helped by the true pose to pick its candidate.
            const std::optional<CameraPose> alone = estimateCameraPose(found, MarkerMap({tag}), camera(), truth);
            ASSERT_TRUE(alone.has_value()) << tag.id;
            const PoseError one = error(alone->cameraFromWorld, truth);
            std::printf(" tag %d %.3f deg %.3f%%", tag.id, one.degrees, 100 * one.relativeTranslation);
            bestDegrees = std::min(bestDegrees, one.degrees);
            bestTranslation = std::min(bestTranslation, one.relativeTranslation);
        }
        std::printf("\n");
        EXPECT_LE(all.degrees, bestDegrees);
        EXPECT_LE(all.relativeTranslation, bestTranslation);
        EXPECT_LT(all.degrees, 0.25);
        EXPECT_LT(all.relativeTranslation, 0.005);
        EXPECT_LT(pose->cameraFromWorld.reprojectionError, 0.5);
    }
}

TEST(MarkerMap, CornersProjectedThroughADistortingLensGiveTheExactPose) {
    // Detections made by OpenCV's own projection with radial and tangential distortion: the pose
    // must undo the distortion, not just fit it approximately.
    Calibration lens = camera();
    lens.distortion = {-0.28, 0.09, 0.001, -0.0015, 0.0};
    const std::vector<MappedTag> tags = worldTags();
    const Pose truth = lookAt({-0.2, -0.4, 0.4}, {0.02, 0.01, 0});
    cv::Mat rvec;
    cv::Rodrigues(cv::Mat(truth.rotation), rvec);
    std::vector<TagDetection> detections;
    for (const MappedTag& tag : tags) {
        std::vector<cv::Point3d> world;
        for (const cv::Point3d& c : tagCorners(tag.size)) {
            const cv::Vec3d w = tag.worldFromTag.rotation * cv::Vec3d(c.x, c.y, c.z) + tag.worldFromTag.translation;
            world.emplace_back(w[0], w[1], w[2]);
        }
        std::vector<cv::Point2d> image;
        cv::projectPoints(world, rvec, cv::Mat(truth.translation), cv::Mat(lens.cameraMatrix), cv::Mat(lens.distortion, true), image);
        TagDetection detection;
        detection.id = tag.id;
        std::copy(image.begin(), image.end(), detection.corners.begin());
        detections.push_back(detection);
    }
    for (const std::vector<MappedTag>& map : {tags, std::vector<MappedTag>{tags[3]}}) {
        const std::optional<CameraPose> pose = estimateCameraPose(detections, MarkerMap(map), lens, std::nullopt);
        ASSERT_TRUE(pose.has_value());
        EXPECT_EQ(pose->idsUsed.size(), map.size());
        EXPECT_LT(rotationAngle(pose->cameraFromWorld.rotation, truth.rotation), 1e-6);
        EXPECT_LT(cv::norm(pose->cameraFromWorld.translation - truth.translation), 1e-6);
        EXPECT_LT(pose->cameraFromWorld.reprojectionError, 1e-4);
    }
}

TEST(MarkerMap, UnmappedIdsAreIgnoredAndNoMappedTagGivesNoPose) {
    std::vector<MappedTag> tags = worldTags();
    const Pose truth = lookAt({0.05, -0.45, 0.45}, {0, 0, 0});
    const std::vector<TagDetection> found = detect(photograph(tags, truth, 11));
    ASSERT_EQ(found.size(), 4u);
    const MarkerMap someTags({tags[1], tags[3]});
    const std::optional<CameraPose> pose = estimateCameraPose(found, someTags, camera(), std::nullopt);
    ASSERT_TRUE(pose.has_value());
    EXPECT_EQ(pose->idsUsed, (std::vector<int>{1, 3}));
    EXPECT_LT(error(pose->cameraFromWorld, truth).degrees, 0.5);
    EXPECT_FALSE(estimateCameraPose(found, MarkerMap::singleTag(7, kTagSize), camera(), std::nullopt).has_value());
}

TEST(MarkerMap, OneTagAtTheOriginIsTheOneMarkerCase) {
    // A frontal view: both planar candidates fit, so the pose is flagged ambiguous and the previous
    // pose picks the candidate.
    const MappedTag tag{0, 0.1, Pose{}};
    const Pose truth{rotationX(180), {0.01, -0.005, 0.45}, 0};  // 133 px
    const std::vector<TagDetection> found = detect(photograph({tag}, truth, 5));
    ASSERT_EQ(found.size(), 1u);
    const std::optional<CameraPose> pose = estimateCameraPose(found, MarkerMap::singleTag(0, 0.1), camera(), truth);
    ASSERT_TRUE(pose.has_value());
    EXPECT_TRUE(pose->ambiguous);
    EXPECT_LT(error(pose->cameraFromWorld, truth).degrees, 0.5);
    EXPECT_LT(cv::norm(pose->cameraFromWorld.translation - truth.translation) / cv::norm(truth.translation), 0.01);

    const Pose tilted{rotationX(180 + 40), {0.01, -0.005, 0.3}, 0};  // 200 px
    const std::optional<CameraPose> clear = estimateCameraPose(detect(photograph({tag}, tilted, 6)), MarkerMap::singleTag(0, 0.1), camera(), std::nullopt);
    ASSERT_TRUE(clear.has_value());
    EXPECT_FALSE(clear->ambiguous);
    EXPECT_LT(error(clear->cameraFromWorld, tilted).degrees, 0.5);
}

TEST(MarkerMap, RejectsDuplicateIdsEmptyMapsAndBadSizes) {
    std::vector<MappedTag> tags = worldTags();
    tags.push_back(tags[2]);
    try {
        MarkerMap map(tags);
        ADD_FAILURE() << "no error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("tag id 2 appears more than once"), std::string::npos) << e.what();
    }
    EXPECT_THROW(MarkerMap(std::vector<MappedTag>{}), std::invalid_argument);
    EXPECT_THROW(MarkerMap::singleTag(0, 0.0), std::invalid_argument);
}

TEST(MarkerMap, ComposeAndInverseAreRigidTransforms) {
    const Pose a{rotationX(30) * rotationZ(50), {0.1, 0.2, 0.3}, 0};
    const Pose identity = compose(a, inverse(a));
    EXPECT_LT(cv::norm(identity.rotation - cv::Matx33d::eye()), 1e-12);
    EXPECT_LT(cv::norm(identity.translation), 1e-12);
    const cv::Vec3d p(0.4, -0.5, 0.6);
    const Pose b{rotationZ(-20), {-0.3, 0.0, 0.9}, 0};
    const Pose ab = compose(a, b);
    EXPECT_LT(cv::norm(ab.rotation * p + ab.translation - (a.rotation * (b.rotation * p + b.translation) + a.translation)), 1e-12);
}

}  // namespace
}  // namespace phantom::track
