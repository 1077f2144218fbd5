#include "engine/sh/rotation.h"

#include "engine/sh/basis.h"
#include "engine/sh/quadrature.h"

#include <array>
#include <cmath>
#include <numbers>

namespace phantom::sh {

ShRgb rotate(const ShRgb& sh, const glm::dmat3& rotation) {
    const int bands = sh.bands;
    // The integrand has degree at most 2 (bands - 1): bands Gauss nodes in z, 2 bands azimuths.
    const GaussLegendre rule = gaussLegendre(bands);
    const int azimuths = 2 * bands;
    const glm::dmat3 inverse = glm::transpose(rotation);
    ShRgb out;
    out.bands = bands;
    out.coefficients.assign(sh.coefficients.size(), glm::dvec3(0.0));
    std::array<double, coefficientCount(kMaxBands)> here{}, there{};
    for (int i = 0; i < bands; ++i) {
        const double z = rule.nodes[i], ring = std::sqrt(std::max(0.0, 1.0 - z * z));
        for (int k = 0; k < azimuths; ++k) {
            const double phi = 2.0 * std::numbers::pi * (k + 0.5) / azimuths;
            const glm::dvec3 d{ring * std::cos(phi), ring * std::sin(phi), z};
            const double weight = rule.weights[i] * 2.0 * std::numbers::pi / azimuths;
            evaluateBasis(bands, d, here);
            evaluateBasis(bands, inverse * d, there);
            // f_rotated(d) = sum_j c_j Y_j(R^T d); its coefficient i gathers Y_i(d) f_rotated(d).
            for (int l = 0; l < bands; ++l) {
                glm::dvec3 value(0.0);
                for (int m = -l; m <= l; ++m) value += sh.coefficients[coefficientIndex(l, m)] * there[coefficientIndex(l, m)];
                for (int m = -l; m <= l; ++m) out.coefficients[coefficientIndex(l, m)] += value * here[coefficientIndex(l, m)] * weight;
            }
        }
    }
    return out;
}

}  // namespace phantom::sh
