// The real SH basis of engine/sh/conventions.h (no Condon-Shortley phase, +z polar axis, index
// l*l + l + m), by the same normalised recurrence as engine/sh/basis.cpp. Up to kMaxGpuBands.
const uint kMaxGpuBands = 8;

void shBasis(uint bands, vec3 d, out float y[kMaxGpuBands * kMaxGpuBands]) {
    float cosine = 1.0, sine = 0.0;
    float diagonal = 0.28209479177387814;  // 1 / (2 sqrt(pi))
    for (uint m = 0; m < bands; ++m) {
        if (m > 0) {
            diagonal *= sqrt((2.0 * float(m) + 1.0) / (2.0 * float(m)));
            const float nextCosine = d.x * cosine - d.y * sine;
            sine = d.x * sine + d.y * cosine;
            cosine = nextCosine;
        }
        const float scale = m == 0 ? 1.0 : 1.4142135623730951;
        float previous = 0.0, current = diagonal;
        for (uint l = m; l < bands; ++l) {
            if (l > m) {
                const float fl = float(l), fm = float(m);
                const float a = sqrt((4.0 * fl * fl - 1.0) / (fl * fl - fm * fm));
                const float b = sqrt(((fl - 1.0) * (fl - 1.0) - fm * fm) / (4.0 * (fl - 1.0) * (fl - 1.0) - 1.0));
                const float next = a * (d.z * current - b * previous);
                previous = current;
                current = next;
            }
            const uint center = l * l + l;
            if (m == 0) {
                y[center] = current;
            } else {
                y[center + m] = scale * current * cosine;
                y[center - m] = scale * current * sine;
            }
        }
    }
}
