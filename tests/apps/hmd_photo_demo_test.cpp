// The photo demo (apps/phantom-hmd/scenes/photo_demo.json) on the real duckietown photo, on
// lavapipe under validation: the bunny lands where tag 144's pose, estimated here by OpenCV from
// the detected corners, projects it; its shadow darkens the real table on the side away from the
// probe's dominant light; the photo outside the receiver passes through within one 8-bit level.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using phantom::testing::freshDirectory;
using phantom::testing::runProgram;

const fs::path kData = PHANTOM_TEST_DATA;
const fs::path kScenes = PHANTOM_SCENES_DIR;
const fs::path kPhoto = kData / "apriltag" / "duckietown" / "test_image_multiple_01.png";

// The MANIFEST's intrinsics of the photo (undistorted: no distortion).
const cv::Matx33d kCameraMatrix(338.5633, 0, 336.4550, 0, 338.9393, 230.4870, 0, 0, 1);
constexpr double kTagSize = 0.065;
constexpr int kTagId = 144;

// photo_demo.json's placement of the bunny and the receiver in tag 144's frame: scaled by 0.5,
// rotated +90 degrees about x (mesh y up becomes tag z), moved by (0.0084, 0, -0.01665).
cv::Point3d placed(const cv::Point3d& mesh) {
    const cv::Point3d scaled = 0.5 * mesh;
    return {scaled.x + 0.0084, -scaled.z, scaled.y - 0.01665};
}

std::vector<cv::Point3d> meshVertices(const fs::path& obj) {
    std::vector<cv::Point3d> vertices;
    std::ifstream in(obj);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("v ", 0) != 0) continue;
        double x, y, z;
        std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z);
        vertices.push_back(placed({x, y, z}));
    }
    return vertices;
}

struct TagPose {
    cv::Vec3d rvec, tvec;
};

