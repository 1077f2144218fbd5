// phantom-trace truth as a user runs it, on small images: with nothing virtual the truth is the
// captured frame before quantisation; the captured tag is found by AprilTag at the pose poses.json
// gives; the virtual object and light are in the truth only; what the truth cannot render is
// refused with the field named, before anything is written.
#include "engine/reference/truth_files.h"
#include "engine/track/calibration.h"
#include "engine/track/tag_detector.h"
#include "engine/track/tag_pose.h"
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using phantom::testing::freshDirectory;
using phantom::testing::runProgram;

const fs::path kData = PHANTOM_TEST_DATA;
const fs::path kScenes = PHANTOM_SCENES_DIR;

// The table with its wood and tag 0 under the Uffizi probe, seen from 0.57 m through a 64x48
// camera (scaled by --size); `virtualContent` adds the bunny on the tag and a lamp.
json tableScene(bool virtualContent) {
    const json onTable = {{"marker", 0}, {"position", {0, 0, -0.0333}}, {"rotation", {{"axis", {1, 0, 0}}, {"degrees", 90}}}};
    json table = onTable;
    table["name"] = "table";
    table["mesh"] = (kScenes / "table.obj").string();
    table["texture"] = {{"file", (kScenes / "table_wood.ppm").string()}, {"size", {0.25, 0.25}}};
    json scene = {{"version", 1},
                  // A perfect lens given without coefficients: calibration.yml must still carry them.
                  {"camera", {{"intrinsics", {{"fx", 57.6}, {"fy", 57.6}, {"cx", 31.5}, {"cy", 23.5}, {"width", 64}, {"height", 48}}}}},
                  {"markers", {{"tags", {{{"id", 0}, {"size", 0.16}}}}}},
                  {"phantoms", {table}},
                  {"probe", {{"file", (kData / "hdr" / "probulator_uffizi.hdr").string()},
                             {"rotation", {{"axis", {1, 0, 0}}, {"degrees", 90}}},
                             {"intensity", 0.5}}},
                  {"truth", {{"camera_path", {{"radius", 0.45}, {"height", 0.35}, {"start_degrees", -90}, {"degrees_per_frame", 5}}},
                             {"bounces", 1}}}};
    if (virtualContent) {
        json bunny = onTable;
        bunny["name"] = "bunny";
        bunny["mesh"] = (kData / "meshes" / "probulator_bunny.obj").string();
        scene["objects"] = {bunny};
        scene["lights"] = {{{"name", "lamp"}, {"type", "point"}, {"intensity", 0.05}, {"position", {-0.1, -0.1, 0.3}}}};
    }
    return scene;
}

fs::path writeScene(const fs::path& dir, const json& scene) {
    std::ofstream(dir / "scene.json") << scene.dump(2);
    return dir / "scene.json";
}

json readJson(const fs::path& file) {
    std::ifstream in(file);
    return json::parse(in);
}

double srgb(double linear) {
    const double c = std::clamp(linear, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

double linearOf(uint8_t level) {
    const double e = level / 255.0;
    return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

TEST(PhantomTraceTruth, WithNothingVirtualTheTruthIsTheCapturedFrameBeforeQuantisation) {
    const fs::path dir = freshDirectory("truth-plain");
    writeScene(dir, tableScene(false));
    const auto run = runProgram(PHANTOM_TRACE_PATH, "truth scene.json --out out --frames 2 --samples 4 --size 64x48 --seed 3", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("the truth's noise"), std::string::npos) << run.output;
    for (int frame = 0; frame < 2; ++frame) {
        const std::string name = "000" + std::to_string(frame);
        const cv::Mat captured = cv::imread((dir / "out" / "captured" / (name + ".png")).string(), cv::IMREAD_COLOR);
        const phantom::reference::LinearImage truth = phantom::reference::readLinearExr(dir / "out" / "truth" / (name + ".exr"));
        ASSERT_EQ(captured.cols, 64);
        ASSERT_EQ(captured.rows, 48);
        ASSERT_EQ(truth.width, 64u);
        ASSERT_EQ(truth.height, 48u);
        double worst = 0, brightest = 0;
        for (int y = 0; y < 48; ++y) {
            for (int x = 0; x < 64; ++x) {
                const glm::vec3 t = truth.rgb[size_t(y) * 64 + size_t(x)];
                const cv::Vec3b c = captured.at<cv::Vec3b>(y, x);
                for (int k = 0; k < 3; ++k) {
                    worst = std::max(worst, std::abs(c[2 - k] - 255.0 * srgb(t[k])));
                    brightest = std::max(brightest, double(t[k]));
                }
            }
        }
        EXPECT_LE(worst, 0.5 + 1e-6) << "frame " << frame;
        EXPECT_GT(brightest, 0.05);  // not a black frame
        const auto regions = phantom::reference::readRegionMask(dir / "out" / "masks" / (name + ".png"), 64, 48);
        EXPECT_EQ(std::count(regions.begin(), regions.end(), phantom::reference::PixelRegion::UntouchedReal), 64 * 48);
    }
    const json poses = readJson(dir / "out" / "poses.json");
    ASSERT_EQ(poses["frames"].size(), 2u);
    EXPECT_EQ(poses["calibration"]["width"], 64);
    const json noise = readJson(dir / "out" / "noise.json");
    EXPECT_GT(noise["rms"].get<double>(), 0.0);
    EXPECT_TRUE(std::isfinite(noise["psnr_db"].get<double>()));
    EXPECT_EQ(noise["untouched_real"]["pixels"], 64 * 48);
}

TEST(PhantomTraceTruth, TheCapturedTagIsFoundAtThePosePosesJsonGives) {
    const fs::path dir = freshDirectory("truth-tag");
    writeScene(dir, tableScene(false));
    const auto run = runProgram(PHANTOM_TRACE_PATH, "truth scene.json --out out --samples 4 --size 240x180", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const cv::Mat gray = cv::imread((dir / "out" / "captured" / "0000.png").string(), cv::IMREAD_GRAYSCALE);
    const phantom::track::Calibration calibration = phantom::track::readCalibration(dir / "out" / "calibration.yml");
    phantom::track::DetectorSettings settings;
    settings.decimate = 1;
    const std::vector<phantom::track::TagDetection> found = phantom::track::TagDetector(settings).detect(gray);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].id, 0);
    const phantom::track::TagPose pose = phantom::track::estimateTagPose(found[0], calibration, {0.16, 1.0});
    // The tag is the world's frame: camera-from-tag is camera-from-world.
    const json truth = readJson(dir / "out" / "poses.json")["frames"][0]["camera_from_world"];
    cv::Matx33d rotation;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) rotation(r, c) = truth["rotation"][r][c].get<double>();
    }
    const cv::Vec3d translation(truth["translation"][0].get<double>(), truth["translation"][1].get<double>(),
                                truth["translation"][2].get<double>());
    EXPECT_LT(cv::norm(pose.chosen.translation - translation), 0.01) << pose.chosen.translation << " against " << translation;
    EXPECT_LT(phantom::track::rotationAngle(pose.chosen.rotation, rotation), 2.0 * CV_PI / 180);
}

