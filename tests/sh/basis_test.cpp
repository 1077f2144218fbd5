// The SH basis against closed forms, orthonormality by an independent quadrature, and the poles.
#include "engine/sh/basis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace phantom::sh {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> basis(int bands, glm::dvec3 d) {
    std::vector<double> out(coefficientCount(bands));
    evaluateBasis(bands, d, out);
    return out;
}

TEST(ShBasis, FirstThreeBandsMatchTheClosedFormsWithoutCondonShortleyPhase) {
    std::mt19937 random(3);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 100; ++trial) {
        glm::dvec3 d{normal(random), normal(random), normal(random)};
        d /= std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        const auto y = basis(3, d);
        const double x = d.x, yy = d.y, z = d.z;
        const double expected[9] = {0.5 * std::sqrt(1 / kPi),
                                    std::sqrt(3 / (4 * kPi)) * yy,
                                    std::sqrt(3 / (4 * kPi)) * z,
                                    std::sqrt(3 / (4 * kPi)) * x,
                                    0.5 * std::sqrt(15 / kPi) * x * yy,
                                    0.5 * std::sqrt(15 / kPi) * yy * z,
                                    0.25 * std::sqrt(5 / kPi) * (3 * z * z - 1),
                                    0.5 * std::sqrt(15 / kPi) * x * z,
                                    0.25 * std::sqrt(15 / kPi) * (x * x - yy * yy)};
        for (int i = 0; i < 9; ++i) EXPECT_NEAR(y[i], expected[i], 1e-14) << "coefficient " << i;
    }
}

// The Gram matrix of the basis by the midpoint rule in z (rows) times a uniform azimuth grid
// (exact for the trigonometric degrees involved): independent of the library's own quadrature.
std::vector<double> gramMatrix(int bands, int rows) {
    const int columns = 40;
    const size_t n = coefficientCount(bands);
    std::vector<double> gram(n * n, 0.0), y(n);
    for (int i = 0; i < rows; ++i) {
        const double z = -1.0 + (i + 0.5) * 2.0 / rows, ring = std::sqrt(1 - z * z);
        for (int k = 0; k < columns; ++k) {
            const double phi = 2 * kPi * k / columns;
            evaluateBasis(bands, {ring * std::cos(phi), ring * std::sin(phi), z}, y);
            const double w = (2.0 / rows) * (2 * kPi / columns);
            for (size_t a = 0; a < n; ++a) {
                for (size_t b = 0; b < n; ++b) gram[a * n + b] += w * y[a] * y[b];
            }
        }
    }
    return gram;
}

TEST(ShBasis, OrthonormalUpToEightBands) {
    // Richardson's extrapolation of the midpoint rule (its error is h^2 c + O(h^4)).
    const int bands = 8;
    const size_t n = coefficientCount(bands);
    const std::vector<double> coarse = gramMatrix(bands, 1000), fine = gramMatrix(bands, 2000);
    double worst = 0;
    for (size_t a = 0; a < n; ++a) {
        for (size_t b = 0; b < n; ++b) {
            const double value = (4 * fine[a * n + b] - coarse[a * n + b]) / 3;
            worst = std::max(worst, std::abs(value - (a == b ? 1.0 : 0.0)));
        }
    }
    EXPECT_LT(worst, 1e-6);
}

TEST(ShBasis, ExactAtThePolesUpToSixteenBands) {
    for (int bands : {8, 16}) {
        for (double sign : {1.0, -1.0}) {
            const auto y = basis(bands, {0, 0, sign});
            for (int l = 0; l < bands; ++l) {
                for (int m = -l; m <= l; ++m) {
                    const double want = m == 0 ? std::sqrt((2 * l + 1) / (4 * kPi)) * std::pow(sign, l) : 0.0;
                    EXPECT_NEAR(y[coefficientIndex(l, m)], want, 1e-12 * std::max(1.0, std::abs(want))) << l << "," << m;
                }
            }
        }
    }
}

TEST(ShBasis, SixteenBandsSatisfyUnsoldsTheorem) {
    // sum over m of Y_lm(d)^2 = (2l + 1) / (4 pi) for every direction: checks every band's
    // normalisation at once, here with directions hugging the equator and the poles.
    std::mt19937 random(5);
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (int trial = 0; trial < 2000; ++trial) {
        const double squash = trial % 2 ? 1e-9 : 1.0;
        const glm::dvec3 d = trial % 3 ? glm::dvec3{uniform(random), uniform(random), uniform(random) * squash}
                                       : glm::dvec3{uniform(random) * 1e-9, uniform(random) * 1e-9, 1.0};
        const auto y = basis(16, d);
        for (int l = 0; l < 16; ++l) {
            double sum = 0;
            for (int m = -l; m <= l; ++m) {
                ASSERT_TRUE(std::isfinite(y[coefficientIndex(l, m)]));
                sum += y[coefficientIndex(l, m)] * y[coefficientIndex(l, m)];
            }
            EXPECT_NEAR(sum, (2 * l + 1) / (4 * kPi), 1e-12) << "band " << l;
        }
    }
}

TEST(ShBasis, RejectsAZeroDirection) {
    std::vector<double> out(9);
    EXPECT_THROW(evaluateBasis(3, {0, 0, 0}, out), std::invalid_argument);
    EXPECT_THROW(evaluateBasis(3, {NAN, 0, 1}, out), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::sh
