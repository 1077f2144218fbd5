// Lat-long pixel conventions per file (docs/sh-conventions.md): each real probe's coefficients
// against a projection written here from the convention's own pixel edges (OpenEXR's through
// Imf::LatLongMap itself), the files and overrides that choose each convention, and PFM input.
#include "engine/sh/probe_io.h"

#include <OpenEXR/ImfEnvmap.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace phantom::sh {
namespace {

constexpr double kPi = std::numbers::pi;
const std::filesystem::path kData = PHANTOM_TEST_DATA "/hdr";

// Bands 0-2 in closed form (Ramamoorthi & Hanrahan, no Condon-Shortley phase).
std::array<double, 9> nineBasis(double x, double y, double z) {
    const double c0 = 0.5 / std::sqrt(kPi), c1 = std::sqrt(3 / (4 * kPi)), c2 = 0.5 * std::sqrt(15 / kPi),
                 c20 = 0.25 * std::sqrt(5 / kPi), c22 = 0.25 * std::sqrt(15 / kPi);
    return {c0, c1 * y, c1 * z, c1 * x, c2 * x * y, c2 * y * z, c20 * (3 * z * z - 1), c2 * x * z, c22 * (x * x - y * y)};
}

struct Cell {
    double top, bottom, west, east;  // latitude and longitude edges, radians
    double x, y, z;                  // the direction of the pixel's centre
};

// Pixel (i, j) covers [i, i + 1] x [j, j + 1] / size of the image: u = 0 is longitude +pi, v = 0 the
// north pole.
Cell centredCell(uint32_t i, uint32_t j, uint32_t w, uint32_t h) {
    auto longitude = [&](double u) { return kPi - 2 * kPi * u; };
    auto latitude = [&](double v) { return kPi / 2 - kPi * v; };
    const double lon = longitude((i + 0.5) / w), lat = latitude((j + 0.5) / h);
    return {latitude(double(j) / h), latitude(double(j + 1) / h), longitude(double(i) / w), longitude(double(i + 1) / w),
            std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat)};
}

// OpenEXR's cells from Imf::LatLongMap: the centre is the pixel position, the edges half a pixel
// away, cut at the poles and the seam.
Cell openExrCell(uint32_t i, uint32_t j, uint32_t w, uint32_t h) {
    const Imath::Box2i window(Imath::V2i(0, 0), Imath::V2i(int(w) - 1, int(h) - 1));
    auto at = [&](double x, double y) { return Imf::LatLongMap::latLong(window, Imath::V2f(float(x), float(y))); };
    const Imath::V3f d = Imf::LatLongMap::direction(window, Imath::V2f(float(i), float(j)));
    return {std::min<double>(kPi / 2, at(i, j - 0.5).x), std::max<double>(-kPi / 2, at(i, j + 0.5).x),
            std::min<double>(kPi, at(i - 0.5, j).y), std::max<double>(-kPi, at(i + 0.5, j).y), d.x, d.y, d.z};
}

// Nine coefficients, each pixel weighted by the exact solid angle of its cell:
// (west - east) (sin top - sin bottom).
std::array<glm::dvec3, 9> independentNine(const Probe& probe, LatLongPixels pixels) {
    std::array<glm::dvec3, 9> sum{};
    for (uint32_t j = 0; j < probe.height; ++j) {
        for (uint32_t i = 0; i < probe.width; ++i) {
            const Cell c = pixels == LatLongPixels::Centred ? centredCell(i, j, probe.width, probe.height)
                                                            : openExrCell(i, j, probe.width, probe.height);
            const double solidAngle = (c.west - c.east) * (std::sin(c.top) - std::sin(c.bottom));
            const double length = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
            const std::array<double, 9> y = nineBasis(c.x / length, c.y / length, c.z / length);
            const glm::dvec3 radiance = glm::dvec3(probe.pixel(i, j)) * solidAngle;
            for (size_t k = 0; k < 9; ++k) sum[k] += radiance * y[k];
        }
    }
    return sum;
}

