// phantom-bake probe as a user runs it: the JSON a tool would parse, and the errors.
#include "engine/bake/transfer_file.h"
#include "tests/apps/run_program.h"
#include "tests/bake/test_meshes.h"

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

TEST(PhantomBakeProbe, JsonSaysWhichLatLongConventionWasUsed) {
    const auto dir = freshDirectory("bake-convention");
    const std::string uffizi = "probe '" PHANTOM_TEST_DATA "/hdr/probulator_uffizi.hdr' --json";
    auto run = runProgram(PHANTOM_BAKE_PATH, uffizi, dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json centred = nlohmann::json::parse(run.output);
    EXPECT_EQ(centred["layout"], "latlong");
    EXPECT_EQ(centred["conventions"]["latlong_pixels"], "centred");
    run = runProgram(PHANTOM_BAKE_PATH, uffizi + " --convention openexr", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json openexr = nlohmann::json::parse(run.output);
    EXPECT_EQ(openexr["conventions"]["latlong_pixels"], "openexr");
    // Half a pixel and the edge cells change L00 of this 256x128 probe by a few percent.
    const double a = centred["coefficients"][0][1].get<double>(), b = openexr["coefficients"][0][1].get<double>();
    EXPECT_GT(std::abs(a - b), 0.01 * a);
    run = runProgram(PHANTOM_BAKE_PATH, "probe '" PHANTOM_TEST_DATA "/hdr/openexr_KernerEnvLatLong.exr' --json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(nlohmann::json::parse(run.output)["conventions"]["latlong_pixels"], "openexr");
    run = runProgram(PHANTOM_BAKE_PATH, "probe '" PHANTOM_TEST_DATA "/hdr/openexr_KernerEnvCube.exr' --json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(nlohmann::json::parse(run.output)["conventions"]["latlong_pixels"].is_null());
    run = runProgram(PHANTOM_BAKE_PATH, "probe '" PHANTOM_TEST_DATA "/hdr/openexr_KernerEnvCube.exr' --convention centred", dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("openexr_KernerEnvCube.exr"), std::string::npos) << run.output;
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, uffizi + " --convention center", dir).exitCode, 2);
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, uffizi + " --layout cube-strip", dir).exitCode, 1);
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

namespace {

using phantom::testing::freshDirectory;
using phantom::testing::runProgram;

void writeObj(const std::filesystem::path& path, const phantom::scene::Mesh& mesh) {
    std::ofstream out(path);
    for (const auto& p : mesh.positions) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        out << "f " << mesh.indices[t] + 1 << " " << mesh.indices[t + 1] + 1 << " " << mesh.indices[t + 2] + 1 << "\n";
    }
}

std::vector<char> bytesOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PhantomBake, ShardsMergeBitIdenticalAndThreadsDoNotMatter) {
    const auto dir = freshDirectory("bake-shards");
    const std::string mesh = "'" PHANTOM_SHARED_MESH "'";
    ASSERT_EQ(runProgram(PHANTOM_BAKE_PATH, mesh + " --out whole.bake --samples 64 --threads 1", dir).exitCode, 0);
    ASSERT_EQ(runProgram(PHANTOM_BAKE_PATH, mesh + " --out threads.bake --samples 64 --threads 3", dir).exitCode, 0);
    EXPECT_EQ(bytesOf(dir / "whole.bake"), bytesOf(dir / "threads.bake"));
    for (int i = 0; i < 3; ++i) {
        ASSERT_EQ(runProgram(PHANTOM_BAKE_PATH, mesh + " --samples 64 --shard " + std::to_string(i) + "/3 --out s" +
                                                    std::to_string(i) + ".bake",
                             dir)
                      .exitCode,
                  0);
    }
    auto merge = runProgram(PHANTOM_BAKE_PATH, "merge s1.bake s2.bake s0.bake --out merged.bake", dir);
    ASSERT_EQ(merge.exitCode, 0) << merge.output;
    EXPECT_EQ(bytesOf(dir / "merged.bake"), bytesOf(dir / "whole.bake"));
    auto info = runProgram(PHANTOM_BAKE_PATH, "info merged.bake", dir);
    EXPECT_EQ(info.exitCode, 0);
    EXPECT_NE(info.output.find("transfer: shadowed"), std::string::npos) << info.output;
    EXPECT_NE(runProgram(PHANTOM_BAKE_PATH, "merge s0.bake s2.bake --out gap.bake", dir).exitCode, 0);
    EXPECT_FALSE(std::filesystem::exists(dir / "gap.bake"));
}

TEST(PhantomBake, ReceiverRatioUnderASphereMatchesTheAnalyticCap) {
    const auto dir = freshDirectory("bake-receiver");
    writeObj(dir / "plane.obj", phantom::testing::makeGrid(2.0f, 8, 0.0f));
    writeObj(dir / "ball.obj", phantom::testing::makeSphere({0, 1, 0}, 0.5f, 24, 48));
    auto run = runProgram(PHANTOM_BAKE_PATH, "ball.obj --receiver plane.obj --samples 16384 --out ratios.bake", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const phantom::bake::BakeFile file = phantom::bake::readBakeFile(dir / "ratios.bake");
    EXPECT_EQ(file.header.kind, 1u);
    EXPECT_EQ(file.header.floatsPerVertex, 19u);
    // Below the centre the sphere hides a cap of half-angle a (sin a = 1/2) about the normal:
    // the ratio of cosine-weighted visibility is 1 - sin^2 a = 0.75. Far corners are unshadowed.
    const size_t centre = 4 * 9 + 4;
    EXPECT_NEAR(file.payload[centre * 19], 0.75f, 3e-3f);
    EXPECT_GT(file.payload[0], 0.97f);
    for (size_t v = 0; v < file.header.vertexCount; ++v) {
        EXPECT_GE(file.payload[v * 19], 0.0f);
        EXPECT_LE(file.payload[v * 19], 1.0f);
    }
}

TEST(PhantomBake, BadMeshesAndSettingsAreClearErrors) {
    const auto dir = freshDirectory("bake-bad");
    {
        std::ofstream(dir / "broken.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 7\nthis is not obj\n";
        std::ofstream(dir / "empty.obj") << "# nothing\n";
    }
    auto missing = runProgram(PHANTOM_BAKE_PATH, "nowhere.obj --out x.bake", dir);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.output.find("nowhere.obj"), std::string::npos) << missing.output;
    auto broken = runProgram(PHANTOM_BAKE_PATH, "broken.obj --out x.bake", dir);
    EXPECT_EQ(broken.exitCode, 1) << broken.output;
    EXPECT_NE(broken.output.find("broken.obj"), std::string::npos) << broken.output;
    auto empty = runProgram(PHANTOM_BAKE_PATH, "empty.obj --out x.bake", dir);
    EXPECT_EQ(empty.exitCode, 1) << empty.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.bake"));
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "'" PHANTOM_SHARED_MESH "' --out x.bake --shard 3/3", dir).exitCode, 2);
    EXPECT_EQ(runProgram(PHANTOM_BAKE_PATH, "'" PHANTOM_SHARED_MESH "' --out x.bake --transfer ambient", dir).exitCode, 2);
    auto corrupt = runProgram(PHANTOM_BAKE_PATH, "info broken.obj", dir);
    EXPECT_EQ(corrupt.exitCode, 1);
    EXPECT_NE(corrupt.output.find("is not a phantom bake file"), std::string::npos) << corrupt.output;
}

}  // namespace
