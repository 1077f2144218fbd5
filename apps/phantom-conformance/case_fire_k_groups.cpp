// Virtual fire (issue 4, point 8): the floor's irradiance under K = 4, 16, 64 group lights against
// all 1024 particles as lights (K = N), both measured on the GPU by plane_irradiance. The error must
// fall as K grows, and the K = N irradiance must match the CPU reference (its own particles, double)
// within 1e-4 relative at every floor point.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/fire_scene.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>

namespace phantom::conformance {

CaseResult runFireKGroupsAgainstAllParticles(vk::Context& context) {
    const passes::FireParams fire = smallFire(1024, 5);
    const double seconds = safeFireTime(fire);
    const std::vector<uint32_t> groupCounts = {4, 16, 64, fire.particleCount};
    const FireFrame frame = runFireFrame(context, fire, seconds, groupCounts, true);

    const passes::PlaneGrid grid = floorUnderFire();
    const std::vector<glm::dvec3> expected = reference::pointLightIrradiance(
        reference::fireGroupLights(reference::fireParticles(fire, seconds), fire.particleCount,
                                   glm::dvec3(fire.emitterPosition)),
        floorPoints(grid), glm::dvec3(grid.normal));
    const std::vector<glm::dvec3> allParticles = toDouble(frame.irradiance.back());
    double referenceError = 0;
    for (size_t i = 0; i < expected.size(); ++i) {
        referenceError = std::max(referenceError, glm::length(allParticles[i] - expected[i]) / glm::length(expected[i]));
    }

    std::vector<double> errors;
    std::string perK;
    for (size_t k = 0; k + 1 < groupCounts.size(); ++k) {
        errors.push_back(reference::relativeRmsError(toDouble(frame.irradiance[k]), allParticles));
        char line[64];
        std::snprintf(line, sizeof(line), "K=%u: %.3g; ", groupCounts[k], errors.back());
        perK += line;
    }
    bool falling = true;
    for (size_t k = 1; k < errors.size(); ++k) falling = falling && errors[k] < errors[k - 1];
    CaseResult result;
    result.error = referenceError;
    result.tolerance = 1e-4;
    result.passed = referenceError <= result.tolerance && falling;
    result.detail = "relative RMS error against K = N: " + perK + (falling ? "falling" : "NOT falling") +
                    "; K = N against the CPU (max relative per point)";
    return result;
}

}  // namespace phantom::conformance
