// sin and cos to about float precision for |x| up to a few pi, from polynomials rather than the
// built-ins: Vulkan requires those only to 2^-11 absolute, which some devices (SwiftShader) use, and
// the SH projection must match the CPU to 1e-4 of L00.
// Range reduction x = r + k pi/2 with pi/2 split in two (Cody and Waite): the high part has few
// mantissa bits, so k times it is exact.
vec2 preciseSinCos(float x) {
    const float halfPiHigh = 1.5703125;              // 201 / 128
    const float halfPiLow = 4.83826794896619231e-4;  // pi / 2 - halfPiHigh
    const float k = round(x * 0.636619772367581343);
    const float r = (x - k * halfPiHigh) - k * halfPiLow;
    const float r2 = r * r;
    // Taylor series to r^11 and r^10: below 2e-10 for |r| <= pi / 4.
    const float s = r * (1.0 + r2 * (-1.0 / 6.0 + r2 * (1.0 / 120.0 + r2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0 +
                    r2 * (-1.0 / 39916800.0))))));
    const float c = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24.0 + r2 * (-1.0 / 720.0 + r2 * (1.0 / 40320.0 +
                    r2 * (-1.0 / 3628800.0)))));
    switch (int(k) & 3) {  // sin and cos of r + k pi / 2
        case 0: return vec2(s, c);
        case 1: return vec2(c, -s);
        case 2: return vec2(-s, -c);
        default: return vec2(-c, s);
    }
}
