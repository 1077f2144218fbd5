// Which lights get stencil shadow volumes when a frame can afford only N of them (issue 4): the N
// with the largest unshadowed contribution at a point that stands for what the viewer looks at
// (the centre of the phantoms' bounds). The rest still light, unshadowed. Pure, no Vulkan.
//
// Contribution = luminance(intensity) x distance falloff x range window x spot cone, all at the
// focus point, without the n.l term (the surfaces around the focus face every way). A directional
// light's contribution is its luminance. Ties keep the lights' order.
#pragma once

#include "passes/light_types.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <numeric>
#include <span>
#include <vector>

namespace phantom::passes {

inline double lightContributionAt(const GpuLight& light, const glm::vec3& focus) {
    const double luminance = 0.2126 * light.color.r + 0.7152 * light.color.g + 0.0722 * light.color.b;
    const auto type = static_cast<LightType>(static_cast<uint32_t>(light.cone.z));
    if (type == LightType::Directional) return luminance;
    const glm::dvec3 toFocus = glm::dvec3(focus) - glm::dvec3(light.position);
    const double distance2 = std::max(glm::dot(toFocus, toFocus), 1e-8);
    const double distance = std::sqrt(distance2);
    double window = 1.0;
    if (light.color.w > 0) {
        const double q = distance / light.color.w;
        const double w = std::clamp(1.0 - q * q * q * q, 0.0, 1.0);
        window = w * w;
    }
    double cone = 1.0;
    if (type == LightType::Spot) {
        const double c = glm::dot(toFocus / distance, glm::normalize(glm::dvec3(light.direction)));
        const double t = std::clamp((c - light.cone.y) / (double(light.cone.x) - light.cone.y), 0.0, 1.0);
        cone = t * t * (3.0 - 2.0 * t);
    }
    return luminance * window * cone / distance2;
}

// One flag per light: true for the `budget` lights (or all, if fewer) of largest contribution.
inline std::vector<bool> chooseShadowedLights(std::span<const GpuLight> lights, const glm::vec3& focus, size_t budget) {
    std::vector<size_t> order(lights.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::vector<double> score(lights.size());
    for (size_t i = 0; i < lights.size(); ++i) score[i] = lightContributionAt(lights[i], focus);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return score[a] > score[b]; });
    std::vector<bool> shadowed(lights.size(), false);
    for (size_t k = 0; k < std::min(budget, order.size()); ++k) shadowed[order[k]] = true;
    return shadowed;
}

}  // namespace phantom::passes