// A tag's pose from its detected corners by OpenCV's IPPE_SQUARE, independent of the project's pose
// code. phantom-trace gives the corners in apriltag's order, which in the tag frame (x right, y up)
// runs (-,-), (+,-), (+,+), (-,+); IPPE_SQUARE wants (-,+), (+,+), (+,-), (-,-).
TagPose detectedPose(const fs::path& dir, int id) {
    const auto detect = runProgram(PHANTOM_TRACE_PATH,
                                   "detect --image '" + kPhoto.string() +
                                       "' --fx 338.5633 --fy 338.9393 --cx 336.4550 --cy 230.4870 --tag-size 0.065 --decimate 1",
                                   dir);
    EXPECT_EQ(detect.exitCode, 0) << detect.output;
    const json detections = json::parse(detect.output)["detections"];
    for (const json& tag : detections) {
        if (tag["id"] != id) continue;
        std::vector<cv::Point2d> corners;
        for (int i : {3, 2, 1, 0}) corners.emplace_back(tag["corners"][i][0], tag["corners"][i][1]);
        const double h = kTagSize / 2;
        const std::vector<cv::Point3d> square{{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
        TagPose pose;
        EXPECT_TRUE(cv::solvePnP(square, corners, cv::Mat(kCameraMatrix), cv::noArray(), pose.rvec, pose.tvec, false,
                                 cv::SOLVEPNP_IPPE_SQUARE));
        return pose;
    }
    ADD_FAILURE() << "tag " << id << " not detected: " << detect.output;
    return {};
}

// A tag's z axis (out of its face) in the camera frame.
cv::Vec3d tagNormal(const TagPose& pose) {
    cv::Matx33d rotation;
    cv::Rodrigues(pose.rvec, rotation);
    return {rotation(0, 2), rotation(1, 2), rotation(2, 2)};
}

std::vector<cv::Point2d> project(const std::vector<cv::Point3d>& points, const TagPose& pose) {
    std::vector<cv::Point2d> pixels;
    cv::projectPoints(points, pose.rvec, pose.tvec, cv::Mat(kCameraMatrix), cv::noArray(), pixels);
    return pixels;
}

// The probe's dominant light in the tag's frame: the luminance-weighted mean direction over the
// lat-long (OpenEXR's mapping: row 0 is +y, column 0 is longitude +pi, (0, 0) is +z), turned by
// the scene's probe rotation (axis and degrees, through Rodrigues' formula).
cv::Vec3d dominantLight(const fs::path& hdr, const json& rotation) {
    const cv::Mat probe = cv::imread(hdr.string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_COLOR);
    EXPECT_EQ(probe.type(), CV_32FC3) << hdr;
    cv::Vec3d sum(0, 0, 0);
    for (int row = 0; row < probe.rows; ++row) {
        const double latitude = std::numbers::pi / 2 - std::numbers::pi * (row + 0.5) / probe.rows;
        for (int column = 0; column < probe.cols; ++column) {
            const double longitude = std::numbers::pi - 2 * std::numbers::pi * (column + 0.5) / probe.cols;
            const cv::Vec3f bgr = probe.at<cv::Vec3f>(row, column);
            const double luminance = 0.0722 * bgr[0] + 0.7152 * bgr[1] + 0.2126 * bgr[2];
            const cv::Vec3d direction(std::sin(longitude) * std::cos(latitude), std::sin(latitude),
                                      std::cos(longitude) * std::cos(latitude));
            sum += luminance * std::cos(latitude) * direction;
        }
    }
    const cv::Vec3d axis = cv::normalize(cv::Vec3d(rotation["axis"][0], rotation["axis"][1], rotation["axis"][2]));
    cv::Matx33d turn;
    cv::Rodrigues(axis * (static_cast<double>(rotation["degrees"]) * std::numbers::pi / 180), turn);
    return cv::normalize(turn * sum);
}

cv::Mat filledPolygon(const std::vector<cv::Point2d>& polygon, cv::Size size) {
    std::vector<cv::Point> points;
    for (const cv::Point2d& p : polygon) points.emplace_back(cvRound(p.x), cvRound(p.y));
    cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
    std::vector<cv::Point> hull;
    cv::convexHull(points, hull);
    cv::fillConvexPoly(mask, hull, cv::Scalar(255));
    return mask;
}

// Per pixel, the largest channel difference between two BGR images.
cv::Mat channelDifference(const cv::Mat& a, const cv::Mat& b) {
    cv::Mat difference;
    cv::absdiff(a, b, difference);
    std::vector<cv::Mat> channels;
    cv::split(difference, channels);
    return cv::max(channels[0], cv::max(channels[1], channels[2]));
}

// The photo demo's scene in `dir` with its files beside it, baked there at a low sample count;
// `receivers` false leaves the shadow out, so that the only pixels changed are the bunny's.
fs::path photoScene(const fs::path& dir, bool receivers) {
    for (const fs::path& file : {kScenes / "duckietown_camera.yml", kScenes / "table.obj", kData / "meshes" / "probulator_bunny.obj",
                                 kData / "hdr" / "probulator_uffizi.hdr"}) {
        fs::copy_file(file, dir / file.filename(), fs::copy_options::overwrite_existing);
    }
    std::ifstream in(kScenes / "photo_demo.json");
    json scene = json::parse(in);
    scene["input"] = kPhoto.string();
    scene["probe"]["file"] = "probulator_uffizi.hdr";
    scene["objects"][0]["mesh"] = "probulator_bunny.obj";
    scene["objects"][0]["bake"] = "bunny.bake";
    scene["receivers"][0]["bake"] = "table.bake";
    if (!receivers) scene["receivers"] = json::array();
    std::ofstream(dir / "scene.json") << scene.dump(2);
    const std::string common = " --order 3 --samples 64 --seed 1 --quiet";
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "probulator_bunny.obj --out bunny.bake" + common, dir).exitCode, 0);
    if (receivers) {
        EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "probulator_bunny.obj --receiver table.obj --out table.bake" + common, dir).exitCode, 0);
    }
    return dir / "scene.json";
}

