// A live probe's share of an object's light (live_placement.h): the SH rotation matrix against the
// basis evaluated in turned directions, and the share against the plain blend of every probe's
// content at the object's position (probe_blend.h), at a probe, halfway, on a path between two
// probes, and with the live probe on top of a file probe.
#include "engine/sh/live_placement.h"
#include "engine/sh/rotation.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace phantom::sh {
namespace {

ShRgb someSh(double seed, int bands = 3) {
    ShRgb sh;
    sh.bands = bands;
    sh.coefficients.resize(coefficientCount(bands));
    for (size_t i = 0; i < sh.coefficients.size(); ++i) {
        const double t = seed + static_cast<double>(i);
        sh.coefficients[i] = glm::dvec3(std::sin(t), std::cos(1.3 * t), 0.5 + 0.1 * t);
    }
    return sh;
}

ShRgb applyShare(const LiveShare& share, const ShRgb& live) {
    ShRgb out = share.fixedShare;
    const size_t count = live.coefficients.size();
    for (size_t c = 0; c < count; ++c) {
        glm::dvec3 turned(0.0);
        for (size_t k = 0; k < count; ++k) turned += share.rotation[c * count + k] * live.coefficients[k];
        out.coefficients[c] += share.weight * turned;
    }
    return out;
}

const glm::dmat3 kTurn = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, -0.5))));

TEST(LivePlacement, RotationMatrixTurnsTheFunction) {
    for (int bands : {1, 3, 8}) {
        const ShRgb sh = someSh(0.3, bands);
        const std::vector<double> m = rotationMatrix(bands, kTurn);
        ShRgb turned = sh;
        const size_t count = sh.coefficients.size();
        for (size_t c = 0; c < count; ++c) {
            turned.coefficients[c] = glm::dvec3(0.0);
            for (size_t k = 0; k < count; ++k) turned.coefficients[c] += m[c * count + k] * sh.coefficients[k];
        }
        // rotate()'s contract: the coefficients of f(R^T d).
        for (const glm::dvec3& d : {glm::dvec3(0, 0, 1), glm::dvec3(0.3, -0.8, 0.1), glm::dvec3(-1, 0.2, 0.4)}) {
            const glm::dvec3 expected = evaluate(sh, glm::transpose(kTurn) * glm::normalize(d));
            const glm::dvec3 got = evaluate(turned, glm::normalize(d));
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], expected[k], 1e-10) << bands << " bands";
        }
    }
}

TEST(LivePlacement, ShareIsTheBlendOfEveryProbeInTheModelFrame) {
    const std::vector<PlacedSh> files{{glm::dvec3(0, 0, 0), someSh(1.0)}};
    const glm::dvec3 livePosition(2, 0, 0);
    const ShRgb live = someSh(5.0);  // in the live probe's frame
    const glm::dmat3 worldFromLive = kTurn;
    const std::vector<PlacedSh> all{files[0], {livePosition, rotate(live, worldFromLive)}};
    ShRgb previous;
    double largestStep = 0;
    constexpr int kSteps = 40;
    for (int step = 0; step <= kSteps; ++step) {
        const glm::dvec3 at = glm::mix(glm::dvec3(0, 0, 0), livePosition, step / double(kSteps));
        const glm::dmat4 worldFromModel = glm::translate(glm::dmat4(1.0), at) * glm::rotate(glm::dmat4(1.0), 1.1, glm::dvec3(0, 0, 1));
        const LiveShare share = liveShare(files, livePosition, worldFromLive, worldFromModel, 3);
        const ShRgb got = applyShare(share, live);
        const ShRgb expected = rotate(blendProbes(all, at), glm::transpose(glm::dmat3(worldFromModel)));
        for (size_t c = 0; c < got.coefficients.size(); ++c) {
            for (int k = 0; k < 3; ++k) ASSERT_NEAR(got.coefficients[c][k], expected.coefficients[c][k], 1e-10) << "step " << step;
        }
        if (step == 0) {
            EXPECT_DOUBLE_EQ(share.weight, 0.0);
        } else if (step == kSteps / 2) {
            EXPECT_NEAR(share.weight, 0.5, 1e-12);
        } else if (step == kSteps) {
            EXPECT_DOUBLE_EQ(share.weight, 1.0);
        }
        if (step > 0) {
            for (size_t c = 0; c < got.coefficients.size(); ++c) {
                largestStep = std::max(largestStep, glm::length(got.coefficients[c] - previous.coefficients[c]));
            }
        }
        previous = got;
    }
    // Smooth: no step along the path is more than a few times the mean step (the ends are flat).
    double span = 0;
    const ShRgb first = applyShare(liveShare(files, livePosition, worldFromLive, glm::dmat4(1.0), 3), live);
    const ShRgb last = applyShare(liveShare(files, livePosition, worldFromLive, glm::translate(glm::dmat4(1.0), livePosition), 3), live);
    for (size_t c = 0; c < first.coefficients.size(); ++c) span = std::max(span, glm::length(last.coefficients[c] - first.coefficients[c]));
    EXPECT_LT(largestStep, 4.0 * span / kSteps);
}

TEST(LivePlacement, LiveProbeOnAFileProbeSharesWithoutNaN) {
    const std::vector<PlacedSh> files{{glm::dvec3(1, 1, 1), someSh(2.0)}};
    const LiveShare at = liveShare(files, glm::dvec3(1, 1, 1), glm::dmat3(1.0), glm::translate(glm::dmat4(1.0), glm::dvec3(1, 1, 1)), 3);
    EXPECT_DOUBLE_EQ(at.weight, 0.5);
    const LiveShare near = liveShare(files, glm::dvec3(1, 1, 1), glm::dmat3(1.0), glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1, 1)), 3);
    EXPECT_DOUBLE_EQ(near.weight, 0.5);
    for (const LiveShare* share : {&at, &near}) {
        for (const glm::dvec3& c : share->fixedShare.coefficients) EXPECT_TRUE(std::isfinite(c.x + c.y + c.z));
        for (double m : share->rotation) EXPECT_TRUE(std::isfinite(m));
    }
    EXPECT_THROW(liveShare(files, glm::dvec3(0.0), glm::dmat3(1.0), glm::dmat4(1.0), 4), std::invalid_argument);
}

TEST(LivePlacement, AloneTheLiveProbeLightsEverywhere) {
    const LiveShare share = liveShare({}, glm::dvec3(0, 0, 0), glm::dmat3(1.0), glm::translate(glm::dmat4(1.0), glm::dvec3(3, 0, 0)), 3);
    EXPECT_DOUBLE_EQ(share.weight, 1.0);
    for (const glm::dvec3& c : share.fixedShare.coefficients) EXPECT_EQ(c, glm::dvec3(0.0));
}

}  // namespace
}  // namespace phantom::sh
