#version 460
#extension GL_GOOGLE_include_directive : require
// Virtual fire, step 2a: each workgroup takes 256 consecutive particles and, for every life group,
// sums their intensity-weighted positions and intensities in particle order (no atomics, so the
// sums are the same bits every run). fire_group_reduce.comp adds the chunks.
layout(local_size_x = 256) in;

struct Particle {
    vec4 position;   // xyz: world position, w: remaining life (0, 1]
    vec4 intensity;  // rgb: intensity, w: spawn generation
};
layout(set = 0, binding = 0, std430) readonly buffer Particles {
    Particle particles[];
};
layout(set = 0, binding = 1, std430) writeonly buffer Partials {
    vec4 partials[];  // (chunk * groups + group) * 2 + {0: sum w*position, w: sum w; 1: sum intensity, w: count}
};

layout(push_constant) uniform Push {
    uint count;
    uint groups;
} push;

const uint kNoGroup = 0xffffffffu;

shared uint groupOf[256];
shared vec4 weighted[256];
shared vec3 heat[256];

void main() {
    const uint local = gl_LocalInvocationID.x;
    const uint index = gl_WorkGroupID.x * 256u + local;
    groupOf[local] = kNoGroup;
    if (index < push.count) {
        const Particle p = particles[index];
        // The group rule is defined in single precision; the CPU reference applies the same one.
        groupOf[local] = min(uint(p.position.w * float(push.groups)), push.groups - 1u);
        const float weight = p.intensity.r + p.intensity.g + p.intensity.b;
        weighted[local] = vec4(p.position.xyz * weight, weight);
        heat[local] = p.intensity.rgb;
    }
    barrier();
    for (uint group = local; group < push.groups; group += 256u) {
        vec4 position = vec4(0.0);
        vec4 intensity = vec4(0.0);
        for (uint j = 0u; j < 256u; ++j) {
            if (groupOf[j] != group) continue;
            position += weighted[j];
            intensity += vec4(heat[j], 1.0);
        }
        const uint slot = (gl_WorkGroupID.x * push.groups + group) * 2u;
        partials[slot] = position;
        partials[slot + 1u] = intensity;
    }
}