cv::Mat runOnPhoto(const fs::path& dir) {
    const auto run = runProgram(PHANTOM_HMD_PATH,
                                "--device llvmpipe --validate --scene scene.json --input '" + kPhoto.string() + "' --frames 2",
                                dir);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("tracked 2"), std::string::npos) << run.output;
    const cv::Mat output = cv::imread((dir / "phantom-out" / "frame.png").string(), cv::IMREAD_COLOR);
    EXPECT_FALSE(output.empty()) << run.output;
    return output;
}

TEST(PhotoDemo, TheBunnyLiesWhereTheDetectedTagPoseProjectsIt) {
    const fs::path dir = freshDirectory("photo-demo-bunny");
    photoScene(dir, false);
    const cv::Mat photo = cv::imread(kPhoto.string(), cv::IMREAD_COLOR);
    const cv::Mat output = runOnPhoto(dir);
    ASSERT_EQ(output.size(), photo.size());

    const TagPose pose = detectedPose(dir, kTagId);
    // The pose is sane: tag 144, 0.69 m away, faces the camera and lies within 10 degrees of the plane
    // of tag 198, a sign lying flat on the same table, so the bunny stands upright on the table.
    EXPECT_NEAR(cv::norm(pose.tvec), 0.69, 0.03);
    EXPECT_LT(tagNormal(pose)[2], -0.3);
    EXPECT_GT(tagNormal(pose).dot(tagNormal(detectedPose(dir, 198))), std::cos(10 * std::numbers::pi / 180));
    const std::vector<cv::Point3d> bunny = meshVertices(dir / "probulator_bunny.obj");
    ASSERT_EQ(bunny.size(), 2503u);
    // The mesh's bounds in the tag frame, their eight corners projected: everything the renderer
    // draws lies inside their image rectangle.
    cv::Point3d low = bunny[0], high = bunny[0];
    for (const cv::Point3d& v : bunny) {
        low = {std::min(low.x, v.x), std::min(low.y, v.y), std::min(low.z, v.z)};
        high = {std::max(high.x, v.x), std::max(high.y, v.y), std::max(high.z, v.z)};
    }
    std::vector<cv::Point3d> box;
    for (double x : {low.x, high.x}) {
        for (double y : {low.y, high.y}) {
            for (double z : {low.z, high.z}) box.emplace_back(x, y, z);
        }
    }
    std::vector<cv::Point2f> boxPixels;
    for (const cv::Point2d& p : project(box, pose)) boxPixels.emplace_back(p);
    const cv::Rect bounds = cv::boundingRect(boxPixels);

    const cv::Mat changed = channelDifference(output, photo) > 1;
    cv::Mat boundsMask(photo.size(), CV_8UC1, cv::Scalar(0));
    cv::rectangle(boundsMask, bounds, cv::Scalar(255), cv::FILLED);
    cv::dilate(boundsMask, boundsMask, cv::Mat(), {-1, -1}, 2);
    EXPECT_EQ(cv::countNonZero(changed & ~boundsMask), 0) << "pixels changed outside the bunny's projected bounds " << bounds;

    // The drawn pixels span the bunny's silhouette: the bounding rectangle of the changed pixels is
    // that of the projected vertices, within 2 px on each side (the pose's corner noise).
    std::vector<cv::Point2f> vertexPixels;
    for (const cv::Point2d& p : project(bunny, pose)) vertexPixels.emplace_back(p);
    const cv::Rect silhouette = cv::boundingRect(vertexPixels);
    std::vector<cv::Point> changedPixels;
    cv::findNonZero(changed, changedPixels);
    ASSERT_GT(changedPixels.size(), 500u);
    const cv::Rect drawn = cv::boundingRect(changedPixels);
    EXPECT_NEAR(drawn.x, silhouette.x, 2) << drawn << " against " << silhouette;
    EXPECT_NEAR(drawn.y, silhouette.y, 2) << drawn << " against " << silhouette;
    EXPECT_NEAR(drawn.br().x, silhouette.br().x, 2) << drawn << " against " << silhouette;
    EXPECT_NEAR(drawn.br().y, silhouette.br().y, 2) << drawn << " against " << silhouette;
}

