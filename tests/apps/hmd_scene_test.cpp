// phantom-hmd --scene as a user runs it, on lavapipe under validation: the demo scene (the bunny on a
// traced table over the demo camera's marker) draws virtual content only where the true camera pose
// projects it and leaves the real world untouched elsewhere; a lost track hides it; bad scenes and
// inputs fail with messages that name them.
#include "engine/reference/mirror_ball_reference.h"
#include "engine/track/demo_camera.h"
#include "engine/track/marker_map.h"
#include "engine/track/synthetic_tag.h"
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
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

// The demo scene and its files in `dir`, baked at a low sample count, with `edit` applied.
fs::path demoScene(const fs::path& dir, const std::function<void(json&)>& edit = {}) {
    for (const fs::path& file : {kScenes / "table.obj", kData / "meshes" / "probulator_bunny.obj", kData / "hdr" / "probulator_uffizi.hdr"}) {
        fs::copy_file(file, dir / file.filename(), fs::copy_options::overwrite_existing);
    }
    std::ifstream in(kScenes / "demo.json");
    json scene = json::parse(in);
    scene["lighting"] = {{"bands", 3}};
    if (edit) edit(scene);
    std::ofstream(dir / "scene.json") << scene.dump(2);
    const std::string common = " --order 3 --samples 64 --seed 1";
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "probulator_bunny.obj --out bunny.bake" + common, dir).exitCode, 0);
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "probulator_bunny.obj --receiver table.obj --out table.bake" + common, dir).exitCode, 0);
    return dir / "scene.json";
}

cv::Mat demoFrame(uint64_t sequence) {
    auto camera = phantom::track::openDemoCamera({640, 480});
    std::optional<phantom::track::CapturedFrame> frame;
    for (uint64_t i = 0; i <= sequence; ++i) frame = camera->read();
    return frame->image;
}

cv::Mat readOutput(const fs::path& png) {
    cv::Mat rgba = cv::imread(png.string(), cv::IMREAD_COLOR);
    EXPECT_FALSE(rgba.empty()) << png;
    return rgba;
}

// The demo scene's placement of the bunny and the table: marker 0, rotated +90 degrees about x,
// lowered by 0.0333 m, as demo.json says; projected with the true pose and the demo calibration.
std::vector<cv::Point2f> projectedModel(const fs::path& obj, uint64_t sequence) {
    std::vector<cv::Point3d> world;
    std::ifstream in(obj);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("v ", 0) != 0) continue;
        double x, y, z;
        std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z);
        world.emplace_back(x, -z, y - 0.0333);
    }
    const phantom::track::Pose pose = phantom::track::demoTruePose(sequence);
    const phantom::track::Calibration k = phantom::track::demoCalibration({640, 480});
    cv::Vec3d rvec;
    cv::Rodrigues(pose.rotation, rvec);
    std::vector<cv::Point2d> pixels;
    cv::projectPoints(world, rvec, pose.translation, cv::Mat(k.cameraMatrix), cv::noArray(), pixels);
    return {pixels.begin(), pixels.end()};
}

cv::Mat hullMask(const std::vector<cv::Point2f>& points, int grow) {
    std::vector<cv::Point> hull;
    std::vector<cv::Point> integer;
    for (const cv::Point2f& p : points) integer.emplace_back(cvRound(p.x), cvRound(p.y));
    cv::convexHull(integer, hull);
    cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
    cv::fillConvexPoly(mask, hull, cv::Scalar(255));
    if (grow > 0) cv::dilate(mask, mask, cv::Mat(), {-1, -1}, grow);
    if (grow < 0) cv::erode(mask, mask, cv::Mat(), {-1, -1}, -grow);
    return mask;
}

// The largest channel difference between two BGR images over the pixels of `where`.
int largestDifference(const cv::Mat& a, const cv::Mat& b, const cv::Mat& where) {
    cv::Mat difference, channelMax;
    cv::absdiff(a, b, difference);
    std::vector<cv::Mat> channels;
    cv::split(difference, channels);
    channelMax = cv::max(channels[0], cv::max(channels[1], channels[2]));
    double worst = 0;
    cv::minMaxLoc(channelMax, nullptr, &worst, nullptr, nullptr, where);
    return static_cast<int>(worst);
}

