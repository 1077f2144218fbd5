// Virtual fire (issue 4, point 8): grouping by remaining life keeps the total intensity. For K = 1,
// 16, 64 and 4000 of 4096 particles (the last leaves about a third of the groups empty), the K
// lights' summed intensity equals the particles' (relative 1e-5); each group's light matches the
// CPU grouping (double) of the same read-back particles: mean position within 1e-4 m, an empty
// group exactly zero intensity at a finite position.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/fire_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phantom::conformance {

CaseResult runFireGroupsKeepTotalIntensity(vk::Context& context) {
    const passes::FireParams fire = smallFire(4096, 3);
    const std::vector<uint32_t> groupCounts = {1, 16, 64, 4000};
    const FireFrame frame = runFireFrame(context, fire, safeFireTime(fire), groupCounts, false);
    const std::vector<reference::FireParticle> particles = toReference(frame.particles);

    glm::dvec3 particleTotal(0.0);
    for (const reference::FireParticle& p : particles) particleTotal += p.intensity;

    double totalError = 0, positionError = 0;
    size_t emptyGroups = 0, badEmptyGroups = 0, nonFinite = 0;
    for (size_t k = 0; k < groupCounts.size(); ++k) {
        const std::vector<reference::PointLight> expected =
            reference::fireGroupLights(particles, groupCounts[k], glm::dvec3(fire.emitterPosition));
        glm::dvec3 lightTotal(0.0);
        for (size_t g = 0; g < expected.size(); ++g) {
            const passes::GpuLight& light = frame.lights[k][g];
            lightTotal += glm::dvec3(light.color);
            for (int axis = 0; axis < 3; ++axis) {
                if (!std::isfinite(light.position[axis]) || !std::isfinite(light.color[axis])) ++nonFinite;
            }
            const bool empty = expected[g].intensity == glm::dvec3(0.0);
            if (empty) {
                ++emptyGroups;
                if (glm::vec3(light.color) != glm::vec3(0.0f)) ++badEmptyGroups;
                continue;
            }
            for (int axis = 0; axis < 3; ++axis) {
                positionError = std::max(positionError, std::abs(light.position[axis] - expected[g].position[axis]));
            }
        }
        for (int c = 0; c < 3; ++c) totalError = std::max(totalError, std::abs(lightTotal[c] - particleTotal[c]) / particleTotal[c]);
    }
    CaseResult result;
    result.error = totalError;
    result.tolerance = 1e-5;
    result.passed = totalError <= result.tolerance && positionError <= 1e-4 && emptyGroups > 0 && badEmptyGroups == 0 &&
                    nonFinite == 0;
    char detail[256];
    std::snprintf(detail, sizeof(detail),
                  "K = 1, 16, 64, 4000 of 4096 particles; total intensity relative error; group mean position error "
                  "%.2g m (1e-4 allowed); %zu empty groups, %zu of them not zero; %zu non-finite values",
                  positionError, emptyGroups, badEmptyGroups, nonFinite);
    result.detail = detail;
    return result;
}

}  // namespace phantom::conformance
