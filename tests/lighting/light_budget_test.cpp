// The shadow budget (passes/shadow_light_budget.h) against contributions worked out by hand.
#include "passes/shadow_light_budget.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phantom::passes {
namespace {

GpuLight point(const glm::vec3& position, float intensity, float range = 0.0f) {
    GpuLight light{};
    light.position = glm::vec4(position, 1.0f);
    light.color = glm::vec4(glm::vec3(intensity), range);
    light.cone.z = float(LightType::Point);
    return light;
}

TEST(LightBudget, ContributionIsLuminanceOverDistanceSquaredTimesWindow) {
    EXPECT_NEAR(lightContributionAt(point({0, 2, 0}, 8.0f), {0, 0, 0}), 8.0 / 4.0, 1e-6);
    // d / R = 1/2: window = (1 - 1/16)^2.
    EXPECT_NEAR(lightContributionAt(point({0, 2, 0}, 8.0f, 4.0f), {0, 0, 0}), 2.0 * std::pow(15.0 / 16.0, 2), 1e-6);
    EXPECT_EQ(lightContributionAt(point({0, 5, 0}, 8.0f, 4.0f), {0, 0, 0}), 0.0);
    GpuLight sun{};
    sun.direction = {0, -1, 0, 0};
    sun.color = {0.0f, 1.0f, 0.0f, 0.0f};
    sun.cone.z = float(LightType::Directional);
    EXPECT_NEAR(lightContributionAt(sun, {3, 0, 0}), 0.7152, 1e-6);
}

TEST(LightBudget, SpotConeSmoothstepAtTheFocus) {
    GpuLight spot = point({0, 1, 0}, 1.0f);
    spot.cone = {std::cos(0.2f), std::cos(0.4f), float(LightType::Spot), 0.0f};
    spot.direction = {0, -1, 0, 0};
    EXPECT_NEAR(lightContributionAt(spot, {0, 0, 0}), 1.0, 1e-6);      // on the axis
    spot.direction = {0, 1, 0, 0};
    EXPECT_EQ(lightContributionAt(spot, {0, 0, 0}), 0.0);              // pointing away
    spot.direction = glm::vec4(std::sin(0.3f), -std::cos(0.3f), 0, 0);  // focus 0.3 rad off the axis
    const double t = (std::cos(0.3) - std::cos(0.4)) / (std::cos(0.2) - std::cos(0.4));
    EXPECT_NEAR(lightContributionAt(spot, {0, 0, 0}), t * t * (3 - 2 * t), 1e-5);
}

TEST(LightBudget, TheLargestContributionsCastShadowsTiesKeepOrder) {
    const std::vector<GpuLight> lights = {point({0, 4, 0}, 4.0f), point({0, 1, 0}, 2.0f), point({0, 2, 0}, 4.0f),
                                          point({0, 2, 0}, 4.0f)};
    // Contributions 0.25, 2, 1, 1.
    EXPECT_EQ(chooseShadowedLights(lights, {0, 0, 0}, 1), (std::vector<bool>{false, true, false, false}));
    EXPECT_EQ(chooseShadowedLights(lights, {0, 0, 0}, 2), (std::vector<bool>{false, true, true, false}));
    EXPECT_EQ(chooseShadowedLights(lights, {0, 0, 0}, 0), (std::vector<bool>{false, false, false, false}));
    EXPECT_EQ(chooseShadowedLights(lights, {0, 0, 0}, 9), (std::vector<bool>{true, true, true, true}));
}

}  // namespace
}  // namespace phantom::passes