TEST(PhantomHmdScene, VirtualContentOnlyWhereTheTruePoseProjectsIt) {
    const fs::path dir = freshDirectory("scene-demo");
    demoScene(dir);
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --frames 5 --stats s.json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("tracked 5"), std::string::npos) << run.output;

    const cv::Mat output = readOutput(dir / "phantom-out" / "frame.png");
    const cv::Mat camera = demoFrame(4);
    const std::vector<cv::Point2f> bunny = projectedModel(dir / "probulator_bunny.obj", 4);
    const cv::Mat table = hullMask(projectedModel(dir / "table.obj", 4), 3);
    // Away from the table (and so from the bunny on it), the camera image only went through sRGB
    // decode, half float and encode: within one 8-bit level.
    EXPECT_LE(largestDifference(output, camera, ~table), 1);
    // Inside the bunny's outline most pixels are the bunny's, not the camera's.
    const cv::Mat inner = hullMask(bunny, -3);
    int inside = 0, changed = 0;
    for (int y = 0; y < 480; ++y) {
        for (int x = 0; x < 640; ++x) {
            if (!inner.at<uint8_t>(y, x)) continue;
            ++inside;
            const cv::Vec3b o = output.at<cv::Vec3b>(y, x), c = camera.at<cv::Vec3b>(y, x);
            changed += std::abs(o[0] - c[0]) + std::abs(o[1] - c[1]) + std::abs(o[2] - c[2]) > 6;
        }
    }
    ASSERT_GT(inside, 1000);
    EXPECT_GT(changed, inside / 2) << changed << " of " << inside;
    // The receiver only darkens: nowhere on the table outside the bunny is brighter than the camera.
    cv::Mat brighter;
    cv::subtract(output, camera, brighter);
    EXPECT_LE(largestDifference(brighter, cv::Mat::zeros(480, 640, CV_8UC3), ~hullMask(bunny, 2)), 1);

    std::ifstream statsFile(dir / "s.json");
    const json stats = json::parse(statsFile);
    EXPECT_EQ(stats["tracking"]["tracked"], 5);
    std::vector<std::string> names;
    for (const auto& pass : stats["passes"]) names.push_back(pass["name"]);
    EXPECT_EQ(names, (std::vector<std::string>{"camera_upload", "camera_background", "phantom_depth",
                                               "receiver_shadow.0", "sh_vertex_lighting.0", "output_encode", "readback"}));
}

// A real object in front hides the virtual one: a second phantom, the table raised 0.25 m above
// the bunny (between it and the orbiting camera), leaves the camera image wherever it covers.
TEST(PhantomHmdScene, APhantomInFrontHidesTheVirtualObject) {
    const fs::path dir = freshDirectory("scene-occluded");
    demoScene(dir, [](json& scene) {
        json raised = scene["phantoms"][0];
        raised["name"] = "shelf";
        raised["position"] = {0, 0, 0.25};
        scene["phantoms"].push_back(raised);
    });
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --frames 5", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    // The shelf's corners (the table's square raised by 0.25 m), projected with the true pose.
    const phantom::track::Pose pose = phantom::track::demoTruePose(4);
    const phantom::track::Calibration k = phantom::track::demoCalibration({640, 480});
    std::vector<cv::Point3d> corners;
    for (double x : {-0.25, 0.25}) {
        for (double y : {-0.25, 0.25}) corners.emplace_back(x, y, 0.25 + 0.0333);
    }
    cv::Vec3d rvec;
    cv::Rodrigues(pose.rotation, rvec);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(corners, rvec, pose.translation, cv::Mat(k.cameraMatrix), cv::noArray(), projected);
    // Eroded by 4 px: the tracked, smoothed pose lags the true one by a pixel or two.
    const cv::Mat covered = hullMask({projected.begin(), projected.end()}, -4);
    const cv::Mat bunny = hullMask(projectedModel(dir / "probulator_bunny.obj", 4), 0);
    ASSERT_GT(cv::countNonZero(covered & bunny), 1000) << "the shelf must cover the bunny's outline in this view";
    EXPECT_LE(largestDifference(readOutput(dir / "phantom-out" / "frame.png"), demoFrame(4), covered), 1);
}

