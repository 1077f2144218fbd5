// The view's light list for the shading pass (issue 9, point 4): which lights can reach a pixel of
// the view, and the shadow-mask slot of those that cast shadows. Pure, no Vulkan.
//
// A light misses the view when its CPU record gives it no light (zero intensity) or its range
// sphere projects to an empty scissor (lightScissor: behind the near plane or outside the image; the
// range window is exactly 0 beyond the range). Point and spot lights with range 0 and directional
// lights reach every pixel. Records the GPU writes (fire groups) are placeholders on the CPU and are
// never culled.
#pragma once

#include "passes/light_checks.h"
#include "passes/light_types.h"
#include "passes/shadow_volume_choice.h"

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace phantom::passes {

inline bool lightMissesView(const GpuLight& light, const ShadowView& view) {
    if (light.color.r == 0.0f && light.color.g == 0.0f && light.color.b == 0.0f) return true;
    return lightScissor(view, shadowLightOf(light)).empty();
}

struct ShadingLight {
    uint32_t index = 0;               // in the light buffer
    std::optional<uint32_t> maskSlot;  // the shadow-mask slot of a shadow-casting light
};

// light_shading.glsl's entries: bits 0..23 the index, bits 24..31 the slot + 1 (0: unshadowed).
inline std::vector<uint32_t> encodeLightList(std::span<const ShadingLight> lights) {
    constexpr uint32_t kIndexLimit = 1u << 24, kSlotLimit = 255;
    std::vector<uint32_t> entries;
    entries.reserve(lights.size());
    for (const ShadingLight& light : lights) {
        if (light.index >= kIndexLimit) throw std::invalid_argument("light list: index " + std::to_string(light.index) + " is past 2^24");
        if (light.maskSlot && *light.maskSlot >= kSlotLimit) {
            throw std::invalid_argument("light list: mask slot " + std::to_string(*light.maskSlot) + " is past 254");
        }
        entries.push_back(light.index | ((light.maskSlot ? *light.maskSlot + 1 : 0u) << 24));
    }
    return entries;
}

}  // namespace phantom::passes
