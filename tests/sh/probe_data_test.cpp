// Real probes (tests/data/hdr, copied from ../shared/data): irradiance from nine coefficients
// against the brute-force integral of the probe, the lat-long and cube versions of one scene, and
// bad files.
#include "engine/reference/irradiance_reference.h"
#include "engine/sh/irradiance.h"
#include "engine/sh/probe_io.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace phantom::sh {
namespace {

const std::filesystem::path kData = PHANTOM_TEST_DATA "/hdr";

struct IrradianceError {
    double mean = 0, max = 0;
};

IrradianceError irradianceError(const Probe& probe, const std::optional<DirectionalLight>& sun, int bands,
                                const std::vector<glm::dvec3>& normals, const std::vector<double>& truth) {
    const ShRgb e = convolveClampedCosine(project(probe, bands));
    IrradianceError error;
    for (size_t i = 0; i < normals.size(); ++i) {
        const double relative = std::abs(irradiance(e, sun, normals[i]).y - truth[i]) / truth[i];
        error.mean += relative / static_cast<double>(normals.size());
        error.max = std::max(error.max, relative);
    }
    return error;
}

struct ProbeBounds {
    const char* name;
    IrradianceError nine, nineWithSunExtracted, sixtyFour;
};

TEST(ProbeData, IrradianceAgainstTheBruteForceIntegral) {
    // Bounds a little above what was measured (the closing note has the figures): nine coefficients
    // alone do well on soft light and poorly under a hard sun (Kerner) or bright windows (Uffizi);
    // extracting the sun restores nine coefficients, and 64 coefficients converge on both.
    const ProbeBounds bounds[] = {{"probulator_uffizi.hdr", {0.09, 0.55}, {0.09, 0.55}, {0.010, 0.08}},
                                  {"openexr_KernerEnvLatLong.exr", {0.06, 0.30}, {0.016, 0.08}, {0.015, 0.11}}};
    const std::vector<glm::dvec3> normals = reference::spreadNormals(200);
    for (const ProbeBounds& bound : bounds) {
        const Probe original = loadProbe(kData / bound.name);
        const std::vector<double> truth = reference::bruteForceIrradiance(original, normals);
        const IrradianceError nine = irradianceError(original, std::nullopt, 3, normals, truth);
        const IrradianceError sixtyFour = irradianceError(original, std::nullopt, 8, normals, truth);
        Probe withoutSun = original;
        const std::optional<DirectionalLight> sun = extractSun(withoutSun, 200.0);
        const IrradianceError split = irradianceError(withoutSun, sun, 3, normals, truth);
        std::printf("%s: relative irradiance error, 9 coefficients mean %.2f%% max %.2f%%; 9 + extracted sun (%zu px) "
                    "mean %.2f%% max %.2f%%; 64 coefficients mean %.2f%% max %.2f%%\n",
                    bound.name, 100 * nine.mean, 100 * nine.max, sun ? sun->pixels : 0, 100 * split.mean,
                    100 * split.max, 100 * sixtyFour.mean, 100 * sixtyFour.max);
        EXPECT_LT(nine.mean, bound.nine.mean) << bound.name;
        EXPECT_LT(nine.max, bound.nine.max) << bound.name;
        EXPECT_LT(split.mean, bound.nineWithSunExtracted.mean) << bound.name;
        EXPECT_LT(split.max, bound.nineWithSunExtracted.max) << bound.name;
        EXPECT_LT(sixtyFour.mean, bound.sixtyFour.mean) << bound.name;
        EXPECT_LT(sixtyFour.max, bound.sixtyFour.max) << bound.name;
    }
}

TEST(ProbeData, KernerLatLongAndCubeGiveTheSameCoefficients) {
    const Probe latLong = loadProbe(kData / "openexr_KernerEnvLatLong.exr");
    const Probe cube = loadProbe(kData / "openexr_KernerEnvCube.exr");
    ASSERT_EQ(latLong.layout, ProbeLayout::LatLong);
    ASSERT_EQ(cube.layout, ProbeLayout::CubeStrip);
    const ShRgb a = project(latLong, 4), b = project(cube, 4);
    const double l00 = a.coefficients[0].y;
    double worst = 0;
    for (size_t i = 0; i < a.coefficients.size(); ++i) {
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.coefficients[i][c] - b.coefficients[i][c]));
    }
    std::printf("largest lat-long/cube difference over 16 coefficients: %.3f%% of L00\n", 100 * worst / l00);
    EXPECT_LT(worst, 0.01 * l00);
}

