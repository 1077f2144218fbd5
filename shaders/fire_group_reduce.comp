#version 460
#extension GL_GOOGLE_include_directive : require
// Virtual fire, step 2b: one workgroup per life group adds the chunks' partial sums in a fixed
// order (strided per thread, then a shared-memory tree) and writes the group's point light: the
// intensity-weighted mean position and the summed intensity. An empty group gets zero intensity
// at the emitter, never a division by zero.
#include "lights.glsl"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Partials {
    vec4 partials[];
};
layout(set = 0, binding = 1, std430) writeonly buffer Lights {
    Light lights[];
};

layout(push_constant) uniform Push {
    vec4 emitter;  // xyz: where an empty group's light sits, w: the lights' range
    uint chunks;
    uint groups;
} push;

shared vec4 positionSums[64];
shared vec4 intensitySums[64];

void main() {
    const uint group = gl_WorkGroupID.x;
    const uint local = gl_LocalInvocationID.x;
    vec4 position = vec4(0.0);
    vec4 intensity = vec4(0.0);
    for (uint chunk = local; chunk < push.chunks; chunk += 64u) {
        const uint slot = (chunk * push.groups + group) * 2u;
        position += partials[slot];
        intensity += partials[slot + 1u];
    }
    positionSums[local] = position;
    intensitySums[local] = intensity;
    barrier();
    for (uint stride = 32u; stride > 0u; stride >>= 1) {
        if (local < stride) {
            positionSums[local] += positionSums[local + stride];
            intensitySums[local] += intensitySums[local + stride];
        }
        barrier();
    }
    if (local != 0u) return;
    const float weight = positionSums[0].w;
    Light light;
    light.position = vec4(weight > 0.0 ? positionSums[0].xyz / weight : push.emitter.xyz, 1.0);
    light.direction = vec4(0.0);
    light.color = vec4(weight > 0.0 ? intensitySums[0].rgb : vec3(0.0), push.emitter.w);
    light.cone = vec4(0.0, 0.0, float(kLightPoint), 0.0);
    lights[group] = light;
}
