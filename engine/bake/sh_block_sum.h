// The weighted sum of the SH basis over a vertex's samples, sum_k w_k Y_c(s_k) for every coefficient
// c, in blocks: within a block of kShBlock samples the basis and the sum are float, one sample per
// SIMD lane (the same recurrence as sh::evaluateBasis: normalised P_l^m / sin^m times Re/Im of
// (x + i y)^m), and the block sums are added in double. Per sample this is a few float operations
// per coefficient where the double basis called per direction cost more than tracing the ray.
#pragma once

#include "engine/sh/conventions.h"

#include <array>
#include <cstddef>

namespace phantom::bake {

constexpr size_t kShBlock = 64;

class ShBlockSum {
public:
    explicit ShBlockSum(int bands);
    // Adds one block's sums to `total` (coefficientCount(bands) doubles). x, y, z: unit directions;
    // w: the weights, zero for samples that do not count (blocked, or past the end).
    void add(const float* x, const float* y, const float* z, const float* w, double* total) const;

private:
    int bands_;
    std::array<float, sh::kMaxBands> diagonal_{};
    std::array<std::array<float, sh::kMaxBands>, sh::kMaxBands> a_{}, b_{};  // [m][l]
};

}  // namespace phantom::bake
