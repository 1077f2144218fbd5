// Virtual fire (issue 4, point 8): the GPU particle system against the CPU reference's closed form
// (double). 4096 particles at a frame time where no particle is near a birth, so both sides agree
// on every generation; positions within 1e-4 m, remaining life and intensity within float rounding.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/fire_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phantom::conformance {

CaseResult runFireParticlesMatchCpu(vk::Context& context) {
    const passes::FireParams fire = smallFire(4096, 11);
    const double seconds = safeFireTime(fire);
    const FireFrame frame = runFireFrame(context, fire, seconds, {}, false);
    const std::vector<reference::FireParticle> expected = reference::fireParticles(fire, seconds);

    // A newborn particle's intensity scale: near death the intensity itself approaches zero.
    const double newborn = double(fire.power) / fire.particleCount;
    double positionError = 0, lifeError = 0, intensityError = 0;
    size_t generationMismatches = 0;
    for (size_t i = 0; i < expected.size(); ++i) {
        const passes::GpuParticle& gpu = frame.particles[i];
        const reference::FireParticle& cpu = expected[i];
        if (static_cast<uint32_t>(gpu.intensity.w) != cpu.generation) ++generationMismatches;
        for (int axis = 0; axis < 3; ++axis) {
            positionError = std::max(positionError, std::abs(gpu.position[axis] - cpu.position[axis]));
            intensityError = std::max(intensityError, std::abs(gpu.intensity[axis] - cpu.intensity[axis]) / newborn);
        }
        lifeError = std::max(lifeError, std::abs(gpu.position.w - cpu.remaining));
    }
    CaseResult result;
    result.error = positionError;
    result.tolerance = 1e-4;
    result.passed = generationMismatches == 0 && positionError <= result.tolerance && lifeError <= 1e-5 &&
                    intensityError <= 1e-5;
    char detail[256];
    std::snprintf(detail, sizeof(detail),
                  "%u particles at t = %.4f s; max position error (m); remaining-life error %.2g (1e-5 allowed), "
                  "intensity error %.2g of a newborn's (1e-5 allowed), %zu generation mismatches",
                  fire.particleCount, seconds, lifeError, intensityError, generationMismatches);
    result.detail = detail;
    return result;
}

}  // namespace phantom::conformance