TEST(PhantomTraceTruth, TheVirtualObjectAndLightAreInTheTruthOnly) {
    const fs::path dir = freshDirectory("truth-virtual");
    writeScene(dir, tableScene(true));
    const auto run = runProgram(PHANTOM_TRACE_PATH, "truth scene.json --out out --samples 4 --size 64x48", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const cv::Mat captured = cv::imread((dir / "out" / "captured" / "0000.png").string(), cv::IMREAD_COLOR);
    const phantom::reference::LinearImage truth = phantom::reference::readLinearExr(dir / "out" / "truth" / "0000.exr");
    size_t brighter = 0, darker = 0;
    for (int y = 0; y < 48; ++y) {
        for (int x = 0; x < 64; ++x) {
            const double t = truth.rgb[size_t(y) * 64 + size_t(x)].y, c = linearOf(captured.at<cv::Vec3b>(y, x)[1]);
            brighter += t > c + 0.02 ? 1 : 0;
            darker += t < c - 0.02 ? 1 : 0;
        }
    }
    // The lamp lights the table; the bunny (its albedo, 0.8, against the tag's ink and the wood) and
    // its shadow change the rest.
    EXPECT_GT(brighter, 200u);
    EXPECT_GT(darker, 5u);
    // The bunny's own pixels and the real ones the lamp changed are marked; the lamp reaches most.
    const auto regions = phantom::reference::readRegionMask(dir / "out" / "masks" / "0000.png", 64, 48);
    const auto count = [&](phantom::reference::PixelRegion r) { return std::count(regions.begin(), regions.end(), r); };
    EXPECT_GT(count(phantom::reference::PixelRegion::Virtual), 20);
    EXPECT_GT(count(phantom::reference::PixelRegion::ChangedReal), 200);
    const json noise = readJson(dir / "out" / "noise.json");
    EXPECT_EQ(noise["virtual"]["pixels"], count(phantom::reference::PixelRegion::Virtual));
    EXPECT_GT(noise["virtual"]["rms"].get<double>(), 0.0);
}

TEST(PhantomTraceTruth, WhatTheTruthCannotRenderIsRefusedBeforeAnythingIsWritten) {
    const fs::path dir = freshDirectory("truth-refused");
    json withFire = tableScene(false);
    withFire["fire"] = {{{"name", "campfire"}, {"position", {0, 0, 0}}}};
    writeScene(dir, withFire);
    auto run = runProgram(PHANTOM_TRACE_PATH, "truth scene.json --out out --samples 1 --size 64x48", dir);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("scene.json: fire:"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir / "out"));

    json badTexture = tableScene(false);
    std::ofstream(dir / "not_an_image.png") << "text";
    badTexture["phantoms"][0]["texture"]["file"] = (dir / "not_an_image.png").string();
    writeScene(dir, badTexture);
    run = runProgram(PHANTOM_TRACE_PATH, "truth scene.json --out out --samples 1 --size 64x48", dir);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("phantoms[0].texture.file"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir / "out"));

    run = runProgram(PHANTOM_TRACE_PATH, "truth scene.json --out out --size 64by48", dir);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    std::ofstream(dir / "file") << "x";
    writeScene(dir, tableScene(false));
    run = runProgram(PHANTOM_TRACE_PATH, "truth scene.json --out file --samples 1 --size 64x48", dir);
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("is a file, not a directory"), std::string::npos) << run.output;
}

}  // namespace
