// Several probes in space (probe_blend.h): a probe's own light at its position, the inverse-square
// blend between, coincident probes, and smoothness along a path.
#include "engine/sh/probe_blend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace phantom::sh {
namespace {

ShRgb constantSh(double value, int bands = 3) {
    ShRgb sh;
    sh.bands = bands;
    sh.coefficients.assign(coefficientCount(bands), glm::dvec3(0.0));
    for (size_t i = 0; i < sh.coefficients.size(); ++i) sh.coefficients[i] = glm::dvec3(value + static_cast<double>(i), 2 * value - static_cast<double>(i), -value);
    return sh;
}

TEST(ProbeBlend, AtAProbeItIsThatProbesLightAndHalfwayTheMean) {
    const std::vector<PlacedSh> probes{{{0, 0, 0}, constantSh(1.0)}, {{2, 0, 0}, constantSh(5.0)}};
    for (size_t i = 0; i < probes.size(); ++i) {
        const ShRgb at = blendProbes(probes, probes[i].position);
        for (size_t c = 0; c < at.coefficients.size(); ++c) EXPECT_EQ(at.coefficients[c], probes[i].sh.coefficients[c]);
    }
    const ShRgb half = blendProbes(probes, {1, 0, 0});
    for (size_t c = 0; c < half.coefficients.size(); ++c) {
        const glm::dvec3 mean = 0.5 * (probes[0].sh.coefficients[c] + probes[1].sh.coefficients[c]);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(half.coefficients[c][k], mean[k], 1e-12);
    }
    // A quarter of the way: weights 1/0.5^2 against 1/1.5^2, that is 0.9 and 0.1.
    const std::vector<double> w = blendWeights(probes, {0.5, 0, 0});
    EXPECT_NEAR(w[0], 0.9, 1e-12);
    EXPECT_NEAR(w[1], 0.1, 1e-12);
    // Off the line the same distances give the same weights.
    const std::vector<double> off = blendWeights(probes, {1, 3, 0});
    EXPECT_NEAR(off[0], 0.5, 1e-12);
}

TEST(ProbeBlend, CoincidentProbesShareTheirPlaceWithoutNaN) {
    const std::vector<PlacedSh> probes{{{1, 1, 1}, constantSh(1.0)}, {{1, 1, 1}, constantSh(3.0)}, {{4, 1, 1}, constantSh(9.0)}};
    for (const glm::dvec3& at : {glm::dvec3(1, 1, 1), glm::dvec3(1, 1, 1 + 1e-12), glm::dvec3(2.5, 1, 1), glm::dvec3(1e6, 0, 0)}) {
        const std::vector<double> w = blendWeights(probes, at);
        double total = 0;
        for (double x : w) {
            EXPECT_TRUE(std::isfinite(x));
            EXPECT_GE(x, 0.0);
            total += x;
        }
        EXPECT_NEAR(total, 1.0, 1e-12);
        EXPECT_DOUBLE_EQ(w[0], w[1]);
        for (const glm::dvec3& c : blendProbes(probes, at).coefficients) EXPECT_TRUE(std::isfinite(c.x + c.y + c.z));
    }
    EXPECT_DOUBLE_EQ(blendWeights(probes, {1, 1, 1})[0], 0.5);
    EXPECT_DOUBLE_EQ(blendWeights(probes, {1, 1, 1})[2], 0.0);
}

TEST(ProbeBlend, LightChangesSmoothlyAlongAPathBetweenProbes) {
    // Moving from one probe to the other in 1000 steps, through both: no step changes the blend by
    // more than a few times the mean step (no jump at or near a probe).
    const std::vector<PlacedSh> probes{{{0, 0, 0}, constantSh(0.0, 1)}, {{1, 0, 0}, constantSh(1.0, 1)}};
    double previous = blendProbes(probes, {-0.5, 0.01, 0}).coefficients[0].x, largest = 0;
    const int steps = 2000;
    for (int i = 1; i <= steps; ++i) {
        const double value = blendProbes(probes, {-0.5 + 2.0 * i / steps, 0.01, 0}).coefficients[0].x;
        largest = std::max(largest, std::abs(value - previous));
        previous = value;
    }
    EXPECT_LT(largest, 5.0 / steps);
}

TEST(ProbeBlend, RefusesNothingAndMixedOrders) {
    EXPECT_THROW(blendWeights({}, {0, 0, 0}), std::invalid_argument);
    const std::vector<PlacedSh> mixed{{{0, 0, 0}, constantSh(1.0, 2)}, {{1, 0, 0}, constantSh(1.0, 3)}};
    EXPECT_THROW(blendProbes(mixed, {0.5, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::sh
