// phantom-bake probe as a user runs it: the JSON a tool would parse, and the errors.
#include "tests/apps/run_program.h"

#include <OpenEXR/ImfRgbaFile.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

namespace {

using phantom::testing::freshDirectory;
using phantom::testing::runProgram;

TEST(PhantomBakeProbe, JsonHasOrderCoefficientsAndConventions) {
    const auto dir = freshDirectory("bake-probe");
    auto run = runProgram(PHANTOM_BAKE_PATH, "probe '" PHANTOM_TEST_DATA "/hdr/openexr_KernerEnvCube.exr' --order 3 --json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json json = nlohmann::json::parse(run.output);
    EXPECT_EQ(json["order"], 3);
    EXPECT_EQ(json["layout"], "cube-strip");
    ASSERT_EQ(json["coefficients"].size(), 9u);
    for (const auto& c : json["coefficients"]) EXPECT_EQ(c.size(), 3u);
    EXPECT_EQ(json["conventions"]["condon_shortley_phase"], false);
    EXPECT_EQ(json["conventions"]["polar_axis"], "+z");
    EXPECT_GT(json["coefficients"][0][1].get<double>(), 0.0);
}

TEST(PhantomBakeProbe, AConstantProbeGivesTwoRootPi) {
    const auto dir = freshDirectory("bake-constant");
    {
        std::vector<Imf::Rgba> pixels(64 * 32, Imf::Rgba(1.0f, 1.0f, 1.0f, 1.0f));
        Imf::RgbaOutputFile file((dir / "white.exr").c_str(), 64, 32, Imf::WRITE_RGBA);
        file.setFrameBuffer(pixels.data(), 1, 64);
        file.writePixels(32);
    }
    auto run = runProgram(PHANTOM_BAKE_PATH, "probe white.exr --order 2 --json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json json = nlohmann::json::parse(run.output);
    EXPECT_NEAR(json["coefficients"][0][0].get<double>(), 2 * std::sqrt(std::numbers::pi), 1e-6);
    EXPECT_NEAR(json["coefficients"][2][0].get<double>(), 0.0, 1e-6);
}

TEST(PhantomBakeProbe, ANaNProbeFailsNamingTheFileAndPixel) {
    const auto dir = freshDirectory("bake-nan");
    {
        std::vector<Imf::Rgba> pixels(16 * 8, Imf::Rgba(1.0f, 1.0f, 1.0f, 1.0f));
        pixels[5 * 16 + 7].b = NAN;
        Imf::RgbaOutputFile file((dir / "bad.exr").c_str(), 16, 8, Imf::WRITE_RGBA);
        file.setFrameBuffer(pixels.data(), 1, 16);
        file.writePixels(8);
    }
    auto run = runProgram(PHANTOM_BAKE_PATH, "probe bad.exr", dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("'bad.exr' has a non-finite value (NaN) at pixel (7, 5) channel b"), std::string::npos)
        << run.output;
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "probe bad.exr --clamp-nonfinite", dir).exitCode, 0);
}

TEST(PhantomBakeProbe, UsageErrorsExitWithTwo) {
    const auto dir = freshDirectory("bake-usage");
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "probe x.exr --order 0", dir).exitCode, 2);
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "probe x.exr --window gauss", dir).exitCode, 2);
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "", dir).exitCode, 2);
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "--help", dir).exitCode, 0);
}

}  // namespace
