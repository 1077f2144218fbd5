// Virtual fire's randomness: an integer hash of (seed, particle, generation, channel), never time or
// atomics, so a seed fixes every particle of every frame. The mixer is Wellons' "lowbias32"
// (third_party_notes); engine/reference/fire_reference.cpp evaluates the same rule on the CPU.
uint fireMix(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// Uniform in [0, 1) with 24 bits, so float and double see the same value.
float fireUniform(uint seed, uint particle, uint generation, uint channel) {
    uint h = fireMix(seed);
    h = fireMix(h ^ particle);
    h = fireMix(h ^ (generation * 8u + channel));
    return float(h >> 8) * (1.0 / 16777216.0);
}
