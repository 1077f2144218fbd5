#version 460
#extension GL_GOOGLE_include_directive : require
// Live light probes, first half: each row of a lat-long probe reduced to its 2 bands - 1 weighted
// column sums, sum_x L(x) share(x) {1, cos(m lon), sin(m lon)}, where share is 1/2 on OpenEXR's seam
// columns and 1 elsewhere (the separation of engine/sh/latlong_projection.h); sh_project_reduce.comp
// weighs the rows and turns the result into the probe frame.
//
// A workgroup takes 8 rows, 8 invocations per row: invocation j of a row takes the columns j mod 8,
// so the 8 neighbouring invocations a CPU driver runs as one SIMD vector read 8 neighbouring texels.
// The loops over m are unrolled to the most bands so that the sums stay in registers. Each
// invocation sums blocks of 64 of its columns apart and then adds them (float rounding near that of
// a tree); each block starts its longitude's sine and cosine afresh and turns them by 8 columns per
// step. One barrier, then the first invocation of each row adds its row's 8 partial sums.
#extension GL_EXT_control_flow_attributes : require
#include "constants.glsl"
#include "precise_trig.glsl"
#include "sh_basis.glsl"

const uint kMaxTerms = 2 * kMaxGpuBands - 1;
const uint kPhases = 8;  // invocations per row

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

shared vec3 partial[64][kMaxTerms];

void main() {
    const uint lane = gl_LocalInvocationID.x, phase = lane % kPhases;
    const uint row = gl_WorkGroupID.x * (64 / kPhases) + lane / kPhases;
    const bool centred = push.centred != 0;
    const float step = 2.0 * kPi / float(centred ? push.width : push.width - 1);
    const vec2 turn = preciseSinCos(-step * float(kPhases));  // (sin, cos) of 8 columns' longitude step
    vec3 sums[kMaxTerms], block[kMaxTerms];
    [[unroll]] for (uint k = 0; k < kMaxTerms; ++k) sums[k] = vec3(0.0);
    if (row < push.height) {
        for (uint begin = phase; begin < push.width; begin += 64 * kPhases) {
            [[unroll]] for (uint k = 0; k < kMaxTerms; ++k) block[k] = vec3(0.0);
            vec2 once = preciseSinCos(kPi - step * (centred ? float(begin) + 0.5 : float(begin)));  // (sin, cos) of lon
            for (uint x = begin; x < min(begin + 64 * kPhases, push.width); x += kPhases) {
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
    }
    [[unroll]] for (uint k = 0; k < kMaxTerms; ++k) partial[lane][k] = sums[k];
    barrier();
    if (phase == 0 && row < push.height) {
        [[unroll]] for (uint k = 0; k < kMaxTerms; ++k) {
            if (k < 2 * push.bands - 1) {
                vec3 total = vec3(0.0);
                for (uint j = 0; j < kPhases; ++j) total += partial[lane + j][k];
                rows[row * kMaxTerms + k] = vec4(total, 0.0);
            }
        }
    }
}
