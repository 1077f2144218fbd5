// Virtual lights as every lighting pass reads them: one std430 record per light in a storage
// buffer, matching `Light` in shaders/include/lights.glsl. The formulas are written out there and in
// docs/lights.md; engine/reference evaluates the same formulas on the CPU. Below both passes/ and
// engine/reference, so that each includes it without the other.
#pragma once

#include <glm/vec4.hpp>

#include <cstdint>

namespace phantom::lighting {

enum class LightType : uint32_t { Point = 0, Spot = 1, Directional = 2 };

struct GpuLight {
    glm::vec4 position;   // xyz: world position (point, spot); unused for directional
    glm::vec4 direction;  // xyz: unit direction the light travels (spot axis, directional); w unused
    glm::vec4 color;      // rgb: intensity (point, spot: irradiance at 1 m facing the light; directional: irradiance), w: range in metres (0: unbounded)
    glm::vec4 cone;       // x: cos(inner half-angle), y: cos(outer half-angle) (spot); z: type (LightType); w unused
};
static_assert(sizeof(GpuLight) == 64, "std430 layout of Light in lights.glsl");

}  // namespace phantom::lighting
