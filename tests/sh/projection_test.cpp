// Probe mappings and projection: solid angles, agreement with OpenEXR's own mapping functions, and
// analytic functions recovered from synthetic probes.
#include "engine/sh/basis.h"
#include "engine/sh/probe.h"

#include <OpenEXR/ImfEnvmap.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace phantom::sh {
namespace {

constexpr double kPi = std::numbers::pi;

Probe synthesize(ProbeLayout layout, uint32_t width, uint32_t height,
                 const std::function<glm::dvec3(const glm::dvec3&)>& radiance) {
    Probe probe;
    probe.source = "synthetic";
    probe.layout = layout;
    probe.width = width;
    probe.height = height;
    probe.rgb.assign(3 * size_t{width} * height, 0.0f);
    forEachTexel(probe, [&](uint32_t x, uint32_t y, const glm::dvec3& d, double) {
        const glm::dvec3 v = radiance(d);
        float* out = &probe.rgb[3 * (size_t{y} * width + x)];
        out[0] = static_cast<float>(v.x);
        out[1] = static_cast<float>(v.y);
        out[2] = static_cast<float>(v.z);
    });
    return probe;
}

double totalSolidAngle(const Probe& probe) {
    double total = 0;
    forEachTexel(probe, [&](uint32_t, uint32_t, const glm::dvec3&, double w) { total += w; });
    return total;
}

TEST(ProbeMapping, SolidAnglesSumToTheSphere) {
    Probe latLong{"", ProbeLayout::LatLong, 64, 32, {}};
    Probe cube{"", ProbeLayout::CubeStrip, 16, 96, {}};
    Probe angular{"", ProbeLayout::AngularMap, 128, 128, {}};
    Probe cross{"", ProbeLayout::CubeCross, 64, 48, {}};
    EXPECT_NEAR(totalSolidAngle(cross), 4 * kPi, 1e-12);
    EXPECT_NEAR(totalSolidAngle(latLong), 4 * kPi, 1e-12);
    EXPECT_NEAR(totalSolidAngle(cube), 4 * kPi, 1e-12);
    EXPECT_NEAR(totalSolidAngle(angular), 4 * kPi, 4 * kPi * 2e-3);  // the rim is sub-sampled
}

TEST(ProbeMapping, LatLongAgreesWithOpenExrAndTheOrientationMap) {
    // OpenEXR's own LatLongMap on the data window of openexr_OrientationLatLong.exr (1024 x 512).
    const Imath::Box2i window(Imath::V2i(0, 0), Imath::V2i(1023, 511));
    for (int y = 0; y < 512; y += 7) {
        for (int x = 0; x < 1024; x += 13) {
            const Imath::V3f want = Imf::LatLongMap::direction(window, Imath::V2f(float(x), float(y)));
            const glm::dvec3 got = latLongDirection(x, y, 1024, 512);
            EXPECT_NEAR(got.x, want.x, 1e-5);
            EXPECT_NEAR(got.y, want.y, 1e-5);
            EXPECT_NEAR(got.z, want.z, 1e-5);
        }
    }
    // Where the orientation map prints its axis labels: +Z at the centre, +X a quarter in, -X at
    // three quarters, +Y along the top row.
    auto near = [](glm::dvec3 a, glm::dvec3 b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z) < 1e-3; };
    EXPECT_TRUE(near(latLongDirection(511.5, 255.5, 1024, 512), {0, 0, 1}));
    EXPECT_TRUE(near(latLongDirection(255.75, 255.5, 1024, 512), {1, 0, 0}));
    EXPECT_TRUE(near(latLongDirection(767.25, 255.5, 1024, 512), {-1, 0, 0}));
    EXPECT_TRUE(near(latLongDirection(100, 0, 1024, 512), {0, 1, 0}));
}

TEST(ProbeMapping, CubeStripAgreesWithOpenExr) {
    const uint32_t size = 16;
    const Imath::Box2i window(Imath::V2i(0, 0), Imath::V2i(size - 1, 6 * size - 1));
    // For every face position, OpenEXR says which pixel it is and where it looks.
    std::vector<glm::dvec3> expected(size_t{size} * 6 * size);
    for (int face = 0; face < 6; ++face) {
        for (uint32_t j = 0; j < size; ++j) {
            for (uint32_t i = 0; i < size; ++i) {
                const Imath::V2f inFace{static_cast<float>(i), static_cast<float>(j)};
                const Imath::V2f pixel = Imf::CubeMap::pixelPosition(Imf::CubeMapFace(face), window, inFace);
                Imath::V3f d = Imf::CubeMap::direction(Imf::CubeMapFace(face), window, inFace).normalized();
                expected[size_t(pixel.y) * size + size_t(pixel.x)] = {d.x, d.y, d.z};
            }
        }
    }
    Probe cube{"", ProbeLayout::CubeStrip, size, 6 * size, {}};
    size_t visited = 0;
    forEachTexel(cube, [&](uint32_t x, uint32_t y, const glm::dvec3& d, double) {
        const glm::dvec3 want = expected[size_t{y} * size + x];
        EXPECT_NEAR(d.x, want.x, 1e-6) << x << "," << y;
        EXPECT_NEAR(d.y, want.y, 1e-6) << x << "," << y;
        EXPECT_NEAR(d.z, want.z, 1e-6) << x << "," << y;
        ++visited;
    });
    EXPECT_EQ(visited, size_t{size} * 6 * size);
}