// The virtual flashlight and darken/restore: a spot 0.3 m above a second, tracked tag (id 7, lying
// on the table 0.15 m from the world's marker), pointing down, 0.1 m along the tag's x. Where it
// lands the table is brighter than F x D; without tag 7 in view the light is off and every table
// pixel is F x D (the paper's step 5: darkened by F).
TEST(PhantomHmdScene, TheFlashlightFollowsItsTrackedMarker) {
    const fs::path dir = freshDirectory("scene-flashlight");
    demoScene(dir, [](json& scene) {
        scene["objects"] = json::array();
        scene["receivers"] = json::array();
        scene["tracking"].erase("smoothing");
        scene["lights"] = {{{"name", "flashlight"}, {"type", "spot"}, {"intensity", 0.2}, {"inner_degrees", 8}, {"outer_degrees", 14},
                            {"tracked_marker", {{"id", 7}, {"size", 0.08}}}, {"position", {0.1, 0, 0.3}},
                            {"rotation", {{"axis", {1, 0, 0}}, {"degrees", 180}}}}};
        scene["compositing"] = {{"mode", "darken_restore"}, {"darken", 0.5}};
    });
    using phantom::track::Pose;
    const uint64_t sequence = 20;
    const phantom::track::Calibration k = phantom::track::demoCalibration({640, 480});
    const Pose worldFromTag7{cv::Matx33d::eye(), cv::Vec3d(-0.15, 0.12, 0.0), 0};
    const Pose cameraFromTag7 = phantom::track::compose(phantom::track::demoTruePose(sequence), worldFromTag7);
    cv::Mat withTag = demoFrame(sequence);
    phantom::track::drawTag(withTag, phantom::track::tag36h11Pattern(7), 0.08, cameraFromTag7, k);
    cv::imwrite((dir / "with_tag.png").string(), withTag);
    cv::imwrite((dir / "without_tag.png").string(), demoFrame(sequence));

    // Where the spot's axis meets the table: 0.1 m along tag 7's x, projected with the true pose.
    cv::Vec3d rvec;
    cv::Rodrigues(cameraFromTag7.rotation, rvec);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(std::vector<cv::Point3d>{{0.1, 0, 0}}, rvec, cameraFromTag7.translation, cv::Mat(k.cameraMatrix), cv::noArray(),
                      expected);

    const cv::Mat table = hullMask(projectedModel(dir / "table.obj", sequence), -3);
    for (const std::string input : {"with_tag.png", "without_tag.png"}) {
        const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --frames 2 --input " + input, dir);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        const cv::Mat output = readOutput(dir / "phantom-out" / "frame.png");
        const cv::Mat camera = input == "with_tag.png" ? withTag : demoFrame(sequence);
        // F x D in sRGB, computed from the camera pixel: decode, halve, encode.
        cv::Mat darkened(camera.size(), CV_8UC3);
        for (int y = 0; y < camera.rows; ++y) {
            for (int x = 0; x < camera.cols; ++x) {
                for (int c = 0; c < 3; ++c) {
                    const double e = camera.at<cv::Vec3b>(y, x)[c] / 255.0;
                    const double linear = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
                    const double half = 0.5 * linear;
                    const double encoded = half <= 0.0031308 ? 12.92 * half : 1.055 * std::pow(half, 1 / 2.4) - 0.055;
                    darkened.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uint8_t>(encoded * 255.0 + 0.5);
                }
            }
        }
        cv::Mat lit = cv::Mat::zeros(camera.size(), CV_8UC1);
        for (int y = 0; y < camera.rows; ++y) {
            for (int x = 0; x < camera.cols; ++x) {
                const cv::Vec3b o = output.at<cv::Vec3b>(y, x), d = darkened.at<cv::Vec3b>(y, x);
                if (table.at<uint8_t>(y, x) && o[1] > d[1] + 8) lit.at<uint8_t>(y, x) = 255;
            }
        }
        if (input == "without_tag.png") {
            EXPECT_EQ(cv::countNonZero(lit), 0) << "the flashlight must be off without its marker";
            EXPECT_LE(largestDifference(output, darkened, table), 1);
            continue;
        }
        ASSERT_GT(cv::countNonZero(lit), 50) << "no flashlight spot on the table";
        const cv::Moments m = cv::moments(lit, true);
        const cv::Point2d centre(m.m10 / m.m00, m.m01 / m.m00);
        // Within 12 px: the 8 cm tag's tracked pose is good to about half a degree, 3 mm at the
        // spot's 0.3 m lever, and the lit area's centroid is pulled by perspective and falloff.
        EXPECT_LT(cv::norm(centre - expected[0]), 12.0) << "spot at " << centre << ", expected at " << expected[0];
    }
}

