// The separable lat-long projection (latlong_projection.h) against the per-texel double projection
// on real probes under both conventions, and against closed-form integrals.
#include "engine/sh/latlong_projection.h"
#include "engine/sh/probe_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

namespace phantom::sh {
namespace {

constexpr double kPi = std::numbers::pi;
const std::filesystem::path kData = PHANTOM_TEST_DATA "/hdr";

double largestDifferenceOfL00(const ShRgb& a, const ShRgb& b) {
    double worst = 0;
    for (size_t i = 0; i < a.coefficients.size(); ++i) {
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.coefficients[i][c] - b.coefficients[i][c]));
    }
    return worst / std::abs(b.coefficients[0].y);
}

TEST(LatLongProjection, MatchesThePerTexelDoubleProjectionWithin1e6OfL00) {
    for (const char* name : {"openexr_KernerEnvLatLong.exr", "probulator_uffizi.hdr"}) {
        for (LatLongPixels pixels : {LatLongPixels::OpenExr, LatLongPixels::Centred}) {
            ProbeLoadOptions options;
            options.latLongPixels = pixels;
            const Probe probe = loadProbe(kData / name, options);
            for (int bands : {1, 3, 8, 16}) {
                const double error = largestDifferenceOfL00(projectLatLong(probe, bands), projectTexels(probe, bands));
                std::printf("%s %s, %d bands: %.2e of L00\n", name, latLongPixelsName(pixels), bands, error);
                EXPECT_LT(error, 1e-6) << name << " " << latLongPixelsName(pixels) << " " << bands;
            }
        }
    }
}

Probe uniform(uint32_t w, uint32_t h, LatLongPixels pixels, bool upperHalfOnly) {
    Probe probe;
    probe.source = "synthetic";
    probe.width = w;
    probe.height = h;
    probe.latLongPixels = pixels;
    probe.rgb.assign(3 * size_t{w} * h, 0.0f);
    const uint32_t rows = upperHalfOnly ? h / 2 : h;
    std::fill(probe.rgb.begin(), probe.rgb.begin() + 3 * size_t{w} * rows, 1.0f);
    return probe;
}

TEST(LatLongProjection, RecoversClosedFormIntegrals) {
    // A constant 1: L00 = sqrt(4 pi) exactly for either convention (the cells tile the sphere); the
    // rest 0 up to the midpoint rule in latitude (the basis is taken at the pixel centres).
    for (LatLongPixels pixels : {LatLongPixels::OpenExr, LatLongPixels::Centred}) {
        const ShRgb sh = projectLatLong(uniform(96, 48, pixels, false), 6);
        EXPECT_NEAR(sh.coefficients[0].x, 2 * std::sqrt(kPi), 1e-6);
        for (size_t i = 1; i < sh.coefficients.size(); ++i) EXPECT_NEAR(sh.coefficients[i].x, 0.0, 2e-3) << i;
    }
    // 1 above the equator (centred rows of an even height stop on it): L00 = Y00 2 pi = sqrt(pi), and
    // by symmetry about +y only the zonal terms about +y survive: the m = 0 terms of x and z vanish.
    const ShRgb upper = projectLatLong(uniform(128, 64, LatLongPixels::Centred, true), 3);
    EXPECT_NEAR(upper.coefficients[0].x, std::sqrt(kPi), 1e-6);
    EXPECT_NEAR(upper.coefficients[coefficientIndex(1, 0)].x, 0.0, 1e-6);  // z
    EXPECT_NEAR(upper.coefficients[coefficientIndex(1, 1)].x, 0.0, 1e-6);  // x
    // The y term: c integral of y over the upper hemisphere = c pi, up to the midpoint rule in latitude.
    EXPECT_NEAR(upper.coefficients[coefficientIndex(1, -1)].x, std::sqrt(3 / (4 * kPi)) * kPi, 1e-3);
}

TEST(LatLongProjection, RefusesWhatItCannotProject) {
    Probe cube = uniform(16, 96, LatLongPixels::OpenExr, false);
    cube.layout = ProbeLayout::CubeStrip;
    EXPECT_THROW(projectLatLong(cube, 3), std::invalid_argument);
    EXPECT_THROW(projectLatLong(uniform(16, 8, LatLongPixels::Centred, false), 0), std::invalid_argument);
    EXPECT_THROW(projectLatLong(uniform(16, 8, LatLongPixels::Centred, false), kMaxBands + 1), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::sh
