#include "engine/sh/basis.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace phantom::sh {
namespace {

// The recurrence's constants depend on (l, m) only: computed once, by the same expressions in the
// same order as they would be per call, so every value is the same to the bit.
struct RecurrenceConstants {
    std::array<double, kMaxBands> diagonal{};                      // normalised P_m^m / sin^m
    std::array<std::array<double, kMaxBands>, kMaxBands> a{}, b{};  // [m][l]

    RecurrenceConstants() {
        double d = 0.5 / std::sqrt(std::numbers::pi);
        for (int m = 0; m < kMaxBands; ++m) {
            if (m > 0) d *= std::sqrt((2.0 * m + 1.0) / (2.0 * m));
            diagonal[m] = d;
            for (int l = m + 1; l < kMaxBands; ++l) {
                a[m][l] = std::sqrt((4.0 * l * l - 1.0) / (static_cast<double>(l) * l - static_cast<double>(m) * m));
                b[m][l] = std::sqrt((static_cast<double>(l - 1) * (l - 1) - static_cast<double>(m) * m) /
                                    (4.0 * (l - 1) * (l - 1) - 1.0));
            }
        }
    }
};

const RecurrenceConstants& recurrenceConstants() {
    static const RecurrenceConstants constants;
    return constants;
}

}  // namespace

void evaluateBasis(int bands, const glm::dvec3& direction, std::span<double> out) {
    if (bands < 1 || bands > kMaxBands) throw std::invalid_argument("SH bands must be 1.." + std::to_string(kMaxBands));
    if (out.size() < coefficientCount(bands)) throw std::invalid_argument("SH output span too small");
    const double length = std::sqrt(direction.x * direction.x + direction.y * direction.y + direction.z * direction.z);
    if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("SH direction is zero or not finite");
    const double x = direction.x / length, y = direction.y / length, z = direction.z / length;
    const RecurrenceConstants& k = recurrenceConstants();

    double cosine = 1.0, sine = 0.0;   // Re and Im of (x + i y)^m
    for (int m = 0; m < bands; ++m) {
        if (m > 0) {
            const double nextCosine = x * cosine - y * sine;
            sine = x * sine + y * cosine;
            cosine = nextCosine;
        }
        const double scale = m == 0 ? 1.0 : std::numbers::sqrt2;
        double previous = 0.0, current = k.diagonal[m];  // l = m - 1 (zero) and l = m
        for (int l = m; l < bands; ++l) {
            if (l > m) {
                const double next = k.a[m][l] * (z * current - k.b[m][l] * previous);
                previous = current;
                current = next;
            }
            if (m == 0) {
                out[coefficientIndex(l, 0)] = current;
            } else {
                out[coefficientIndex(l, m)] = scale * current * cosine;
                out[coefficientIndex(l, -m)] = scale * current * sine;
            }
        }
    }
}

}  // namespace phantom::sh
