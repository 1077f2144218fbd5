// A light as the shadow-volume passes see it: where its rays come from, and how far they reach.
// Spot lights cast their volumes from their apex, like point lights.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace phantom::passes {

struct ShadowLight {
    enum class Kind { Point, Directional } kind = Kind::Point;
    glm::vec3 vector{0.0f};  // point: world position; directional: the direction light travels
    float range = 0.0f;      // point: nothing beyond this distance is lit; 0: unbounded
};

// Throws std::invalid_argument naming the light and the problem: a shadow volume extruded from a
// NaN position would silently shadow nothing or everything.
inline void validateShadowLight(const ShadowLight& light, const std::string& name) {
    const glm::vec3 v = light.vector;
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        throw std::invalid_argument("light '" + name + "': its " +
                                    (light.kind == ShadowLight::Kind::Point ? "position" : "direction") +
                                    " is not finite");
    }
    if (light.kind == ShadowLight::Kind::Directional && glm::dot(v, v) == 0.0f) {
        throw std::invalid_argument("light '" + name + "': its direction is zero");
    }
    if (!std::isfinite(light.range) || light.range < 0.0f) {
        throw std::invalid_argument("light '" + name + "': its range must be finite and not negative");
    }
}

// Homogeneous world position: (position, 1) for a point light, (direction, 0) for a directional one.
inline glm::vec4 homogeneousLight(const ShadowLight& light) {
    return light.kind == ShadowLight::Kind::Point ? glm::vec4(light.vector, 1.0f) : glm::vec4(light.vector, 0.0f);
}

}  // namespace phantom::passes