// The lit demo scene (a lamp, a spot, a campfire's particle lights, darken/restore, a shadow
// budget of 2 over 10 lights) through the whole graph under synchronization validation: every
// frame's recording is checked, the graph is rebuilt per frame without a recompile, and off the
// table every pixel is F x D.
TEST(PhantomHmdScene, TheLitDemoRunsValidated) {
    const fs::path dir = freshDirectory("scene-lit");
    demoScene(dir);
    fs::copy_file(kScenes / "lit_demo.json", dir / "lit_demo.json", fs::copy_options::overwrite_existing);
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene lit_demo.json --frames 4", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("graph recompiled 0 time(s)"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("fire campfire: 1024 particles in 8 lights"), std::string::npos) << run.output;
    const cv::Mat output = readOutput(dir / "phantom-out" / "frame.png");
    const cv::Mat camera = demoFrame(3);
    const cv::Mat offTable = ~hullMask(projectedModel(dir / "table.obj", 3), 3);
    cv::Mat expected(camera.size(), CV_8UC3);
    for (int y = 0; y < camera.rows; ++y) {
        for (int x = 0; x < camera.cols; ++x) {
            for (int c = 0; c < 3; ++c) {
                const double e = camera.at<cv::Vec3b>(y, x)[c] / 255.0;
                const double linear = 0.4 * (e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4));
                const double encoded = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
                expected.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uint8_t>(encoded * 255.0 + 0.5);
            }
        }
    }
    EXPECT_LE(largestDifference(output, expected, offTable), 1);
}

TEST(PhantomHmdScene, ALostTrackHidesVirtualContent) {
    const fs::path dir = freshDirectory("scene-lost");
    demoScene(dir, [](json& scene) { scene["tracking"]["hold_frames"] = 1; });
    fs::create_directories(dir / "frames");
    const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
    for (int i = 0; i < 6; ++i) {
        cv::imwrite((dir / "frames" / cv::format("f_%02d.png", i)).string(), i < 2 ? demoFrame(static_cast<uint64_t>(i)) : blank);
    }
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --input frames/f_%02d.png "
                                                  "--frames 6 --stats s.json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    std::ifstream statsFile(dir / "s.json");
    const json stats = json::parse(statsFile);
    EXPECT_EQ(stats["tracking"]["tracked"], 2);
    EXPECT_EQ(stats["tracking"]["held"], 1);
    EXPECT_EQ(stats["tracking"]["lost"], 3);
    EXPECT_EQ(stats["tracking"]["dropped"], 0);
    const cv::Mat all(480, 640, CV_8UC1, cv::Scalar(255));
    EXPECT_LE(largestDifference(readOutput(dir / "phantom-out" / "frame.png"), blank, all), 1);
}

TEST(PhantomHmdScene, AnInputThatEndsStopsTheRun) {
    const fs::path dir = freshDirectory("scene-ends");
    demoScene(dir);
    fs::create_directories(dir / "frames");
    for (int i = 0; i < 2; ++i) cv::imwrite((dir / "frames" / cv::format("f_%d.png", i)).string(), demoFrame(static_cast<uint64_t>(i)));
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --input frames/f_%d.png --frames 10", dir);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("ended after 2 frames"), std::string::npos) << run.output;
}

TEST(PhantomHmdScene, CommandLineOverridesTheScene) {
    const fs::path dir = freshDirectory("scene-overrides");
    demoScene(dir);
    auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --frames 2 --quality fast --size 320x240", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("input demo:320x240, 320x240"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("error_target 0.02"), std::string::npos) << run.output;
    run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --frames 2 --quality reference", dir);
    EXPECT_NE(run.output.find("the baked order"), std::string::npos) << run.output;
    run = runProgram(PHANTOM_HMD_PATH, "--scene scene.json --input " + (kData / "calib" / "left01.jpg").string() + " --size 320x240", dir);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --frames 1 --calib " +
                                           (kData / "calib" / "left_intrinsics.yml").string(), dir);
    EXPECT_NE(run.output.find("fx 535.92"), std::string::npos) << run.output;
    run = runProgram(PHANTOM_HMD_PATH, "--input demo", dir);
    EXPECT_EQ(run.exitCode, 2) << "--input needs --scene: " << run.output;
}

