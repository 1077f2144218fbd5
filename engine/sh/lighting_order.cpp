#include "engine/sh/lighting_order.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phantom::sh {

std::vector<glm::dvec3> vertexRadiance(std::span<const float> transfer, uint32_t stride, const ShRgb& lighting,
                                       const glm::dvec3& albedo, int bands) {
    const size_t used = coefficientCount(bands);
    if (used > stride || used > lighting.coefficients.size()) throw std::invalid_argument("lighting order above the baked order");
    const size_t vertices = transfer.size() / stride;
    std::vector<glm::dvec3> radiance(vertices);
    for (size_t v = 0; v < vertices; ++v) {
        glm::dvec3 e(0.0);
        for (size_t c = 0; c < used; ++c) e += static_cast<double>(transfer[v * stride + c]) * lighting.coefficients[c];
        radiance[v] = glm::max(e, glm::dvec3(0.0)) * albedo / std::numbers::pi;
    }
    return radiance;
}

std::vector<OrderError> errorByOrder(std::span<const float> transfer, uint32_t stride, int bakedBands,
                                     const ShRgb& lighting, const glm::dvec3& albedo) {
    const std::vector<glm::dvec3> full = vertexRadiance(transfer, stride, lighting, albedo, bakedBands);
    double largest = 0;
    for (const glm::dvec3& r : full) largest = std::max({largest, r.x, r.y, r.z});
    std::vector<OrderError> errors;
    for (int bands = 1; bands <= bakedBands; ++bands) {
        const std::vector<glm::dvec3> truncated = vertexRadiance(transfer, stride, lighting, albedo, bands);
        double worst = 0;
        for (size_t v = 0; v < full.size(); ++v) {
            const glm::dvec3 d = glm::abs(truncated[v] - full[v]);
            worst = std::max({worst, d.x, d.y, d.z});
        }
        errors.push_back({bands, largest > 0 ? worst / largest : 0.0});
    }
    return errors;
}

int lowestOrderMeeting(const std::vector<OrderError>& errors, double target) {
    for (const OrderError& e : errors) {
        if (e.maxError <= target) return e.bands;
    }
    return errors.empty() ? 0 : errors.back().bands;
}

}  // namespace phantom::sh
