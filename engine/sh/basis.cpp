#include "engine/sh/basis.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace phantom::sh {

void evaluateBasis(int bands, const glm::dvec3& direction, std::span<double> out) {
    if (bands < 1 || bands > kMaxBands) throw std::invalid_argument("SH bands must be 1.." + std::to_string(kMaxBands));
    if (out.size() < coefficientCount(bands)) throw std::invalid_argument("SH output span too small");
    const double length = std::sqrt(direction.x * direction.x + direction.y * direction.y + direction.z * direction.z);
    if (!(length > 0.0) || !std::isfinite(length)) throw std::invalid_argument("SH direction is zero or not finite");
    const double x = direction.x / length, y = direction.y / length, z = direction.z / length;

    double cosine = 1.0, sine = 0.0;   // Re and Im of (x + i y)^m
    double diagonal = 0.5 / std::sqrt(std::numbers::pi);  // normalised P_m^m / sin^m, m = 0
    for (int m = 0; m < bands; ++m) {
        if (m > 0) {
            diagonal *= std::sqrt((2.0 * m + 1.0) / (2.0 * m));
            const double nextCosine = x * cosine - y * sine;
            sine = x * sine + y * cosine;
            cosine = nextCosine;
        }
        const double scale = m == 0 ? 1.0 : std::numbers::sqrt2;
        double previous = 0.0, current = diagonal;  // l = m - 1 (zero) and l = m
        for (int l = m; l < bands; ++l) {
            if (l > m) {
                const double a = std::sqrt((4.0 * l * l - 1.0) / (static_cast<double>(l) * l - static_cast<double>(m) * m));
                const double b = std::sqrt((static_cast<double>(l - 1) * (l - 1) - static_cast<double>(m) * m) /
                                           (4.0 * (l - 1) * (l - 1) - 1.0));
                const double next = a * (z * current - b * previous);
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