TEST(PhantomHmdScene, BadScenesAndInputsNameTheProblem) {
    const fs::path dir = freshDirectory("scene-bad");
    demoScene(dir, [](json& scene) { scene["objects"][0]["albedo"] = {0.5, 0.5}; });
    auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json", dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("scene.json: objects[0].albedo: expected an array of 3 numbers"), std::string::npos) << run.output;

    demoScene(dir);
    run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --input missing.png", dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("missing.png"), std::string::npos) << run.output;

    run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --input cam:57", dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("cam:57"), std::string::npos) << run.output;

    // The bake of another mesh: the vertex counts differ.
    fs::copy_file(dir / "table.bake", dir / "bunny.bake", fs::copy_options::overwrite_existing);
    run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json", dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("objects[0].bake"), std::string::npos) << run.output;

    // A photo without the marker: the demo camera's calibration does not fit a 640x480 photo of
    // another camera, so give its own intrinsics; then no marker is ever seen.
    demoScene(dir, [](json& scene) {
        scene["camera"] = {{"intrinsics", {{"fx", 536}, {"fy", 536}, {"cx", 342}, {"cy", 235}, {"width", 640}, {"height", 480}}}};
    });
    fs::remove_all(dir / "phantom-out");
    run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --frames 3 --input " + (kData / "calib" / "left01.jpg").string(), dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("no marker of the scene"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir / "phantom-out" / "frame.png"));

    // A calibration made for another frame size.
    demoScene(dir, [](json& scene) {
        scene["camera"] = {{"intrinsics", {{"fx", 536}, {"fy", 536}, {"cx", 342}, {"cy", 235}, {"width", 1280}, {"height", 720}}}};
    });
    run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --input demo", dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("camera.intrinsics"), std::string::npos) << run.output;
}

}  // namespace

// The camera state the GPU read, from --stats: per frame the pose latched into the slot's buffer
// just before submit, read back from that buffer once the frame completed.
json cameraStateOf(const json& stats, uint64_t image) {
    for (const json& frame : stats["camera_state"]) {
        if (frame["image"] == image) return frame;
    }
    ADD_FAILURE() << "no camera state for frame " << image;
    return json::object();
}

cv::Vec3d cameraCentreOf(const json& viewFromWorld) {
    cv::Matx44d m;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) m(r, c) = viewFromWorld[static_cast<size_t>(4 * c + r)].get<double>();
    }
    const cv::Matx44d inverse = m.inv();
    return {inverse(0, 3) / inverse(3, 3), inverse(1, 3) / inverse(3, 3), inverse(2, 3) / inverse(3, 3)};
}

cv::Vec3d trueCameraCentre(uint64_t sequence) {
    const phantom::track::Pose pose = phantom::track::demoTruePose(sequence);
    return -(cv::Matx33d(pose.rotation).t() * cv::Vec3d(pose.translation));
}

// The late latch: frame k's matrices, as the GPU read them, come from frame k's own tracking (the
// run waits for it), and they are the demo camera's true pose of frame k's image, not of another
// frame's: the frames are the demo camera's frames 0, 30, ..., 150, some 5 cm apart.
TEST(PhantomHmdScene, TheGpuReadsThePoseOfTheFramesOwnImage) {
    const fs::path dir = freshDirectory("scene-latch");
    demoScene(dir);
    fs::create_directories(dir / "frames");
    constexpr uint64_t kStep = 30;
    constexpr int kFrames = 6;
    for (int i = 0; i < kFrames; ++i) {
        cv::imwrite((dir / "frames" / cv::format("f_%02d.png", i)).string(), demoFrame(kStep * static_cast<uint64_t>(i)));
    }
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --input frames/f_%02d.png "
                                                  "--frames 6 --stats s.json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    std::ifstream statsFile(dir / "s.json");
    const json stats = json::parse(statsFile);
    ASSERT_EQ(stats["camera_state"].size(), static_cast<size_t>(kFrames));
    for (int i = 0; i < kFrames; ++i) {
        const json frame = cameraStateOf(stats, static_cast<uint64_t>(i));
        EXPECT_EQ(frame["latched"], i);
        EXPECT_EQ(frame["read"]["pose_sequence"], i);
        EXPECT_EQ(frame["read"]["visible"], true);
        const cv::Vec3d centre = cameraCentreOf(frame["read"]["view_from_world"]);
        const double own = cv::norm(centre - trueCameraCentre(kStep * static_cast<uint64_t>(i)));
        // A single 16 cm tag at 0.6 m: the tracked camera centre is good to about 2 cm (depth).
        EXPECT_LT(own, 0.03) << "frame " << i << ": the GPU's camera is " << own << " m from the true one";
        for (int j = 0; j < kFrames; ++j) {
            if (j == i) continue;
            EXPECT_GT(cv::norm(centre - trueCameraCentre(kStep * static_cast<uint64_t>(j))), own)
                << "frame " << i << " drew nearer frame " << j << "'s true pose than its own";
        }
    }
}