TEST(ProbeMapping, CrossSeamsThatTouchInTheImageTouchOnTheCube) {
    // Neighbouring pixels across a seam of the unfolded cube must look in neighbouring directions
    // (about one pixel apart), and the centre face looks along +z with +y up, like the lat-long map.
    const uint32_t s = 32;
    Probe cross{"", ProbeLayout::CubeCross, 4 * s, 3 * s, {}};
    std::vector<glm::dvec3> direction(size_t{4 * s} * 3 * s, glm::dvec3(0.0));
    std::vector<bool> used(direction.size(), false);
    forEachTexel(cross, [&](uint32_t x, uint32_t y, const glm::dvec3& d, double) {
        direction[size_t{y} * 4 * s + x] = d;
        used[size_t{y} * 4 * s + x] = true;
    });
    const double pixel = std::atan(2.0 / s);  // the largest angle one pixel spans
    size_t seams = 0;
    for (uint32_t y = 0; y < 3 * s; ++y) {
        for (uint32_t x = 0; x + 1 < 4 * s; ++x) {
            const size_t a = size_t{y} * 4 * s + x;
            for (size_t b : {a + 1, a + 4 * s}) {
                if (b >= direction.size() || !used[a] || !used[b]) continue;
                const bool crossesSeam = (b == a + 1) ? (x + 1) % s == 0 : (y + 1) % s == 0;
                if (!crossesSeam) continue;
                const double angle = std::acos(std::min(1.0, glm::dot(direction[a], direction[b])));
                EXPECT_LT(angle, 1.5 * pixel) << "seam at pixel (" << x << ", " << y << ")";
                ++seams;
            }
        }
    }
    EXPECT_EQ(seams, size_t{5} * s);  // +X|+Z, +Z|-X, -X|-Z across; +Y/+Z and +Z/-Y down
    const glm::dvec3 centre = direction[size_t{s + s / 2} * 4 * s + s + s / 2];
    EXPECT_GT(centre.z, 0.99);
    EXPECT_GT(direction[size_t{s} * 4 * s + s + s / 2].y, direction[size_t{2 * s - 1} * 4 * s + s + s / 2].y);
}

TEST(ShProjection, RecoversConstantClampedCosineAndSingleBasisFunctions) {
    const int bands = 8;
    for (ProbeLayout layout : {ProbeLayout::LatLong, ProbeLayout::CubeStrip, ProbeLayout::CubeCross, ProbeLayout::AngularMap}) {
        const uint32_t w = layout == ProbeLayout::CubeStrip ? 128 : 512;
        const uint32_t h = layout == ProbeLayout::LatLong    ? 256
                           : layout == ProbeLayout::CubeStrip ? 768
                           : layout == ProbeLayout::CubeCross ? 384
                                                               : 512;
        const double tolerance = layout == ProbeLayout::AngularMap ? 2e-2 : 2e-3;
        // A constant 1: only L00 = sqrt(4 pi).
        ShRgb constant = project(synthesize(layout, w, h, [](const glm::dvec3&) { return glm::dvec3(1.0); }), bands);
        EXPECT_NEAR(constant.coefficients[0].x, 2 * std::sqrt(kPi), tolerance);
        for (size_t i = 1; i < constant.coefficients.size(); ++i) EXPECT_NEAR(constant.coefficients[i].x, 0, tolerance);

        // max(0, a . d): zonal about a, band coefficients k_l Y_lm(a) with k_0 = sqrt(pi)/2 / Y_00,
        // k_1 = sqrt(pi/3) / Y_10(z), k_2 = sqrt(5 pi)/8 / Y_20(z), and 0 for odd l > 1.
        const glm::dvec3 axis = glm::dvec3(0.3, 0.8, -0.5) / std::sqrt(0.98);
        ShRgb cosine = project(synthesize(layout, w, h, [&](const glm::dvec3& d) {
                                   return glm::dvec3(std::max(0.0, axis.x * d.x + axis.y * d.y + axis.z * d.z));
                               }),
                               bands);
        std::vector<double> ya(coefficientCount(bands));
        evaluateBasis(bands, axis, ya);
        const double zonal[3] = {std::sqrt(kPi) / 2 / (0.5 / std::sqrt(kPi)), std::sqrt(kPi / 3) / std::sqrt(3 / (4 * kPi)),
                                 std::sqrt(5 * kPi) / 8 / std::sqrt(5 / (4 * kPi))};
        for (int l = 0; l < 3; ++l) {
            for (int m = -l; m <= l; ++m) {
                EXPECT_NEAR(cosine.coefficients[coefficientIndex(l, m)].x, zonal[l] * ya[coefficientIndex(l, m)], tolerance)
                    << l << "," << m;
            }
        }
        for (int m = -3; m <= 3; ++m) EXPECT_NEAR(cosine.coefficients[coefficientIndex(3, m)].x, 0, tolerance);

        // Single basis functions up to band 7 come back as unit vectors.
        for (auto [l, m] : {std::pair{1, -1}, {2, 1}, {4, -3}, {5, 0}, {7, 7}, {7, -6}}) {
            const size_t index = coefficientIndex(l, m);
            std::vector<double> y(coefficientCount(bands));
            ShRgb one = project(synthesize(layout, w, h, [&](const glm::dvec3& d) {
                                    evaluateBasis(bands, d, y);
                                    return glm::dvec3(y[index]);
                                }),
                                bands);
            for (size_t i = 0; i < one.coefficients.size(); ++i) {
                EXPECT_NEAR(one.coefficients[i].x, i == index ? 1.0 : 0.0, tolerance) << "Y" << l << "," << m << " -> " << i;
            }
        }
    }
}

}  // namespace
}  // namespace phantom::sh
