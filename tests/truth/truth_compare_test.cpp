// phantom-hmd --compare against phantom-trace truth, on lavapipe under validation: the truth of a
// world with nothing virtual is the captured frame before quantisation, so phantom-hmd's output on
// it is its input within one 8-bit level and its error is the camera model's alone (quantisation,
// and the clipping of radiance above white). With something virtual, the virtual content's light
// is checked against the truth's.
#include "engine/reference/truth_files.h"
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using phantom::testing::freshDirectory;
using phantom::testing::runProgram;

const fs::path kData = PHANTOM_TEST_DATA;
const fs::path kScenes = PHANTOM_SCENES_DIR;

double linearOf(uint8_t level) {
    const double e = level / 255.0;
    return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

// Renders dir/scene.json's world with phantom-trace truth (160x120) into dir/world, then runs
// phantom-hmd on its captured frames under validation with --compare against its truth, writing
// dir/hmd/frame.png and dir/stats.json.
void renderTruthAndCompare(const fs::path& dir, int frames, int samples) {
    const std::string count = std::to_string(frames);
    const auto truth = runProgram(PHANTOM_TRACE_PATH,
                                  "truth scene.json --out world --frames " + count + " --samples " + std::to_string(samples) + " --size 160x120",
                                  dir);
    ASSERT_EQ(truth.exitCode, 0) << truth.output;
    const auto run = runProgram(PHANTOM_HMD_PATH,
                                "--device llvmpipe --validate --scene scene.json --input world/captured/%04d.png --frames " + count +
                                    " --compare world/truth --stats stats.json --out hmd",
                                dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
}

TEST(PhantomHmdCompare, WithNothingVirtualTheOutputIsTheCapturedFrameAndItsErrorIsTheCameraModels) {
    const fs::path dir = freshDirectory("truth-compare");
    const json onTable = {{"marker", 0}, {"position", {0, 0, -0.0333}}, {"rotation", {{"axis", {1, 0, 0}}, {"degrees", 90}}}};
    json table = onTable;
    table["name"] = "table";
    table["mesh"] = (kScenes / "table.obj").string();
    table["texture"] = {{"file", (kScenes / "table_wood.ppm").string()}, {"size", {0.25, 0.25}}};
    const json scene = {{"version", 1},
                        {"camera", {{"calibration", "demo"}}},
                        {"tracking", {{"decimate", 1}}},
                        {"markers", {{"tags", {{{"id", 0}, {"size", 0.16}}}}}},
                        {"phantoms", {table}},
                        {"probe", {{"file", (kData / "hdr" / "probulator_uffizi.hdr").string()},
                                   {"rotation", {{"axis", {1, 0, 0}}, {"degrees", 90}}},
                                   {"intensity", 0.5}}},
                        {"truth", {{"camera_path", {{"radius", 0.45}, {"height", 0.35}, {"start_degrees", -90}, {"degrees_per_frame", 5}}},
                                   {"bounces", 1}}}};
    std::ofstream(dir / "scene.json") << scene.dump(2);
    renderTruthAndCompare(dir, 2, 8);
    if (HasFatalFailure()) return;

    const cv::Mat output = cv::imread((dir / "hmd" / "frame.png").string(), cv::IMREAD_COLOR);
    const cv::Mat captured = cv::imread((dir / "world" / "captured" / "0001.png").string(), cv::IMREAD_COLOR);
    ASSERT_EQ(output.size(), captured.size());
    cv::Mat difference;
    cv::absdiff(output, captured, difference);
    double largest = 0;
    cv::minMaxLoc(difference.reshape(1), nullptr, &largest);
    EXPECT_LE(largest, 1.0);

    std::ifstream in(dir / "stats.json");
    const json error = json::parse(in).at("error");
    EXPECT_EQ(error["frames_compared"], 2);
    EXPECT_EQ(error["untouched_real"]["pixels"], 2 * 160 * 120);
    EXPECT_EQ(error["virtual"]["pixels"], 0);
    EXPECT_EQ(error["changed_real"]["pixels"], 0);
    // The camera model's own error: the captured frames (8-bit sRGB, radiance above 1 clipped) against
    // the truth, computed here. phantom-hmd's output is within one level of its input, so its mean
    // absolute error is within the mean size of one level (in linear light, at each value) of this.
    double squared = 0, absolute = 0, levelSteps = 0;
    size_t values = 0;
    for (int frame = 0; frame < 2; ++frame) {
        const std::string name = "000" + std::to_string(frame);
        const cv::Mat input = cv::imread((dir / "world" / "captured" / (name + ".png")).string(), cv::IMREAD_COLOR);
        const phantom::reference::LinearImage exact = phantom::reference::readLinearExr(dir / "world" / "truth" / (name + ".exr"));
        for (int y = 0; y < input.rows; ++y) {
            for (int x = 0; x < input.cols; ++x) {
                for (int c = 0; c < 3; ++c) {
                    const uint8_t level = input.at<cv::Vec3b>(y, x)[2 - c];
                    const double d = linearOf(level) - exact.rgb[size_t(y) * 160 + size_t(x)][c];
                    levelSteps += level < 255 ? linearOf(uint8_t(level + 1)) - linearOf(level) : linearOf(255) - linearOf(254);
                    squared += d * d;
                    absolute += std::abs(d);
                    ++values;
                }
            }
        }
    }
    const double cameraMae = absolute / double(values), cameraPsnr = 10 * std::log10(double(values) / squared);
    EXPECT_NEAR(error["frame"]["mae"].get<double>(), cameraMae, levelSteps / double(values)) << error.dump(2);
    EXPECT_NEAR(error["frame"]["psnr_db"].get<double>(), cameraPsnr, 0.5) << error.dump(2);
    EXPECT_GT(error["frame"]["ssim"].get<double>(), 0.9) << error.dump(2);
}

// Issue 11: with a lamp in the scene, the baked bunny was lit by the lamp alone (the lit path did not
// draw its SH light), so it came out nearly black where the truth shows it lit by the probe. Here
// the lamp is dim beside the probe: the bunny's mean radiance must match the truth's over the
// pixels the truth marks virtual, within what a shadowed order-3 transfer misses (the light
// bounced off the table, the probe's detail above order 3) and the truth's noise.
TEST(PhantomHmdCompare, ABakedObjectInALitSceneIsLitByTheProbeAsInTheTruth) {
    const fs::path dir = freshDirectory("truth-compare-lit-bunny");
    const json onTable = {{"marker", 0}, {"position", {0, 0, -0.0333}}, {"rotation", {{"axis", {1, 0, 0}}, {"degrees", 90}}}};
    json table = onTable;
    table["name"] = "table";
    table["mesh"] = (kScenes / "table.obj").string();
    table["albedo"] = {0.5, 0.5, 0.5};
    json bunny = onTable;
    bunny["name"] = "bunny";
    bunny["mesh"] = (kData / "meshes" / "probulator_bunny.obj").string();
    bunny["bake"] = "bunny.bake";
    bunny["albedo"] = {0.8, 0.75, 0.7};
    const json scene = {{"version", 1},
                        {"camera", {{"calibration", "demo"}}},
                        {"tracking", {{"decimate", 1}}},
                        {"markers", {{"tags", {{{"id", 0}, {"size", 0.16}}}}}},
                        {"phantoms", {table}},
                        {"probe", {{"file", (kData / "hdr" / "probulator_uffizi.hdr").string()},
                                   {"rotation", {{"axis", {1, 0, 0}}, {"degrees", 90}}},
                                   {"intensity", 0.35}}},
                        {"objects", {bunny}},
                        {"lights", {{{"name", "lamp"}, {"type", "point"}, {"intensity", 0.002}, {"position", {-0.2, 0.1, 0.35}}}}},
                        {"truth", {{"camera_path", {{"radius", 0.45}, {"height", 0.35}, {"start_degrees", -90}}}, {"bounces", 1}}}};
    std::ofstream(dir / "scene.json") << scene.dump(2);
    const auto bake = runProgram(PHANTOM_BAKE_PATH, (kData / "meshes" / "probulator_bunny.obj").string() +
                                                        " --out bunny.bake --order 3 --samples 32",
                                 dir);
    ASSERT_EQ(bake.exitCode, 0) << bake.output;
    renderTruthAndCompare(dir, 1, 16);
    if (HasFatalFailure()) return;

    const cv::Mat output = cv::imread((dir / "hmd" / "frame.png").string(), cv::IMREAD_COLOR);
    const phantom::reference::LinearImage exact = phantom::reference::readLinearExr(dir / "world" / "truth" / "0000.exr");
    const std::vector<phantom::reference::PixelRegion> regions =
        phantom::reference::readRegionMask(dir / "world" / "masks" / "0000.png", 160, 120);
    ASSERT_EQ(output.rows, 120);
    double rendered = 0, expected = 0;
    size_t pixels = 0;
    for (int y = 0; y < output.rows; ++y) {
        for (int x = 0; x < output.cols; ++x) {
            const size_t i = size_t(y) * 160 + size_t(x);
            if (regions[i] != phantom::reference::PixelRegion::Virtual) continue;
            for (int c = 0; c < 3; ++c) {
                rendered += linearOf(output.at<cv::Vec3b>(y, x)[2 - c]);
                expected += exact.rgb[i][c];
            }
            ++pixels;
        }
    }
    ASSERT_GT(pixels, 200u) << "the bunny should fill a few hundred pixels of the frame";
    EXPECT_NEAR(rendered / expected, 1.0, 0.2) << "mean radiance over the bunny: " << rendered / double(3 * pixels)
                                               << " rendered, " << expected / double(3 * pixels) << " in the truth";
    std::ifstream in(dir / "stats.json");
    const json error = json::parse(in).at("error");
    EXPECT_LT(error["virtual"]["mae"].get<double>(), 0.3 * expected / double(3 * pixels)) << error.dump(2);
}

TEST(PhantomHmdCompare, AMissingTruthIsNamed) {
    const fs::path dir = freshDirectory("truth-compare-missing");
    std::ofstream(dir / "scene.json") << R"({"version": 1, "markers": {"tags": [{"id": 0, "size": 0.16}]}})";
    const auto run = runProgram(PHANTOM_HMD_PATH, "--device llvmpipe --scene scene.json --frames 1 --compare nowhere", dir);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("--compare 'nowhere': not a directory"), std::string::npos) << run.output;
}

}  // namespace
