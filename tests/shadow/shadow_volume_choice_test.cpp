// The per-light decisions of the shadow volumes against brute force: z-fail exactly when some
// point of the near rectangle has its segment to the light blocked by the occluder's box (checked
// by sampling the rectangle and slab-testing each segment), and a light scissor that holds the
// projection of every sampled point of the range sphere; for the two eyes of a stereo pair, z-fail
// when either eye's near rectangle is blocked and a scissor holding both eyes' rectangles.
#include "passes/shadow_volume_choice.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <tuple>
#include <vector>

namespace phantom::passes {
namespace {

ShadowView forwardView() {
    ShadowView view;
    view.fx = view.fy = 200;
    view.cx = 159.5;
    view.cy = 119.5;
    view.width = 320;
    view.height = 240;
    view.nearPlane = 0.1;
    return view;  // camera at the origin looking along +z
}

bool segmentHitsBox(const glm::dvec3& from, const glm::dvec3& to, const WorldBounds& box) {
    double enter = 0.0, exit = 1.0;
    const glm::dvec3 d = to - from;
    for (int axis = 0; axis < 3; ++axis) {
        if (d[axis] == 0.0) {
            if (from[axis] < box.lo[axis] || from[axis] > box.hi[axis]) return false;
            continue;
        }
        double t0 = (box.lo[axis] - from[axis]) / d[axis], t1 = (box.hi[axis] - from[axis]) / d[axis];
        if (t0 > t1) std::swap(t0, t1);
        enter = std::max(enter, t0);
        exit = std::min(exit, t1);
    }
    return enter <= exit;
}

bool anyNearPointBlocked(const ShadowView& view, const ShadowLight& light, const WorldBounds& box) {
    const auto rect = nearRectangle(view);
    for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 20; ++j) {
            const glm::dvec3 p = rect[0] + (i / 20.0) * (rect[1] - rect[0]) + (j / 20.0) * (rect[3] - rect[0]);
            const glm::dvec3 target = light.kind == ShadowLight::Kind::Point
                                          ? glm::dvec3(light.vector)
                                          : p - 1e4 * glm::normalize(glm::dvec3(light.vector));
            if (segmentHitsBox(p, target, box)) return true;
        }
    }
    return false;
}

TEST(StencilModeChoice, ZFailWheneverANearPlanePointIsInShadowAndZPassWhenFarFromIt) {
    const ShadowView view = forwardView();
    std::mt19937 random(4);
    std::uniform_real_distribution<double> position(-6.0, 6.0), extent(0.05, 1.5);
    size_t zPass = 0, zFail = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        ShadowLight light;
        if (trial % 3 == 0) {
            light.kind = ShadowLight::Kind::Directional;
            light.vector = glm::vec3(float(position(random)), float(position(random)), float(position(random)));
        } else {
            light.vector = glm::vec3(float(position(random)), float(position(random)), float(position(random)));
        }
        const glm::dvec3 centre{position(random), position(random), position(random)};
        const glm::dvec3 half{extent(random), extent(random), extent(random)};
        const WorldBounds box{centre - half, centre + half};
        const StencilMode mode = chooseStencilMode(view, light, std::span<const WorldBounds>(&box, 1));
        if (anyNearPointBlocked(view, light, box)) {
            EXPECT_EQ(mode, StencilMode::ZFail) << "trial " << trial;
        }
        (mode == StencilMode::ZPass ? zPass : zFail) += 1;
    }
    // Most random boxes are nowhere near the small pyramid: the test must not just say z-fail.
    EXPECT_GT(zPass, 1500u);
    EXPECT_GT(zFail, 20u);
}

TEST(StencilModeChoice, CameraInsideAShadowNeedsZFailAndAForcedModeWins) {
    const ShadowView view = forwardView();
    ShadowLight light;
    light.vector = {0.0f, 0.0f, -10.0f};
    const WorldBounds behind{{-1, -1, -3}, {1, 1, -2}};  // between the camera and the light behind it
    const WorldBounds aside{{5, -1, 2}, {6, 1, 3}};
    EXPECT_EQ(chooseStencilMode(view, light, std::span<const WorldBounds>(&behind, 1)), StencilMode::ZFail);
    EXPECT_EQ(chooseStencilMode(view, light, std::span<const WorldBounds>(&aside, 1)), StencilMode::ZPass);
    EXPECT_EQ(chooseStencilMode(view, light, std::span<const WorldBounds>(&behind, 1), StencilMode::ZPass),
              StencilMode::ZPass);
    light.vector.y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(chooseStencilMode(view, light, std::span<const WorldBounds>(&aside, 1)), std::invalid_argument);
}

TEST(ShadowLight, NonFiniteOrZeroLightsAreNamed) {
    ShadowLight light;
    light.vector = {0.0f, std::numeric_limits<float>::infinity(), 0.0f};
    try {
        validateShadowLight(light, "lamp");
        FAIL() << "expected an error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("lamp"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos);
    }
    light = {};
    light.kind = ShadowLight::Kind::Directional;
    EXPECT_THROW(validateShadowLight(light, "sun"), std::invalid_argument);
    light.vector = {0, -1, 0};
    light.range = -1.0f;
    EXPECT_THROW(validateShadowLight(light, "sun"), std::invalid_argument);
}

