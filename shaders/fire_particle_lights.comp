#version 460
#extension GL_GOOGLE_include_directive : require
// Virtual fire, the reference grouping (K = N): every particle is its own point light.
#include "lights.glsl"

layout(local_size_x = 64) in;

struct Particle {
    vec4 position;   // xyz: world position, w: remaining life (0, 1]
    vec4 intensity;  // rgb: intensity, w: spawn generation
};
layout(set = 0, binding = 0, std430) readonly buffer Particles {
    Particle particles[];
};
layout(set = 0, binding = 1, std430) writeonly buffer Lights {
    Light lights[];
};

layout(push_constant) uniform Push {
    uint count;
    float range;
} push;

void main() {
    const uint index = gl_GlobalInvocationID.x;
    if (index >= push.count) return;
    Light light;
    light.position = vec4(particles[index].position.xyz, 1.0);
    light.direction = vec4(0.0);
    light.color = vec4(particles[index].intensity.rgb, push.range);
    light.cone = vec4(0.0, 0.0, float(kLightPoint), 0.0);
    lights[index] = light;
}
