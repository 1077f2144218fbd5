#version 460
#extension GL_GOOGLE_include_directive : require
// Live light probes, first half: each workgroup projects a run of texels of a lat-long probe
// (OpenEXR's mapping, exact solid-angle weights as engine/sh/probe.cpp) onto SH and writes its
// partial sums; sh_project_reduce.comp adds the partials.
#include "constants.glsl"
#include "precise_trig.glsl"
#include "sh_basis.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform sampler2D probe;
layout(set = 0, binding = 1, std430) writeonly buffer Partials {
    vec4 partials[];  // group * kMaxGpuBands^2 + coefficient
};

layout(push_constant) uniform Push {
    uint width;
    uint height;
    uint bands;
    uint texelsPerGroup;
} push;

shared vec3 scratch[64];

void main() {
    const uint coefficients = push.bands * push.bands;
    vec3 sums[kMaxGpuBands * kMaxGpuBands];
    for (uint c = 0; c < coefficients; ++c) sums[c] = vec3(0.0);
    const float columnWidth = 2.0 * kPi / float(push.width - 1);
    const float rowHeight = kPi / float(push.height - 1);
    const uint first = gl_WorkGroupID.x * push.texelsPerGroup;
    const uint last = min(first + push.texelsPerGroup, push.width * push.height);
    float y[kMaxGpuBands * kMaxGpuBands];
    for (uint i = first + gl_LocalInvocationID.x; i < last; i += 64) {
        const uint x = i % push.width, row = i / push.width;
        const float latitude = 0.5 * kPi - rowHeight * float(row);
        const float top = min(0.5 * kPi, latitude + 0.5 * rowHeight);
        const float bottom = max(-0.5 * kPi, latitude - 0.5 * rowHeight);
        const float width = (x == 0 || x == push.width - 1) ? 0.5 * columnWidth : columnWidth;
        // sin(top) - sin(bottom) as a product: a difference of two close sines would lose digits.
        const float solidAngle = width * 2.0 * preciseSinCos(0.5 * (top + bottom)).y * preciseSinCos(0.5 * (top - bottom)).x;
        const float longitude = kPi - columnWidth * float(x);
        const vec2 lon = preciseSinCos(longitude), lat = preciseSinCos(latitude);
        const vec3 d = vec3(lon.x * lat.y, lat.x, lon.y * lat.y);
        const vec3 radiance = texelFetch(probe, ivec2(x, row), 0).rgb * solidAngle;
        shBasis(push.bands, d, y);
        for (uint c = 0; c < coefficients; ++c) sums[c] += radiance * y[c];
    }
    for (uint c = 0; c < coefficients; ++c) {
        scratch[gl_LocalInvocationID.x] = sums[c];
        barrier();
        for (uint stride = 32; stride > 0; stride >>= 1) {
            if (gl_LocalInvocationID.x < stride) scratch[gl_LocalInvocationID.x] += scratch[gl_LocalInvocationID.x + stride];
            barrier();
        }
        if (gl_LocalInvocationID.x == 0) partials[gl_WorkGroupID.x * kMaxGpuBands * kMaxGpuBands + c] = vec4(scratch[0], 0.0);
        barrier();
    }
}