std::filesystem::path writeExr(const std::string& name, int width, int height, float poison, int px, int py) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
    std::vector<Imf::Rgba> pixels(size_t(width) * height, Imf::Rgba(0.5f, 0.5f, 0.5f, 1.0f));
    pixels[size_t(py) * width + px].g = poison;
    Imf::RgbaOutputFile file(path.c_str(), width, height, Imf::WRITE_RGBA);
    file.setFrameBuffer(pixels.data(), 1, size_t(width));
    file.writePixels(height);
    return path;
}

TEST(ProbeData, ANonFinitePixelIsRejectedWithItsPosition) {
    const auto path = writeExr("phantom-nan-probe.exr", 16, 8, NAN, 3, 2);
    try {
        loadProbe(path);
        FAIL() << "a NaN pixel was accepted";
    } catch (const ProbeError& error) {
        EXPECT_NE(std::string(error.what()).find("non-finite value (NaN) at pixel (3, 2) channel g"), std::string::npos)
            << error.what();
        EXPECT_NE(std::string(error.what()).find("phantom-nan-probe.exr"), std::string::npos);
    }
    ProbeLoadReport report;
    const Probe clamped = loadProbe(path, {true}, &report);
    EXPECT_EQ(report.nonFiniteClamped, 1u);
    EXPECT_EQ(clamped.pixel(3, 2).g, 0.0f);
}

TEST(ProbeData, NegativeAndHugeValuesAreReported) {
    const auto path = writeExr("phantom-odd-probe.exr", 16, 8, -2.0f, 1, 1);
    ProbeLoadReport report;
    const Probe probe = loadProbe(path, {}, &report);
    EXPECT_EQ(report.negativeClamped, 1u);
    EXPECT_EQ(probe.pixel(1, 1).g, 0.0f);
    // A 32-bit float probe keeps a sun beyond half-float range.
    const std::filesystem::path huge = std::filesystem::temp_directory_path() / "phantom-huge-probe.exr";
    {
        std::vector<float> pixels(16 * 8 * 3, 1.0f);
        pixels[3 * (2 * 16 + 5) + 1] = 1e6f;
        Imf::Header header(16, 8);
        for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
        Imf::OutputFile file(huge.c_str(), header);
        Imf::FrameBuffer frame;
        for (int c = 0; c < 3; ++c) {
            frame.insert(std::string(1, "RGB"[c]), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(pixels.data() + c),
                                                              3 * sizeof(float), 3 * sizeof(float) * 16));
        }
        file.setFrameBuffer(frame);
        file.writePixels(8);
    }
    EXPECT_EQ(loadProbe(huge, {}, &report).pixel(5, 2).g, 1e6f);
    EXPECT_EQ(report.aboveHalfMax, 1u);
}

TEST(ProbeData, UnreadableTruncatedAndMisshapenFilesAreClearErrors) {
    EXPECT_THROW(loadProbe("/nonexistent/probe.exr"), ProbeError);
    const auto truncated = std::filesystem::temp_directory_path() / "phantom-truncated.exr";
    {
        std::ifstream in(kData / "openexr_KernerEnvLatLong.exr", std::ios::binary);
        std::vector<char> bytes(4096);
        in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::ofstream(truncated, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    try {
        loadProbe(truncated);
        FAIL() << "a truncated file was accepted";
    } catch (const ProbeError& error) {
        EXPECT_NE(std::string(error.what()).find("phantom-truncated.exr"), std::string::npos) << error.what();
    }
    const auto misshapen = writeExr("phantom-misshapen.exr", 30, 7, 1.0f, 0, 0);
    EXPECT_THROW(loadProbe(misshapen), ProbeError);
}

}  // namespace
}  // namespace phantom::sh