TEST(PhotoDemo, TheShadowFallsAwayFromTheProbesLightAndTheRestPassesThrough) {
    const fs::path bunnyOnly = freshDirectory("photo-demo-no-shadow");
    photoScene(bunnyOnly, false);
    const cv::Mat bunnyPixels = channelDifference(runOnPhoto(bunnyOnly), cv::imread(kPhoto.string(), cv::IMREAD_COLOR)) > 1;

    const fs::path dir = freshDirectory("photo-demo-shadow");
    photoScene(dir, true);
    const cv::Mat photo = cv::imread(kPhoto.string(), cv::IMREAD_COLOR);
    const cv::Mat output = runOnPhoto(dir);
    ASSERT_EQ(output.size(), photo.size());
    const TagPose pose = detectedPose(dir, kTagId);

    // Away from the receiver (the 0.25 m square phantom around the bunny: the sky the bunny hides
    // dims all of it a little) the camera image only went through sRGB decode, half float and encode.
    std::vector<cv::Point3d> receiverCorners;
    for (double x : {-0.25, 0.25}) {
        for (double z : {-0.25, 0.25}) receiverCorners.push_back(placed({x, 0.0333, z}));
    }
    cv::Mat near = filledPolygon(project(receiverCorners, pose), photo.size());
    cv::dilate(near, near, cv::Mat(), {-1, -1}, 2);
    near |= bunnyPixels;
    ASSERT_LT(cv::countNonZero(near), photo.total() / 4) << "the check must cover most of the photo";
    double worst = 0;
    cv::Point worstAt;
    cv::minMaxLoc(channelDifference(output, photo), nullptr, &worst, nullptr, &worstAt, ~near);
    EXPECT_LE(worst, 1) << "at " << worstAt;

    // Next to the bunny, on the tag plane 4 to 7 cm from its base: the real pixels on the side
    // away from the light are darker than in the photo, and darker than those on the lit side.
    std::ifstream sceneFile(kScenes / "photo_demo.json");
    const cv::Vec3d light = dominantLight(kData / "hdr" / "probulator_uffizi.hdr", json::parse(sceneFile)["probe"]["rotation"]);
    const cv::Vec2d away = cv::normalize(cv::Vec2d(-light[0], -light[1]));
    ASSERT_LT(std::abs(light[2]), 0.999) << "a light straight overhead has no side";
    auto meanDarkening = [&](cv::Vec2d side) {
        const cv::Vec2d across(-side[1], side[0]);
        std::vector<cv::Point3d> patch;
        for (double along : {0.04, 0.07}) {
            for (double wide : {-0.025, 0.025}) {
                const cv::Vec2d p = along * side + wide * across;
                patch.emplace_back(p[0], p[1], 0);
            }
        }
        const cv::Mat where = filledPolygon(project(patch, pose), photo.size()) & ~bunnyPixels;
        EXPECT_GT(cv::countNonZero(where), 20);
        cv::Mat photoGrey, outputGrey;
        cv::cvtColor(photo, photoGrey, cv::COLOR_BGR2GRAY);
        cv::cvtColor(output, outputGrey, cv::COLOR_BGR2GRAY);
        return cv::mean(photoGrey, where)[0] - cv::mean(outputGrey, where)[0];
    };
    const double awaySide = meanDarkening(away), litSide = meanDarkening(-away);
    std::printf("dominant light in the tag frame (%.3f, %.3f, %.3f); darkening away %.2f, lit side %.2f levels\n", light[0],
                light[1], light[2], awaySide, litSide);
    EXPECT_GT(awaySide, 2.0);
    EXPECT_GT(awaySide, litSide + 1.0);
}

}  // namespace