// Without waiting for the tracking (an HMD's way), the latched result is never older than the one
// the graph was built with, and the buffer the GPU read holds the latched one.
TEST(PhantomHmdScene, TheLatchedPoseIsNeverOlderThanTheBuiltOne) {
    const fs::path dir = freshDirectory("scene-latch-latest");
    demoScene(dir);
    fs::create_directories(dir / "frames");
    constexpr int kFrames = 20;
    for (int i = 0; i < kFrames; ++i) {
        cv::imwrite((dir / "frames" / cv::format("f_%02d.png", i)).string(), demoFrame(static_cast<uint64_t>(i)));
    }
    // Played as a 10 fps camera: the tracking keeps up with some frames and lags behind others.
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --input frames/f_%02d.png "
                                                  "--pace 10 --tracking latest --frames 20 --stats s.json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    std::ifstream statsFile(dir / "s.json");
    const json stats = json::parse(statsFile);
    // A paced input drops the frames the renderer was too slow for: one camera state per frame drawn.
    ASSERT_EQ(stats["camera_state"].size(), stats["frames"].get<size_t>());
    ASSERT_FALSE(stats["camera_state"].empty());
    for (const json& frame : stats["camera_state"]) {
        if (frame["latched"].is_null()) {
            EXPECT_TRUE(frame["built"].is_null());
            EXPECT_EQ(frame["read"]["visible"], false);
            continue;
        }
        if (!frame["built"].is_null()) {
            EXPECT_GE(frame["latched"].get<uint64_t>(), frame["built"].get<uint64_t>());
        }
        EXPECT_LE(frame["latched"].get<uint64_t>(), frame["image"].get<uint64_t>());
        EXPECT_EQ(frame["read"]["pose_sequence"], frame["latched"]);
    }
}

// Tracked, held, lost, tracked again: one graph compiled, no frame slot or camera-state buffer made
// again; the lost frames' camera state hides the virtual content and the found ones show it.
TEST(PhantomHmdScene, LosingAndFindingTheTrackKeepsTheGraph) {
    for (const std::string sceneFile : {"scene.json", "lit_demo.json"}) {
        const fs::path dir = freshDirectory("scene-relost");
        demoScene(dir, [](json& scene) { scene["tracking"]["hold_frames"] = 1; });
        json lit = json::parse(std::ifstream(kScenes / "lit_demo.json"));
        lit["tracking"]["hold_frames"] = 1;
        std::ofstream(dir / "lit_demo.json") << lit.dump(2);
        fs::create_directories(dir / "frames");
        const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(200, 200, 200));
        const std::vector<bool> seen = {true, true, false, false, false, true, true};
        for (size_t i = 0; i < seen.size(); ++i) {
            cv::imwrite((dir / "frames" / cv::format("f_%02d.png", int(i))).string(), seen[i] ? demoFrame(i) : blank);
        }
        const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene " + sceneFile +
                                                      " --input frames/f_%02d.png --frames 7 --stats s.json", dir);
        ASSERT_EQ(run.exitCode, 0) << sceneFile << "\n" << run.output;
        std::ifstream statsFile(dir / "s.json");
        const json stats = json::parse(statsFile);
        EXPECT_EQ(stats["tracking"]["tracked"], 4) << sceneFile;
        EXPECT_EQ(stats["tracking"]["held"], 1) << sceneFile;
        EXPECT_EQ(stats["tracking"]["lost"], 2) << sceneFile;
        EXPECT_EQ(stats["graph"]["compiles"], 1) << sceneFile;
        EXPECT_EQ(stats["graph"]["slot_allocations"], 2) << sceneFile;  // --frames-in-flight 2
        EXPECT_EQ(stats["graph"]["camera_state_allocations"], 2) << sceneFile;
        EXPECT_NE(run.output.find("graph recompiled 0 time(s)"), std::string::npos) << run.output;
        const std::vector<bool> visible = {true, true, true, false, false, true, true};
        for (size_t i = 0; i < visible.size(); ++i) {
            EXPECT_EQ(cameraStateOf(stats, i)["read"]["visible"], visible[i]) << sceneFile << " frame " << i;
        }
    }
}

