#version 460
#extension GL_GOOGLE_include_directive : require
// Live light probes, second half: one workgroup weighs every row's column sums by the row's exact
// solid angle and its Legendre terms, which gives the coefficients in the polar frame
// d' = (d.z, d.x, d.y) where latitude is the polar angle; then turns them into the probe frame,
// f(d) = g(d'), by a product quadrature exact for the band-limited integrand (as
// engine/sh/rotation.cpp: Gauss-Legendre in z, uniform in azimuth).
#include "constants.glsl"
#include "precise_trig.glsl"
#include "sh_basis.glsl"

const uint kMaxTerms = 2 * kMaxGpuBands - 1;
const uint kMaxCoefficients = kMaxGpuBands * kMaxGpuBands;
const uint kChunk = 16;  // coefficients reduced across the workgroup at once

layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) readonly buffer Rows {
    vec4 rows[];
};
layout(set = 0, binding = 1, std430) writeonly buffer Coefficients {
    vec4 coefficients[];
};

layout(push_constant) uniform Push {
    uint width;
    uint height;
    uint bands;
    uint centred;
} push;

shared vec3 scratch[64][kChunk];
shared vec3 total[kMaxCoefficients];

// total[c] = the sum over the workgroup's invocations of their values[c], for c < count.
void sumAcrossWorkgroup(vec3 values[kMaxCoefficients], uint count) {
    const uint lane = gl_LocalInvocationID.x;
    for (uint begin = 0; begin < count; begin += kChunk) {
        for (uint k = 0; k < kChunk; ++k) scratch[lane][k] = begin + k < count ? values[begin + k] : vec3(0.0);
        barrier();
        for (uint stride = 32; stride > 0; stride >>= 1) {
            if (lane < stride) {
                for (uint k = 0; k < kChunk; ++k) scratch[lane][k] += scratch[lane + stride][k];
            }
            barrier();
        }
        if (lane < kChunk && begin + lane < count) total[begin + lane] = scratch[0][lane];
        barrier();
    }
}

// Node i of the n-point Gauss-Legendre rule and its weight, by Newton's method on P_n (as
// engine/sh/quadrature.cpp).
vec2 gaussLegendre(uint n, uint i) {
    float x = cos(kPi * (float(i) + 0.75) / (float(n) + 0.5));
    float derivative = 1.0;
    for (int iteration = 0; iteration < 8; ++iteration) {
        float p0 = 1.0, p1 = x;
        for (uint k = 2; k <= n; ++k) {
            const float p2 = ((2.0 * float(k) - 1.0) * x * p1 - (float(k) - 1.0) * p0) / float(k);
            p0 = p1;
            p1 = p2;
        }
        const float pn = n == 1 ? x : p1, pnm1 = n == 1 ? 1.0 : p0;
        derivative = float(n) * (x * pn - pnm1) / (x * x - 1.0);
        x -= pn / derivative;
    }
    return vec2(x, 2.0 / ((1.0 - x * x) * derivative * derivative));
}

void main() {
    const uint lane = gl_LocalInvocationID.x;
    const uint bands = push.bands, count = bands * bands;
    const bool centred = push.centred != 0;
    const float rowHeight = kPi / float(centred ? push.height : push.height - 1);
    const float columnWidth = 2.0 * kPi / float(centred ? push.width : push.width - 1);
    vec3 sums[kMaxCoefficients];
    for (uint c = 0; c < kMaxCoefficients; ++c) sums[c] = vec3(0.0);
    float y[kMaxCoefficients];
    for (uint row = lane; row < push.height; row += 64) {
        const float latitude = 0.5 * kPi - rowHeight * (centred ? float(row) + 0.5 : float(row));
        const float top = min(0.5 * kPi, latitude + 0.5 * rowHeight);
        const float bottom = max(-0.5 * kPi, latitude - 0.5 * rowHeight);
        // sin(top) - sin(bottom) as a product: a difference of two close sines would lose digits.
        const float weight = columnWidth * 2.0 * preciseSinCos(0.5 * (top + bottom)).y * preciseSinCos(0.5 * (top - bottom)).x;
        const vec2 lat = preciseSinCos(latitude);
        // At azimuth 0 of the polar frame the basis is its Legendre part alone.
        shBasis(bands, vec3(lat.y, 0.0, lat.x), y);
        const uint at = row * kMaxTerms;
        for (uint l = 0; l < bands; ++l) {
            const uint centre = l * l + l;
            sums[centre] += weight * y[centre] * rows[at].rgb;
            for (uint m = 1; m <= l; ++m) {
                const float k = weight * y[centre + m];
                sums[centre + m] += k * rows[at + 2 * m - 1].rgb;
                sums[centre - m] += k * rows[at + 2 * m].rgb;
            }
        }
    }
    sumAcrossWorkgroup(sums, count);  // total: the polar frame's coefficients

    for (uint c = 0; c < kMaxCoefficients; ++c) sums[c] = vec3(0.0);
    const uint azimuths = 2 * bands;
    for (uint q = lane; q < bands * azimuths; q += 64) {
        const vec2 node = gaussLegendre(bands, q / azimuths);
        const vec2 phi = preciseSinCos(2.0 * kPi * (float(q % azimuths) + 0.5) / float(azimuths));
        const float ring = sqrt(max(0.0, 1.0 - node.x * node.x));
        const vec3 d = vec3(ring * phi.y, ring * phi.x, node.x);
        shBasis(bands, vec3(d.z, d.x, d.y), y);
        vec3 f = vec3(0.0);
        for (uint c = 0; c < count; ++c) f += total[c] * y[c];
        f *= node.y * 2.0 * kPi / float(azimuths);
        shBasis(bands, d, y);
        for (uint c = 0; c < count; ++c) sums[c] += f * y[c];
    }
    barrier();  // every invocation has read the polar coefficients before total is reused
    sumAcrossWorkgroup(sums, count);
    if (lane < count) coefficients[lane] = vec4(total[lane], 0.0);
}
