// Rotation of coefficients, the clamped-cosine bands against Ramamoorthi & Hanrahan's published
// constants, windows, and sun extraction keeping irradiance non-negative under a 1e5 sun.
#include "engine/reference/irradiance_reference.h"
#include "engine/sh/basis.h"
#include "engine/sh/irradiance.h"
#include "engine/sh/quadrature.h"
#include "engine/sh/rotation.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace phantom::sh {
namespace {

constexpr double kPi = std::numbers::pi;

ShRgb randomSh(int bands, unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> normal;
    ShRgb sh;
    sh.bands = bands;
    for (size_t i = 0; i < coefficientCount(bands); ++i) sh.coefficients.emplace_back(normal(random), normal(random), normal(random));
    return sh;
}

glm::dmat3 someRotation() {
    return glm::dmat3(glm::rotate(glm::dmat4(1.0), 1.1, glm::normalize(glm::dvec3(0.2, -0.7, 0.4))));
}

TEST(GaussLegendreRule, IntegratesMonomialsExactly) {
    const GaussLegendre rule = gaussLegendre(9);
    for (int degree = 0; degree <= 17; ++degree) {
        double sum = 0;
        for (size_t i = 0; i < rule.nodes.size(); ++i) sum += rule.weights[i] * std::pow(rule.nodes[i], degree);
        EXPECT_NEAR(sum, degree % 2 ? 0.0 : 2.0 / (degree + 1), 1e-14) << degree;
    }
}

TEST(ShRotation, RotatedCoefficientsEvaluateToTheRotatedFunction) {
    const ShRgb f = randomSh(8, 1);
    const glm::dmat3 r = someRotation();
    const ShRgb g = rotate(f, r);
    std::mt19937 random(2);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 200; ++trial) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)));
        const glm::dvec3 want = evaluate(f, glm::transpose(r) * d), got = evaluate(g, d);
        EXPECT_NEAR(got.x, want.x, 1e-9);
        EXPECT_NEAR(got.z, want.z, 1e-9);
    }
}

TEST(ShRotation, RotateThenProjectEqualsProjectThenRotate) {
    // Project f o R^T with an exact product quadrature and compare with rotate(project(f)).
    const int bands = 8;
    const ShRgb f = randomSh(bands, 4);
    const glm::dmat3 r = someRotation();
    const GaussLegendre rule = gaussLegendre(bands + 2);
    const int azimuths = 2 * bands + 4;
    ShRgb projected;
    projected.bands = bands;
    projected.coefficients.assign(coefficientCount(bands), glm::dvec3(0.0));
    std::vector<double> y(coefficientCount(bands));
    for (size_t i = 0; i < rule.nodes.size(); ++i) {
        const double z = rule.nodes[i], ring = std::sqrt(1 - z * z);
        for (int k = 0; k < azimuths; ++k) {
            const double phi = 2 * kPi * k / azimuths;
            const glm::dvec3 d{ring * std::cos(phi), ring * std::sin(phi), z};
            const glm::dvec3 value = evaluate(f, glm::transpose(r) * d);
            evaluateBasis(bands, d, y);
            for (size_t c = 0; c < y.size(); ++c) projected.coefficients[c] += value * y[c] * rule.weights[i] * (2 * kPi / azimuths);
        }
    }
    const ShRgb rotated = rotate(f, r);
    for (size_t c = 0; c < rotated.coefficients.size(); ++c) {
        EXPECT_NEAR(rotated.coefficients[c].y, projected.coefficients[c].y, 1e-5) << c;
    }
}

