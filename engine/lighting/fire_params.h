// Virtual fire: what a fire is (its emitter and particle rules) and the GPU particle record. Shared
// by the particle pass, the grouping pass and the CPU reference (engine/reference/fire_reference),
// which evaluate the same closed form independently; docs/fire.md gives the model. Below both
// passes/ and engine/reference, so that each includes it without the other.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace phantom::lighting {

struct FireParams {
    glm::vec3 emitterPosition{0.0f};  // world space, +Y is up
    float emitterRadius = 0.03f;      // metres: particles are born on a horizontal disc of this radius
    uint32_t particleCount = 1024;
    uint32_t seed = 1;
    float lifetime = 1.0f;        // seconds from birth to death
    float riseSpeed = 0.4f;       // m/s at birth (each particle 0.75x..1.25x)
    float buoyancy = 0.8f;        // m/s^2 upward acceleration
    float turbulence = 0.02f;     // metres of lateral sway at the end of a life
    float power = 1.0f;           // the summed intensity of all particles if all were newborn
};

// One particle, std430 (fire_particles.comp writes it).
struct GpuParticle {
    glm::vec4 position;   // xyz: world position, w: remaining life, (0, 1]
    glm::vec4 intensity;  // rgb: point-light intensity, w: the spawn generation (exact below 2^24)
};
static_assert(sizeof(GpuParticle) == 32, "std430 layout of Particle in fire_particles.comp");

// Throws std::invalid_argument naming the bad field and its value.
inline void checkFireParams(const FireParams& fire) {
    const auto fail = [](const std::string& what) { throw std::invalid_argument("fire: " + what); };
    for (int axis = 0; axis < 3; ++axis) {
        if (!std::isfinite(fire.emitterPosition[axis])) {
            fail("emitter position component " + std::to_string(axis) + " is " + std::to_string(fire.emitterPosition[axis]) +
                 " (must be finite)");
        }
    }
    if (fire.particleCount == 0) fail("particle count N = 0 (must be at least 1)");
    if (!(fire.emitterRadius >= 0.0f) || !std::isfinite(fire.emitterRadius)) {
        fail("emitter radius " + std::to_string(fire.emitterRadius) + " (must be finite and >= 0)");
    }
    if (!(fire.lifetime > 0.0f) || !std::isfinite(fire.lifetime)) {
        fail("lifetime " + std::to_string(fire.lifetime) + " s (must be finite and > 0)");
    }
    const float rest[] = {fire.riseSpeed, fire.buoyancy, fire.turbulence, fire.power};
    const char* names[] = {"rise speed", "buoyancy", "turbulence", "power"};
    for (int i = 0; i < 4; ++i) {
        if (!std::isfinite(rest[i])) fail(std::string(names[i]) + " is " + std::to_string(rest[i]) + " (must be finite)");
    }
}

// Throws std::invalid_argument unless 1 <= groups <= particles.
inline void checkFireGroups(uint32_t groups, uint32_t particles) {
    if (groups == 0) throw std::invalid_argument("fire: group count K = 0 (must be at least 1)");
    if (particles == 0) throw std::invalid_argument("fire: particle count N = 0 (must be at least 1)");
    if (groups > particles) {
        throw std::invalid_argument("fire: group count K = " + std::to_string(groups) + " exceeds the particle count N = " +
                                    std::to_string(particles));
    }
}

// Lives already completed at `lives` (time / lifetime, >= 0), counted modulo 2^32 like the hash's
// generation input, so any frame time has a generation.
inline uint32_t fireLivesElapsed(double lives) { return static_cast<uint32_t>(std::fmod(std::floor(lives), 4294967296.0)); }

// Frame time: the simulation is a function of it, so it must be a finite, non-negative number.
inline void checkFireTime(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0.0) {
        throw std::invalid_argument("fire: time " + std::to_string(seconds) + " s (must be finite and >= 0)");
    }
}

}  // namespace phantom::lighting
