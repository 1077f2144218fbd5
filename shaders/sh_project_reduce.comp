#version 460
#extension GL_GOOGLE_include_directive : require
// Live light probes, second half: one workgroup adds every group's partial sums (a tree per
// coefficient keeps float rounding low) into the probe's SH coefficients.
#include "sh_basis.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Partials {
    vec4 partials[];
};
layout(set = 0, binding = 1, std430) writeonly buffer Coefficients {
    vec4 coefficients[];
};

layout(push_constant) uniform Push {
    uint groups;
    uint bands;
} push;

shared vec3 scratch[64];

void main() {
    const uint count = push.bands * push.bands;
    for (uint c = 0; c < count; ++c) {
        vec3 sum = vec3(0.0);
        for (uint g = gl_LocalInvocationID.x; g < push.groups; g += 64) sum += partials[g * kMaxGpuBands * kMaxGpuBands + c].rgb;
        scratch[gl_LocalInvocationID.x] = sum;
        barrier();
        for (uint stride = 32; stride > 0; stride >>= 1) {
            if (gl_LocalInvocationID.x < stride) scratch[gl_LocalInvocationID.x] += scratch[gl_LocalInvocationID.x + stride];
            barrier();
        }
        if (gl_LocalInvocationID.x == 0) coefficients[c] = vec4(scratch[0], 0.0);
        barrier();
    }
}
