// The checks a virtual light passes before any GPU work, and the shadow-volume view of it. A NaN
// position or an inverted cone would otherwise reach the shaders and give NaN or black pixels.
#pragma once

#include "passes/light_types.h"
#include "passes/shadow_light.h"

#include <glm/glm.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace phantom::passes {

inline bool finiteVec3(const glm::vec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Throws std::invalid_argument naming the light and the problem.
inline void validateLight(const GpuLight& light, const std::string& name) {
    const auto fail = [&](const std::string& problem) { throw std::invalid_argument("light '" + name + "': " + problem); };
    const float type = light.cone.z;
    if (type != 0.0f && type != 1.0f && type != 2.0f) fail("its type is not point (0), spot (1) or directional (2)");
    const auto kind = static_cast<LightType>(static_cast<uint32_t>(type));
    if (kind != LightType::Directional && !finiteVec3(light.position)) fail("its position is not finite");
    if (kind != LightType::Point) {
        if (!finiteVec3(light.direction)) fail("its direction is not finite");
        if (glm::length(glm::vec3(light.direction)) < 1e-6f) fail("its direction is zero");
    }
    if (!finiteVec3(light.color) || light.color.r < 0 || light.color.g < 0 || light.color.b < 0) {
        fail("its intensity must be finite and not negative");
    }
    if (!std::isfinite(light.color.w) || light.color.w < 0) fail("its range must be finite and not negative");
    if (kind == LightType::Spot) {
        const float cosInner = light.cone.x, cosOuter = light.cone.y;
        if (!std::isfinite(cosInner) || !std::isfinite(cosOuter) || cosInner > 1.0f || cosOuter < -1.0f) {
            fail("its cone cosines must be finite and in [-1, 1]");
        }
        if (!(cosInner > cosOuter)) fail("its inner cone angle must be smaller than its outer angle");
    }
}

inline ShadowLight shadowLightOf(const GpuLight& light) {
    if (static_cast<LightType>(static_cast<uint32_t>(light.cone.z)) == LightType::Directional) {
        return {ShadowLight::Kind::Directional, glm::normalize(glm::vec3(light.direction)), 0.0f};
    }
    return {ShadowLight::Kind::Point, glm::vec3(light.position), light.color.w};
}

}  // namespace phantom::passes
