#include "engine/bake/sh_block_sum.h"

#include "engine/bake/simd_clones.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phantom::bake {
namespace {

// Partial sums in kLanes independent accumulators (which the compiler keeps in SIMD registers),
// then added pairwise: a fixed order, so the result does not depend on the thread or the shard.
constexpr size_t kLanes = 16;

using Constants = std::array<std::array<float, sh::kMaxBands>, sh::kMaxBands>;

inline double dot(const float* a, const float* b) {
    float lanes[kLanes] = {};
    for (size_t k = 0; k < kShBlock; k += kLanes) {
        for (size_t lane = 0; lane < kLanes; ++lane) lanes[lane] += a[k + lane] * b[k + lane];
    }
    for (size_t width = kLanes / 2; width > 0; width /= 2) {
        for (size_t lane = 0; lane < width; ++lane) lanes[lane] += lanes[lane + width];
    }
    return lanes[0];
}

PHANTOM_SIMD_CLONES
void addBlock(int bands, const float* diagonal, const Constants& a, const Constants& b, const float* x, const float* y,
              const float* z, const float* w, double* total) {
    alignas(64) float cosine[kShBlock], sine[kShBlock];  // Re and Im of (x + i y)^m
    alignas(64) float weightCos[kShBlock], weightSin[kShBlock];
    alignas(64) float previous[kShBlock], current[kShBlock];
    for (size_t k = 0; k < kShBlock; ++k) {
        cosine[k] = 1;
        sine[k] = 0;
    }
    for (int m = 0; m < bands; ++m) {
        const float scale = m == 0 ? 1.0f : std::numbers::sqrt2_v<float>;
        if (m > 0) {
            for (size_t k = 0; k < kShBlock; ++k) {
                const float nextCosine = x[k] * cosine[k] - y[k] * sine[k];
                sine[k] = x[k] * sine[k] + y[k] * cosine[k];
                cosine[k] = nextCosine;
            }
        }
        for (size_t k = 0; k < kShBlock; ++k) {
            weightCos[k] = scale * w[k] * cosine[k];
            weightSin[k] = scale * w[k] * sine[k];
            previous[k] = 0;
            current[k] = diagonal[m];
        }
        for (int l = m; l < bands; ++l) {
            if (l > m) {
                const float alpha = a[m][l], beta = b[m][l];
                for (size_t k = 0; k < kShBlock; ++k) {
                    const float next = alpha * (z[k] * current[k] - beta * previous[k]);
                    previous[k] = current[k];
                    current[k] = next;
                }
            }
            total[sh::coefficientIndex(l, m)] += dot(weightCos, current);
            if (m > 0) total[sh::coefficientIndex(l, -m)] += dot(weightSin, current);
        }
    }
}

}  // namespace

ShBlockSum::ShBlockSum(int bands) : bands_(bands) {
    if (bands < 1 || bands > sh::kMaxBands) throw std::invalid_argument("SH bands must be 1..16");
    double d = 0.5 / std::sqrt(std::numbers::pi);
    for (int m = 0; m < bands; ++m) {
        if (m > 0) d *= std::sqrt((2.0 * m + 1.0) / (2.0 * m));
        diagonal_[m] = static_cast<float>(d);
        for (int l = m + 1; l < bands; ++l) {
            a_[m][l] = static_cast<float>(std::sqrt((4.0 * l * l - 1.0) / (static_cast<double>(l) * l - static_cast<double>(m) * m)));
            b_[m][l] = static_cast<float>(std::sqrt((static_cast<double>(l - 1) * (l - 1) - static_cast<double>(m) * m) /
                                                    (4.0 * (l - 1) * (l - 1) - 1.0)));
        }
    }
}

void ShBlockSum::add(const float* x, const float* y, const float* z, const float* w, double* total) const {
    addBlock(bands_, diagonal_.data(), a_, b_, x, y, z, w, total);
}

}  // namespace phantom::bake