// A mirror-ball probe (docs/live-probe.md) lights the bunny and the table's shadow from the camera
// image, validated and with one graph: its passes run on the async lane, and the bunny's light is
// the live measurement's: a quarter of the ball's exposure gives the bunny's pixels a quarter of
// their linear value (the table's shadow ratio does not change with the light's scale).
TEST(PhantomHmdScene, AMirrorBallProbeLightsTheBunnyFromTheCamera) {
    std::map<double, cv::Mat> outputs;
    for (const double exposure : {1.0, 0.25}) {
        const fs::path dir = freshDirectory("scene-mirror-ball");
        demoScene(dir, [&](json& scene) {
            scene["probe"] = {{"mirror_ball", {{"radius", 0.03}, {"exposure", exposure}, {"time_constant_frames", 0}}},
                              {"position", {0.1, 0.05, 0.03}}};
        });
        const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --frames 4 --stats s.json", dir);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        EXPECT_NE(run.output.find("graph recompiled 0 time(s)"), std::string::npos) << run.output;
        const json stats = json::parse(std::ifstream(dir / "s.json"));
        std::set<std::string> asyncPasses;
        for (const json& pass : stats["passes"]) {
            if (pass["queue"] == "async-compute") asyncPasses.insert(pass["name"].get<std::string>());
        }
        for (const char* name : {"mirror_ball_unwrap", "sh_project_partial", "sh_project_reduce", "sh_smoothing",
                                 "sh_placement:object0", "sh_placement:receiver0"}) {
            EXPECT_TRUE(asyncPasses.count(name)) << name;
        }
        outputs[exposure] = readOutput(dir / "phantom-out" / "frame.png");
    }
    const auto linear = [](uint8_t v) {
        const double e = v / 255.0;
        return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
    };
    std::vector<double> ratios;
    for (int y = 0; y < 480; ++y) {
        for (int x = 0; x < 640; ++x) {
            const cv::Vec3b bright = outputs[1.0].at<cv::Vec3b>(y, x), dim = outputs[0.25].at<cv::Vec3b>(y, x);
            if (bright[1] < 80 || std::abs(int(bright[1]) - int(dim[1])) < 10) continue;  // not the bunny
            ratios.push_back(linear(dim[1]) / linear(bright[1]));
        }
    }
    ASSERT_GT(ratios.size(), 2000u);  // the bunny covers many thousand pixels
    std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
    EXPECT_NEAR(ratios[ratios.size() / 2], 0.25, 0.01);
}

