#version 460
#extension GL_GOOGLE_include_directive : require
// Virtual fire, step 1: every particle's state at the frame time, in closed form from its index,
// its spawn generation and the time (docs/fire.md), so nothing carries between frames.
#include "constants.glsl"
#include "fire_hash.glsl"

layout(local_size_x = 64) in;

struct Particle {
    vec4 position;   // xyz: world position, w: remaining life (0, 1]
    vec4 intensity;  // rgb: point-light intensity, w: spawn generation
};
layout(set = 0, binding = 0, std430) writeonly buffer Particles {
    Particle particles[];
};

layout(push_constant) uniform Push {
    vec4 emitter;  // xyz: position, w: radius
    uint livesElapsed;      // floor(time / lifetime), split off on the host so float keeps its
    float lifeFraction;     // precision however long the fire burns: time / lifetime - livesElapsed
    float lifetime;
    float riseSpeed;
    float buoyancy;
    float turbulence;
    float power;
    uint count;
    uint seed;
} push;

const vec3 kEmberColor = vec3(1.0, 0.25, 0.04);
const vec3 kFlameColor = vec3(1.0, 0.7, 0.3);

void main() {
    const uint index = gl_GlobalInvocationID.x;
    if (index >= push.count) return;
    // Each particle is born at its own phase of the cycle, so births are spread evenly in time.
    const float lives = push.lifeFraction + fireUniform(push.seed, index, 0u, 7u);
    const float livesDone = floor(lives);
    const uint generation = push.livesElapsed + uint(livesDone);
    const float s = lives - livesDone;  // fraction of the life already lived
    const float age = s * push.lifetime;

    const float radius = push.emitter.w * sqrt(fireUniform(push.seed, index, generation, 0u));
    const float angle = 2.0 * kPi * fireUniform(push.seed, index, generation, 1u);
    const float rise = push.riseSpeed * (0.75 + 0.5 * fireUniform(push.seed, index, generation, 2u));
    const float swayX = 2.0 * kPi * fireUniform(push.seed, index, generation, 3u);
    const float swayZ = 2.0 * kPi * fireUniform(push.seed, index, generation, 4u);

    // The flame narrows as it rises: the birth offset shrinks while the sway grows.
    const float narrowing = 1.0 - 0.6 * s;
    vec3 position = push.emitter.xyz;
    position.x += radius * cos(angle) * narrowing + push.turbulence * s * sin(6.0 * kPi * s + swayX);
    position.z += radius * sin(angle) * narrowing + push.turbulence * s * sin(6.0 * kPi * s + swayZ);
    position.y += rise * age + 0.5 * push.buoyancy * age * age;

    const float remaining = 1.0 - s;
    const vec3 intensity = push.power / float(push.count) * remaining * mix(kEmberColor, kFlameColor, remaining);
    particles[index].position = vec4(position, remaining);
    particles[index].intensity = vec4(intensity, float(generation));
}
