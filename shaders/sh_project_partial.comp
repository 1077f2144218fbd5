#version 460
#extension GL_GOOGLE_include_directive : require
// Live light probes, first half: each invocation reduces one row of a lat-long probe to its
// 2 bands - 1 weighted column sums, sum_x L(x) share(x) {1, cos(m lon), sin(m lon)}, where share is
// 1/2 on OpenEXR's seam columns and 1 elsewhere (the separation of engine/sh/latlong_projection.h);
// sh_project_reduce.comp weighs the rows and turns the result into the probe frame. A row per
// invocation needs no barrier and no shared memory; the loops over m are unrolled to the most
// bands so that the sums stay in registers instead of a per-lane array in memory. Blocks of 64
// columns are summed apart and then added, which keeps float rounding near that of a tree; each
// block starts its longitude's sine and cosine afresh and turns them by one column per step (64
// turns drift by a few 1e-6 at most).
#extension GL_EXT_control_flow_attributes : require
#include "constants.glsl"
#include "precise_trig.glsl"
#include "sh_basis.glsl"

const uint kMaxTerms = 2 * kMaxGpuBands - 1;

layout(local_size_x = 64) in;
layout(set = 0, binding = 0) uniform sampler2D probe;
layout(set = 0, binding = 1, std430) writeonly buffer Rows {
    vec4 rows[];  // row * kMaxTerms + term
};

layout(push_constant) uniform Push {
    uint width;
    uint height;
    uint bands;
    uint centred;  // 1: pixel-centred; 0: OpenEXR's centres on the poles and the seam
} push;

void main() {
    const uint row = gl_GlobalInvocationID.x;
    if (row >= push.height) return;
    const bool centred = push.centred != 0;
    const float step = 2.0 * kPi / float(centred ? push.width : push.width - 1);
    const vec2 turn = preciseSinCos(-step);  // (sin, cos) of one column's longitude step
    vec3 sums[kMaxTerms], block[kMaxTerms];
    [[unroll]] for (uint k = 0; k < kMaxTerms; ++k) sums[k] = vec3(0.0);
    for (uint begin = 0; begin < push.width; begin += 64) {
        [[unroll]] for (uint k = 0; k < kMaxTerms; ++k) block[k] = vec3(0.0);
        vec2 once = preciseSinCos(kPi - step * (centred ? float(begin) + 0.5 : float(begin)));  // (sin, cos) of lon
        for (uint x = begin; x < min(begin + 64, push.width); ++x) {
            const float share = !centred && (x == 0 || x == push.width - 1) ? 0.5 : 1.0;
            const vec3 radiance = texelFetch(probe, ivec2(x, row), 0).rgb * share;
            vec2 multiple = vec2(0.0, 1.0);  // (sin, cos) of m lon, by angle addition
            block[0] += radiance;
            [[unroll]] for (uint m = 1; m < kMaxGpuBands; ++m) {
                if (m < push.bands) {
                    multiple = vec2(multiple.x * once.y + multiple.y * once.x, multiple.y * once.y - multiple.x * once.x);
                    block[2 * m - 1] += radiance * multiple.y;
                    block[2 * m] += radiance * multiple.x;
                }
            }
            once = vec2(once.x * turn.y + once.y * turn.x, once.y * turn.y - once.x * turn.x);
        }
        [[unroll]] for (uint k = 0; k < kMaxTerms; ++k) sums[k] += block[k];
    }
    [[unroll]] for (uint k = 0; k < kMaxTerms; ++k) {
        if (k < 2 * push.bands - 1) rows[row * kMaxTerms + k] = vec4(sums[k], 0.0);
    }
}