double largestDifference(const ShRgb& a, const std::array<glm::dvec3, 9>& b) {
    double worst = 0;
    for (size_t k = 0; k < 9; ++k) {
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.coefficients[k][c] - b[k][c]));
    }
    return worst;
}

double bandPower(const std::array<glm::dvec3, 9>& c, int l) {
    double power = 0;
    for (int k = l * l; k < (l + 1) * (l + 1); ++k) power += c[k].y * c[k].y;
    return power;
}

struct RealProbe {
    const char* name;
    LatLongPixels expected;
};

TEST(LatLongConvention, RealProbesMatchTheirConventionsOwnProjection) {
    for (const RealProbe& real : {RealProbe{"probulator_uffizi.hdr", LatLongPixels::Centred},
                                  RealProbe{"openexr_KernerEnvLatLong.exr", LatLongPixels::OpenExr}}) {
        const Probe probe = loadProbe(kData / real.name);
        ASSERT_EQ(probe.layout, ProbeLayout::LatLong) << real.name;
        EXPECT_EQ(probe.latLongPixels, real.expected) << real.name;
        const ShRgb got = project(probe, 3);
        const std::array<glm::dvec3, 9> own = independentNine(probe, real.expected);
        const LatLongPixels other = real.expected == LatLongPixels::Centred ? LatLongPixels::OpenExr : LatLongPixels::Centred;
        const std::array<glm::dvec3, 9> wrong = independentNine(probe, other);
        const double l00 = own[0].y;
        const double agreement = largestDifference(got, own) / l00, apart = largestDifference(got, wrong) / l00;
        std::printf("%s (%ux%u, %s): against its convention %.2e of L00, against the other %.2e; band 0 power %+.2f%%, "
                    "band 1 power %+.2f%% of band 0's (other minus own)\n",
                    real.name, probe.width, probe.height, latLongPixelsName(real.expected), agreement, apart,
                    100 * (bandPower(wrong, 0) - bandPower(own, 0)) / bandPower(own, 0),
                    100 * (bandPower(wrong, 1) - bandPower(own, 1)) / bandPower(own, 0));
        // OpenEXR's cells come from its float mapping: about 1e-7 per edge.
        EXPECT_LT(agreement, 1e-5) << real.name;
        EXPECT_GT(apart, 100 * 1e-5) << real.name;
        // And the override: read under the other convention, the projection follows it.
        ProbeLoadOptions options;
        options.latLongPixels = other;
        EXPECT_LT(largestDifference(project(loadProbe(kData / real.name, options), 3), wrong) / l00, 1e-5) << real.name;
    }
}

TEST(LatLongConvention, KernerLatLongAndCubeAgreeOnlyUnderOpenExrsConvention) {
    const ShRgb cube = project(loadProbe(kData / "openexr_KernerEnvCube.exr"), 4);
    ProbeLoadOptions centred;
    centred.latLongPixels = LatLongPixels::Centred;
    const ShRgb right = project(loadProbe(kData / "openexr_KernerEnvLatLong.exr"), 4);
    const ShRgb wrong = project(loadProbe(kData / "openexr_KernerEnvLatLong.exr", centred), 4);
    auto apart = [&](const ShRgb& latLong) {
        double worst = 0;
        for (size_t i = 0; i < cube.coefficients.size(); ++i) {
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(latLong.coefficients[i][c] - cube.coefficients[i][c]));
        }
        return worst / cube.coefficients[0].y;
    };
    std::printf("Kerner lat-long against cube, 16 coefficients: %.3f%% of L00 as OpenEXR, %.3f%% read centred\n",
                100 * apart(right), 100 * apart(wrong));
    EXPECT_LT(apart(right), 0.001);
    EXPECT_GT(apart(wrong), 2 * apart(right));
}

std::filesystem::path writeRgbaExr(const std::string& name, bool envmapAttribute) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
    std::vector<Imf::Rgba> pixels(32 * 16, Imf::Rgba(1.0f, 1.0f, 1.0f, 1.0f));
    Imf::Header header(32, 16);
    if (envmapAttribute) Imf::addEnvmap(header, Imf::ENVMAP_LATLONG);
    Imf::RgbaOutputFile file(path.c_str(), header, Imf::WRITE_RGBA);
    file.setFrameBuffer(pixels.data(), 1, 32);
    file.writePixels(16);
    return path;
}

