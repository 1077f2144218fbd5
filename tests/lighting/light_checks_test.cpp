// The light checks (passes/light_checks.h): each bad field is named, good lights pass, and the
// shadow-volume view of a light keeps its kind, vector and range.
#include "passes/light_checks.h"

#include <gtest/gtest.h>

#include <limits>

namespace phantom::passes {
namespace {

GpuLight spot() {
    GpuLight light{};
    light.position = {0, 2, 0, 1};
    light.direction = {0, -1, 0, 0};
    light.color = {1, 1, 1, 5};
    light.cone = {0.9f, 0.8f, float(LightType::Spot), 0};
    return light;
}

std::string problem(const GpuLight& light) {
    try {
        validateLight(light, "torch");
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return {};
}

TEST(LightChecks, EachBadFieldIsNamed) {
    EXPECT_EQ(problem(spot()), "");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    GpuLight l = spot();
    l.position.y = nan;
    EXPECT_EQ(problem(l), "light 'torch': its position is not finite");
    l = spot();
    l.direction = {0, 0, 0, 0};
    EXPECT_EQ(problem(l), "light 'torch': its direction is zero");
    l = spot();
    l.cone.x = 0.8f;
    EXPECT_EQ(problem(l), "light 'torch': its inner cone angle must be smaller than its outer angle");
    l = spot();
    l.color.g = -1.0f;
    EXPECT_EQ(problem(l), "light 'torch': its intensity must be finite and not negative");
    l = spot();
    l.color.w = -2.0f;
    EXPECT_EQ(problem(l), "light 'torch': its range must be finite and not negative");
    l = spot();
    l.cone.z = 3.0f;
    EXPECT_EQ(problem(l), "light 'torch': its type is not point (0), spot (1) or directional (2)");
    l = spot();
    l.cone.z = float(LightType::Directional);
    l.position.x = nan;  // a directional light has no position
    EXPECT_EQ(problem(l), "");
    l.direction.z = nan;
    EXPECT_EQ(problem(l), "light 'torch': its direction is not finite");
}

TEST(LightChecks, ShadowVolumesSeeTheApexOrTheDirection) {
    const ShadowLight apex = shadowLightOf(spot());
    EXPECT_EQ(apex.kind, ShadowLight::Kind::Point);
    EXPECT_EQ(apex.vector, glm::vec3(0, 2, 0));
    EXPECT_EQ(apex.range, 5.0f);
    GpuLight sun = spot();
    sun.cone.z = float(LightType::Directional);
    sun.direction = {0, -2, 0, 0};
    const ShadowLight parallel = shadowLightOf(sun);
    EXPECT_EQ(parallel.kind, ShadowLight::Kind::Directional);
    EXPECT_EQ(parallel.vector, glm::vec3(0, -1, 0));
}

}  // namespace
}  // namespace phantom::passes
