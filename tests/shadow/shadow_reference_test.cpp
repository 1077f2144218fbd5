// The Embree shadow mask against shadows worked out by hand: a square over a floor under a point
// light (its shadow is the square scaled about the light's foot) and under a directional light (the
// square shifted along the light). Only pixels on an edge of the analytic mask may differ.
#include "engine/reference/shadow_reference.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>
#include <functional>
#include <limits>

namespace phantom::reference {
namespace {

scene::Mesh horizontalSquare(float half, float height) {
    scene::Mesh mesh;
    mesh.positions = {{-half, height, -half}, {half, height, -half}, {half, height, half}, {-half, height, half}};
    mesh.indices = {0, 2, 1, 0, 3, 2};
    return mesh;
}

// Looking straight down from `eye`: image x along world x, image y along world z.
PinholeView downwardView(const glm::dvec3& eye) {
    PinholeView view;
    view.fx = view.fy = 100;
    view.cx = 79.5;
    view.cy = 59.5;
    view.width = 160;
    view.height = 120;
    glm::dmat4 m(0.0);
    m[0][0] = 1;   // camera x = world x
    m[2][1] = 1;   // camera y = world z
    m[1][2] = -1;  // camera z = world -y
    m[3][3] = 1;
    m[3] = glm::dvec4(-glm::dmat3(m) * eye, 1.0);
    view.cameraFromWorld = m;
    return view;
}

// Per pixel: the occluder's top is lit, the floor is shadowed inside `inShadow`.
ReferenceShadowMask analyticMask(const PinholeView& view, const glm::dvec3& eye, double occluderHalf,
                                 double occluderHeight, const std::function<bool(double, double)>& inShadow) {
    ReferenceShadowMask mask;
    mask.width = view.width;
    mask.height = view.height;
    mask.state.resize(size_t{view.width} * view.height);
    mask.hitMesh.resize(mask.state.size());
    mask.hitTriangle.assign(mask.state.size(), 0);
    for (uint32_t y = 0; y < view.height; ++y) {
        for (uint32_t x = 0; x < view.width; ++x) {
            const glm::dvec3 d{(x - view.cx) / view.fx, -1.0, (y - view.cy) / view.fy};  // camera z is world -y
            const size_t i = size_t{y} * view.width + x;
            const glm::dvec3 top = eye + (eye.y - occluderHeight) * d;
            if (std::abs(top.x) <= occluderHalf && std::abs(top.z) <= occluderHalf) {
                mask.state[i] = PixelState::Lit;
                mask.hitMesh[i] = 1;
                continue;
            }
            const glm::dvec3 floor = eye + eye.y * d;
            mask.state[i] = inShadow(floor.x, floor.z) ? PixelState::Shadowed : PixelState::Lit;
            mask.hitMesh[i] = 0;
        }
    }
    return mask;
}

void expectMatch(const ReferenceShadowMask& embree, const ReferenceShadowMask& analytic) {
    const std::vector<uint8_t> edge = shadowEdgePixels(analytic);
    size_t differ = 0, offEdge = 0, shadowed = 0;
    for (size_t i = 0; i < analytic.state.size(); ++i) {
        shadowed += analytic.state[i] == PixelState::Shadowed ? 1 : 0;
        if (embree.state[i] == analytic.state[i]) continue;
        ++differ;
        offEdge += edge[i] ? 0 : 1;
    }
    EXPECT_GT(shadowed, 50u);
    EXPECT_EQ(offEdge, 0u);
    EXPECT_LE(differ, analytic.state.size() / 500);
}

TEST(ShadowReference, PointLightShadowIsTheSquareScaledAboutTheLightsFoot) {
    const scene::Mesh floor = horizontalSquare(10.0f, 0.0f), occluder = horizontalSquare(0.5f, 1.0f);
    const glm::dvec3 eye{0.7, 5.0, 0.4};
    const PinholeView view = downwardView(eye);
    const ReferenceShadowMask embree = referenceShadowMask({&floor, &occluder}, view, {{0.0, 3.0, 0.0}, false});
    // Light at height 3, square at height 1: its shadow on the floor is 3 / (3 - 1) = 1.5 times as large.
    expectMatch(embree, analyticMask(view, eye, 0.5, 1.0, [](double x, double z) {
                    return std::abs(x) <= 0.75 && std::abs(z) <= 0.75;
                }));
}

TEST(ShadowReference, DirectionalLightShadowIsTheSquareShiftedAlongTheLight) {
    const scene::Mesh floor = horizontalSquare(10.0f, 0.0f), occluder = horizontalSquare(0.5f, 1.0f);
    const glm::dvec3 eye{0.3, 5.0, -0.2};
    const PinholeView view = downwardView(eye);
    const ReferenceShadowMask embree = referenceShadowMask({&floor, &occluder}, view, {{0.6, -2.0, 0.2}, true});
    // Falling 1 from the square to the floor, the light moves 0.3 in x and 0.1 in z.
    expectMatch(embree, analyticMask(view, eye, 0.5, 1.0, [](double x, double z) {
                    return std::abs(x - 0.3) <= 0.5 && std::abs(z - 0.1) <= 0.5;
                }));
}

TEST(ShadowReference, SurfacesFacingAwayFromTheLightAreShadowedAndEmptyPixelsHaveNoSurface) {
    const scene::Mesh floor = horizontalSquare(1.0f, 0.0f);
    const glm::dvec3 eye{0.0, 5.0, 0.0};
    const PinholeView view = downwardView(eye);
    const ReferenceShadowMask below = referenceShadowMask({&floor}, view, {{0.0, -3.0, 0.0}, false});
    size_t shadowed = 0, none = 0;
    for (PixelState s : below.state) {
        shadowed += s == PixelState::Shadowed ? 1 : 0;
        none += s == PixelState::NoSurface ? 1 : 0;
    }
    // The 2 m square seen from 5 m at f = 100 covers 40 x 40 pixels; the rest is empty.
    EXPECT_NEAR(double(shadowed), 1600.0, 160.0);
    EXPECT_EQ(shadowed + none, below.state.size());
}

TEST(ShadowReference, EdgePixelsAreThoseNextToAnotherStateOrMesh) {
    ReferenceShadowMask mask;
    mask.width = 5;
    mask.height = 5;
    mask.state.assign(25, PixelState::Lit);
    mask.hitMesh.assign(25, 0);
    mask.hitTriangle.assign(25, 0);
    mask.state[12] = PixelState::Shadowed;
    mask.hitMesh[0] = 1;
    const std::vector<uint8_t> edge = shadowEdgePixels(mask);
    const std::vector<uint8_t> expected = {1, 1, 0, 0, 0,  //
                                           1, 1, 1, 1, 0,  //
                                           0, 1, 1, 1, 0,  //
                                           0, 1, 1, 1, 0,  //
                                           0, 0, 0, 0, 0};
    EXPECT_EQ(edge, expected);
}

TEST(ShadowReference, BadInputIsNamed) {
    const scene::Mesh floor = horizontalSquare(1.0f, 0.0f);
    const PinholeView view = downwardView({0, 5, 0});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(referenceShadowMask({&floor}, view, {{0.0, nan, 0.0}, false}), std::invalid_argument);
    EXPECT_THROW(referenceShadowMask({&floor}, view, {{0.0, 0.0, 0.0}, true}), std::invalid_argument);
    EXPECT_THROW(referenceShadowMask({}, view, {{0.0, 1.0, 0.0}, false}), std::invalid_argument);
    PinholeView empty = view;
    empty.width = 0;
    EXPECT_THROW(referenceShadowMask({&floor}, empty, {{0.0, 1.0, 0.0}, false}), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::reference