TEST(ShIrradiance, BandsMatchTheClampedCosineAndRamamoorthiHanrahansConstants) {
    EXPECT_DOUBLE_EQ(clampedCosineBand(0), kPi);
    EXPECT_DOUBLE_EQ(clampedCosineBand(1), 2 * kPi / 3);
    EXPECT_DOUBLE_EQ(clampedCosineBand(2), kPi / 4);
    EXPECT_DOUBLE_EQ(clampedCosineBand(3), 0);
    EXPECT_NEAR(clampedCosineBand(4), -kPi / 24, 1e-15);
    EXPECT_NEAR(clampedCosineBand(6), kPi / 64, 1e-15);
    // E(n) from nine coefficients is R&H's quadratic form with c1..c5 (their equation 13).
    const double c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;
    const ShRgb radiance = randomSh(3, 9);
    const ShRgb irradianceSh = convolveClampedCosine(radiance);
    auto L = [&](int l, int m) { return radiance.coefficients[coefficientIndex(l, m)].x; };
    std::mt19937 random(6);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 50; ++trial) {
        const glm::dvec3 n = glm::normalize(glm::dvec3(normal(random), normal(random), normal(random)));
        const double x = n.x, y = n.y, z = n.z;
        const double published = c1 * L(2, 2) * (x * x - y * y) + c3 * L(2, 0) * z * z + c4 * L(0, 0) - c5 * L(2, 0) +
                                 2 * c1 * (L(2, -2) * x * y + L(2, 1) * x * z + L(2, -1) * y * z) +
                                 2 * c2 * (L(1, 1) * x + L(1, -1) * y + L(1, 0) * z);
        EXPECT_NEAR(evaluate(irradianceSh, n).x, published, 2e-5 * (1 + std::abs(published)));
    }
}

Probe sunnySky(double sunRadiance) {
    Probe probe{"sunny", ProbeLayout::LatLong, 1024, 512, {}};
    probe.rgb.assign(3 * size_t{1024} * 512, 1.0f);
    const glm::dvec3 sun = glm::normalize(glm::dvec3(0.4, 0.6, 0.2));
    forEachTexel(probe, [&](uint32_t x, uint32_t y, const glm::dvec3& d, double) {
        if (d.x * sun.x + d.y * sun.y + d.z * sun.z > std::cos(1.0 * kPi / 180)) {
            for (int c = 0; c < 3; ++c) probe.rgb[3 * (size_t{y} * 1024 + x) + c] = static_cast<float>(sunRadiance);
        }
    });
    return probe;
}

double minimumIrradiance(const ShRgb& irradianceSh, const std::optional<DirectionalLight>& sun) {
    double lowest = 1e300;
    for (const glm::dvec3& normal : reference::spreadNormals(2000)) {
        lowest = std::min(lowest, irradiance(irradianceSh, sun, normal).x);
    }
    return lowest;
}

TEST(ShIrradiance, SunExtractionKeepsIrradianceNonNegativeUnderA1e5Sun) {
    Probe probe = sunnySky(1e5);
    const ShRgb raw = convolveClampedCosine(project(probe, 3));
    EXPECT_LT(minimumIrradiance(raw, std::nullopt), 0.0) << "the raw order-3 reconstruction rings below zero";

    const std::optional<DirectionalLight> sun = extractSun(probe, 100.0);
    ASSERT_TRUE(sun.has_value());
    const glm::dvec3 expected = glm::normalize(glm::dvec3(0.4, 0.6, 0.2));
    EXPECT_GT(sun->direction.x * expected.x + sun->direction.y * expected.y + sun->direction.z * expected.z,
              std::cos(0.1 * kPi / 180));
    // The disk's solid angle is 2 pi (1 - cos 1 deg); its excess radiance is 1e5 - 1.
    EXPECT_NEAR(sun->irradiance.x, (1e5 - 1) * 2 * kPi * (1 - std::cos(1.0 * kPi / 180)), 0.05 * sun->irradiance.x);
    const ShRgb rest = convolveClampedCosine(project(probe, 3));
    EXPECT_GE(minimumIrradiance(rest, sun), 0.0);
}

TEST(ShIrradiance, WindowsDampHigherBandsOnly) {
    const ShRgb sh = randomSh(4, 3);
    for (Window window : {Window::Hann, Window::Lanczos}) {
        const ShRgb out = applyWindow(sh, window);
        EXPECT_EQ(out.coefficients[0], sh.coefficients[0]);
        for (int l = 1; l < 4; ++l) {
            const size_t i = coefficientIndex(l, 0);
            EXPECT_LT(std::abs(out.coefficients[i].x), std::abs(sh.coefficients[i].x));
        }
    }
    EXPECT_THROW(parseWindow("gauss"), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::sh