TEST(LatLongConvention, TheEnvmapAttributeChoosesOpenExrAndItsAbsenceCentred) {
    EXPECT_EQ(loadProbe(writeRgbaExr("phantom-with-envmap.exr", true)).latLongPixels, LatLongPixels::OpenExr);
    EXPECT_EQ(loadProbe(writeRgbaExr("phantom-plain.exr", false)).latLongPixels, LatLongPixels::Centred);
}

TEST(LatLongConvention, OverridesThatDoNotFitAreClearErrors) {
    const std::filesystem::path plain = writeRgbaExr("phantom-override.exr", false);
    ProbeLoadOptions strip;
    strip.layout = ProbeLayout::CubeStrip;
    EXPECT_THROW(loadProbe(plain, strip), ProbeError);
    ProbeLoadOptions conventionOnCube;
    conventionOnCube.latLongPixels = LatLongPixels::OpenExr;
    try {
        loadProbe(kData / "openexr_KernerEnvCube.exr", conventionOnCube);
        FAIL() << "a lat-long convention was accepted for a cube map";
    } catch (const ProbeError& error) {
        EXPECT_NE(std::string(error.what()).find("openexr_KernerEnvCube.exr"), std::string::npos) << error.what();
    }
    ProbeLoadOptions angular;
    angular.layout = ProbeLayout::AngularMap;
    EXPECT_THROW(loadProbe(plain, angular), ProbeError);
    EXPECT_EQ(parseLatLongPixels("centred"), LatLongPixels::Centred);
    EXPECT_EQ(parseProbeLayout("cube-cross"), ProbeLayout::CubeCross);
    EXPECT_THROW(parseLatLongPixels("center"), ProbeError);
}

// A 4x2 PFM written here, little- or big-endian, rows bottom to top: pixel (x, y) of the image has
// red x, green y and blue 7.
std::filesystem::path writePfm(const std::string& name, bool littleEndian, size_t cutBytes = 0) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
    std::string bytes = std::string("PF\n4 2\n") + (littleEndian ? "-1.0" : "1.0") + "\n";
    for (int fileRow = 0; fileRow < 2; ++fileRow) {
        const int y = 1 - fileRow;
        for (int x = 0; x < 4; ++x) {
            for (float v : {float(x), float(y), 7.0f}) {
                uint32_t word = std::bit_cast<uint32_t>(v);
                for (int b = 0; b < 4; ++b) bytes += char(littleEndian ? word >> (8 * b) : word >> (8 * (3 - b)));
            }
        }
    }
    bytes.resize(bytes.size() - cutBytes);
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

TEST(LatLongConvention, PfmProbesAreReadCentredInEitherByteOrder) {
    for (bool little : {true, false}) {
        const Probe probe = loadProbe(writePfm(little ? "phantom-le.pfm" : "phantom-be.pfm", little));
        EXPECT_EQ(probe.layout, ProbeLayout::LatLong);
        EXPECT_EQ(probe.latLongPixels, LatLongPixels::Centred);
        for (uint32_t y = 0; y < 2; ++y) {
            for (uint32_t x = 0; x < 4; ++x) EXPECT_EQ(probe.pixel(x, y), glm::vec3(float(x), float(y), 7.0f)) << x << "," << y;
        }
    }
    try {
        loadProbe(writePfm("phantom-cut.pfm", true, 5));
        FAIL() << "a truncated PFM was accepted";
    } catch (const ProbeError& error) {
        EXPECT_NE(std::string(error.what()).find("phantom-cut.pfm' is truncated"), std::string::npos) << error.what();
    }
    const std::filesystem::path text = std::filesystem::temp_directory_path() / "phantom-not.pfm";
    std::ofstream(text) << "P6\n4 2\n255\n";
    EXPECT_THROW(loadProbe(text), ProbeError);
}

}  // namespace
}  // namespace phantom::sh
