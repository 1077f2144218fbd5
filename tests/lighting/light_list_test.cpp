// The view's light list (passes/light_list.h): which lights the CPU culls, against positions worked
// out by hand for a camera at the origin looking down +z, and the list's encoding.
#include "passes/light_list.h"

#include <gtest/gtest.h>

namespace phantom::passes {
namespace {

ShadowView view() {
    ShadowView v;
    v.fx = v.fy = 500.0;
    v.cx = 319.5;
    v.cy = 239.5;
    v.width = 640;
    v.height = 480;
    v.nearPlane = 0.05;
    return v;  // camera from world: identity, +z forward
}

GpuLight point(const glm::vec3& position, float range, float intensity = 1.0f) {
    GpuLight light{};
    light.position = glm::vec4(position, 1.0f);
    light.color = glm::vec4(glm::vec3(intensity), range);
    light.cone.z = float(LightType::Point);
    return light;
}

TEST(LightList, CullsLightsWhoseRangeMissesTheView) {
    EXPECT_FALSE(lightMissesView(point({0, 0, 3}, 1.0f), view()));     // in front
    EXPECT_TRUE(lightMissesView(point({0, 0, -3}, 1.0f), view()));     // behind, range ends before the near plane
    EXPECT_FALSE(lightMissesView(point({0, 0, -0.5f}, 1.0f), view()));  // behind, but its range reaches the near plane
    // At z = 2 the image spans |x| < 320 / 500 * 2 = 1.28 m; a 0.5 m sphere at x = 3 is off it.
    EXPECT_TRUE(lightMissesView(point({3, 0, 2}, 0.5f), view()));
    EXPECT_FALSE(lightMissesView(point({1.5f, 0, 2}, 0.5f), view()));  // overlaps the image's edge
}

TEST(LightList, KeepsUnboundedLightsAndCullsDarkOnes) {
    EXPECT_FALSE(lightMissesView(point({0, 0, -30}, 0.0f), view()));  // range 0: reaches everything
    GpuLight sun{};
    sun.direction = {0, -1, 0, 0};
    sun.color = {1, 1, 1, 0};
    sun.cone.z = float(LightType::Directional);
    EXPECT_FALSE(lightMissesView(sun, view()));
    EXPECT_TRUE(lightMissesView(point({0, 0, 3}, 0.0f, 0.0f), view()));  // zero intensity (flashlight off)
}

TEST(LightList, EncodesIndexAndMaskSlot) {
    const std::vector<ShadingLight> lights{{0, std::nullopt}, {5, 0u}, {63, 43u}};
    EXPECT_EQ(encodeLightList(lights), (std::vector<uint32_t>{0u, 5u | (1u << 24), 63u | (44u << 24)}));
    const std::vector<ShadingLight> tooFar{{1u << 24, std::nullopt}};
    EXPECT_THROW(encodeLightList(tooFar), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::passes