// The live probe's sun (docs/live-probe.md#the-sun) in a run: a mirror ball under a sky with a
// hard sun, rendered by Embree ray casts at each demo frame's true pose and drawn into the demo
// frames (8-bit, the sun clipped to white), tracked without smoothing; the run's sun, found on the
// CPU from the GPU's unwrapped probe, points to the known sun in the world within 2 degrees.
TEST(PhantomHmdScene, AMirrorBallsSunBecomesTheScenesSun) {
    const fs::path dir = freshDirectory("scene-sun");
    phantom::reference::ReferenceMirrorBall ball;
    ball.centre = {0.2, 0.12, 0.06};
    ball.radius = 0.05;
    const phantom::track::Calibration k = phantom::track::demoCalibration({640, 480});
    const auto viewAt = [&](uint64_t sequence) {
        const phantom::track::Pose pose = phantom::track::demoTruePose(sequence);
        phantom::reference::PinholeView view;
        view.width = 640;
        view.height = 480;
        view.fx = k.cameraMatrix(0, 0), view.fy = k.cameraMatrix(1, 1), view.cx = k.cameraMatrix(0, 2), view.cy = k.cameraMatrix(1, 2);
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) view.cameraFromWorld[c][r] = pose.rotation(r, c);
            view.cameraFromWorld[3][r] = pose.translation[r];
        }
        return view;
    };
    // The sun 50 degrees from the first frame's view of the ball, so its highlight is well inside.
    const glm::dvec3 eye(glm::inverse(viewAt(0).cameraFromWorld)[3]);
    const glm::dvec3 towardsEye = glm::normalize(eye - ball.centre);
    const glm::dvec3 across = glm::normalize(glm::cross(towardsEye, glm::dvec3(0, 0, 1)));
    const glm::dvec3 towardsSun = glm::normalize(std::cos(0.87) * towardsEye + std::sin(0.87) * across);
    phantom::sh::Probe sky;
    sky.width = 256;
    sky.height = 128;
    sky.latLongPixels = phantom::sh::LatLongPixels::Centred;
    for (uint32_t y = 0; y < sky.height; ++y) {
        for (uint32_t x = 0; x < sky.width; ++x) {
            const glm::dvec3 d = phantom::sh::latLongDirection(x, y, sky.width, sky.height, sky.latLongPixels);
            const double value = glm::dot(d, towardsSun) > std::cos(5.0 * std::numbers::pi / 180) ? 1e4 : 0.02 * (1.5 + d.y);
            for (int c = 0; c < 3; ++c) sky.rgb.push_back(static_cast<float>(value));
        }
    }
    constexpr int kFrames = 5;
    fs::create_directories(dir / "frames");
    for (int i = 0; i < kFrames; ++i) {
        cv::Mat frame = demoFrame(static_cast<uint64_t>(i));
        const std::vector<float> linear = phantom::reference::renderMirrorBall(viewAt(static_cast<uint64_t>(i)), ball, sky, 2);
        for (int y = 0; y < 480; ++y) {
            for (int x = 0; x < 640; ++x) {
                const float* rgb = &linear[3 * (size_t(y) * 640 + size_t(x))];
                if (rgb[0] <= 0) continue;  // not the ball
                for (int c = 0; c < 3; ++c) {
                    const double l = std::min(1.0, double(rgb[2 - c]));
                    const double e = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
                    frame.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uint8_t>(e * 255.0 + 0.5);
                }
            }
        }
        cv::imwrite((dir / "frames" / cv::format("f_%02d.png", i)).string(), frame);
    }
    demoScene(dir, [&](json& scene) {
        scene["probe"] = {{"mirror_ball", {{"radius", ball.radius}, {"sun_threshold", 20}}},
                          {"position", {ball.centre.x, ball.centre.y, ball.centre.z}}};
        // The pose unsmoothed: the demo camera moves, and the One-Euro filter's lag at these
        // settings turns the reflected sun by about 3 degrees (twice the pose's angle).
        scene["tracking"]["smoothing"] = {{"enabled", false}};
    });
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --input frames/f_%02d.png --frames " +
                                                      std::to_string(kFrames), dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("tracked " + std::to_string(kFrames)), std::string::npos) << run.output;
    const size_t at = run.output.find("sun towards (");
    ASSERT_NE(at, std::string::npos) << run.output;
    glm::dvec3 found;
    ASSERT_EQ(std::sscanf(run.output.c_str() + at, "sun towards (%lf, %lf, %lf)", &found.x, &found.y, &found.z), 3) << run.output;
    const double degrees = std::acos(std::clamp(glm::dot(glm::normalize(found), towardsSun), -1.0, 1.0)) * 180 / std::numbers::pi;
    EXPECT_LT(degrees, 2.0) << "known sun (" << towardsSun.x << ", " << towardsSun.y << ", " << towardsSun.z << ")\n" << run.output;
}

// probe.input (docs/live-probe.md): a lat-long sequence through the GPU projection and smoothing.
// The Uffizi probe as a sequence of four files, in a run of six frames (the light stays after the
// sequence ends), gives the same image as the demo scene's file probe, projected on the CPU at load.
TEST(PhantomHmdScene, AConstantProbeSequenceLightsLikeTheProbeFile) {
    std::map<std::string, cv::Mat> outputs;
    for (const std::string kind : {"file", "sequence"}) {
        const fs::path dir = freshDirectory("scene-probe-sequence");
        demoScene(dir, [&](json& scene) {
            if (kind == "file") return;
            json& probe = scene["probe"];
            probe.erase("file");
            probe["input"] = {{"pattern", "sequence/uffizi_%02d.hdr"}, {"time_constant_frames", 2}};
        });
        fs::create_directories(dir / "sequence");
        for (int i = 0; i < 4; ++i) {
            fs::copy_file(kData / "hdr" / "probulator_uffizi.hdr", dir / "sequence" / cv::format("uffizi_%02d.hdr", i),
                          fs::copy_options::overwrite_existing);
        }
        const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --validate --scene scene.json --frames 6", dir);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        if (kind == "sequence") {
            EXPECT_NE(run.output.find("live probe: 4 measurements"), std::string::npos) << run.output;
        }
        outputs[kind] = readOutput(dir / "phantom-out" / "frame.png");
    }
    const cv::Mat everywhere(480, 640, CV_8UC1, cv::Scalar(255));
    EXPECT_LE(largestDifference(outputs["file"], outputs["sequence"], everywhere), 1);
    EXPECT_GT(cv::norm(outputs["file"], demoFrame(5), cv::NORM_INF), 10.0);  // the bunny is drawn at all
}