TEST(LightScissor, HoldsEveryPointOfTheRangeSphere) {
    const ShadowView view = forwardView();
    std::mt19937 random(9);
    std::normal_distribution<double> gauss;
    for (const glm::vec3 centre : {glm::vec3(0.5f, 0.2f, 5.0f), glm::vec3(-3.0f, 1.0f, 4.0f), glm::vec3(0, 0, 20)}) {
        ShadowLight light;
        light.vector = centre;
        light.range = 1.0f;
        const PixelRect rect = lightScissor(view, light);
        ASSERT_FALSE(rect.empty());
        EXPECT_LT(size_t{rect.width} * rect.height, size_t{view.width} * view.height / 2);
        for (int i = 0; i < 2000; ++i) {
            const glm::dvec3 p = glm::dvec3(centre) + glm::normalize(glm::dvec3(gauss(random), gauss(random), gauss(random)));
            const double x = view.fx * p.x / p.z + view.cx + 0.5, y = view.fy * p.y / p.z + view.cy + 0.5;
            if (x < 0 || y < 0 || x > view.width || y > view.height) continue;  // off screen
            EXPECT_GE(x, rect.x);
            EXPECT_LE(x, rect.x + double(rect.width));
            EXPECT_GE(y, rect.y);
            EXPECT_LE(y, rect.y + double(rect.height));
        }
    }
}

TEST(LightScissor, UnboundedNearAndBehindLights) {
    const ShadowView view = forwardView();
    ShadowLight light;
    light.vector = {0, 0, 5};
    EXPECT_EQ(lightScissor(view, light).width, view.width);  // no range
    light.range = 5.5f;                                       // reaches the camera
    EXPECT_EQ(lightScissor(view, light).height, view.height);
    light.vector = {0, 0, -5};
    light.range = 1.0f;
    EXPECT_TRUE(lightScissor(view, light).empty());
    light.kind = ShadowLight::Kind::Directional;
    light.vector = {0, -1, 0};
    light.range = 0.0f;
    EXPECT_EQ(lightScissor(view, light).width, view.width);
}

// A view like forwardView with its camera moved to x = `x` (world), still looking along +z.
ShadowView viewAt(double x) {
    ShadowView view = forwardView();
    view.cameraFromWorld[3][0] = -x;
    return view;
}

TEST(StereoShadowChoices, ZFailWhenEitherEyeNeedsItAndOneScissorForBoth) {
    const std::vector<ShadowView> eyes{viewAt(0.0), viewAt(2.0)};
    ShadowLight light;
    light.vector = {0.0f, 0.0f, -10.0f};
    // Between the right eye and the light behind it, but not on the left eye's side.
    const WorldBounds box{{1.5, -1, -3}, {2.5, 1, -2}};
    ASSERT_FALSE(anyNearPointBlocked(eyes[0], light, box));
    ASSERT_TRUE(anyNearPointBlocked(eyes[1], light, box));
    const std::span<const WorldBounds> occluders(&box, 1);
    EXPECT_EQ(chooseStencilMode(eyes[0], light, occluders), StencilMode::ZPass);
    EXPECT_EQ(chooseStencilModeOverViews(eyes, light, occluders), StencilMode::ZFail);
    EXPECT_EQ(chooseStencilModeOverViews(std::span(eyes).first(1), light, occluders), StencilMode::ZPass);
    EXPECT_EQ(chooseStencilModeOverViews(eyes, light, occluders, StencilMode::ZPass), StencilMode::ZPass);

    ShadowLight lamp;
    lamp.vector = {1.0f, 0.2f, 5.0f};
    lamp.range = 0.5f;
    const PixelRect left = lightScissor(eyes[0], lamp), right = lightScissor(eyes[1], lamp);
    ASSERT_FALSE(left.empty());
    ASSERT_FALSE(right.empty());
    ASSERT_NE(left.x, right.x);  // the eyes see the lamp in different places
    const PixelRect both = lightScissorOverViews(eyes, lamp);
    for (const PixelRect& eye : {left, right}) {
        EXPECT_LE(both.x, eye.x);
        EXPECT_LE(both.y, eye.y);
        EXPECT_GE(both.x + int64_t{both.width}, eye.x + int64_t{eye.width});
        EXPECT_GE(both.y + int64_t{both.height}, eye.y + int64_t{eye.height});
    }
    EXPECT_EQ(both.x, std::min(left.x, right.x));
    EXPECT_EQ(both.x + int64_t{both.width}, std::max(left.x + int64_t{left.width}, right.x + int64_t{right.width}));
    // An eye that does not see the light adds nothing.
    lamp.vector = {-1.0f, 0.2f, 5.0f};
    const std::vector<ShadowView> apart{viewAt(0.0), viewAt(40.0)};
    ASSERT_TRUE(lightScissor(apart[1], lamp).empty());
    const PixelRect only = lightScissorOverViews(apart, lamp), leftOnly = lightScissor(apart[0], lamp);
    EXPECT_EQ(std::tie(only.x, only.y, only.width, only.height), std::tie(leftOnly.x, leftOnly.y, leftOnly.width, leftOnly.height));
}

}  // namespace
}  // namespace phantom::passes
