// Virtual fire (issue 4, point 8): the GPU particle system against the CPU reference's closed form
// (double). 4096 particles at frame times where no particle is near a birth, so both sides agree on
// every generation: early (1.25 s) and after a year of burning (float time alone would be 2 s off);
// positions within 1e-4 m, remaining life and intensity (of a newborn's) within 1e-5.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/fire_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phantom::conformance {

namespace {

struct ParticleErrors {
    double position = 0, life = 0, intensity = 0;
    size_t generationMismatches = 0;
};

ParticleErrors compareParticles(vk::Context& context, const passes::FireParams& fire, double seconds) {
    const FireFrame frame = runFireFrame(context, fire, seconds, {}, false);
    const std::vector<reference::FireParticle> expected = reference::fireParticles(fire, seconds);
    // A newborn particle's intensity scale: near death the intensity itself approaches zero.
    const double newborn = double(fire.power) / fire.particleCount;
    ParticleErrors e;
    for (size_t i = 0; i < expected.size(); ++i) {
        const passes::GpuParticle& gpu = frame.particles[i];
        const reference::FireParticle& cpu = expected[i];
        if (gpu.intensity.w != static_cast<float>(cpu.generation)) ++e.generationMismatches;
        for (int axis = 0; axis < 3; ++axis) {
            e.position = std::max(e.position, std::abs(gpu.position[axis] - cpu.position[axis]));
            e.intensity = std::max(e.intensity, std::abs(gpu.intensity[axis] - cpu.intensity[axis]) / newborn);
        }
        e.life = std::max(e.life, std::abs(gpu.position.w - cpu.remaining));
    }
    return e;
}

}  // namespace

CaseResult runFireParticlesMatchCpu(vk::Context& context) {
    const passes::FireParams fire = smallFire(4096, 11);
    const double early = safeFireTime(fire);
    const double late = safeFireTime(fire, 365.0 * 86400.0);
    const ParticleErrors a = compareParticles(context, fire, early);
    const ParticleErrors b = compareParticles(context, fire, late);
    const auto good = [](const ParticleErrors& e) {
        return e.generationMismatches == 0 && e.position <= 1e-4 && e.life <= 1e-5 && e.intensity <= 1e-5;
    };
    CaseResult result;
    result.error = std::max(a.position, b.position);
    result.tolerance = 1e-4;
    result.passed = good(a) && good(b);
    char detail[320];
    std::snprintf(detail, sizeof(detail),
                  "%u particles at t = %.4f s and a year later (t = %.4f s); max position error (m); remaining-life "
                  "error %.2g (1e-5 allowed), intensity error %.2g of a newborn's (1e-5 allowed), %zu generation "
                  "mismatches",
                  fire.particleCount, early, late, std::max(a.life, b.life), std::max(a.intensity, b.intensity),
                  a.generationMismatches + b.generationMismatches);
    result.detail = detail;
    return result;
}

}  // namespace phantom::conformance
