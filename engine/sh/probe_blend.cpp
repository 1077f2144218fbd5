#include "engine/sh/probe_blend.h"

#include <cmath>
#include <stdexcept>

namespace phantom::sh {

std::vector<double> blendWeights(std::span<const PlacedSh> probes, const glm::dvec3& position) {
    if (probes.empty()) throw std::invalid_argument("no probes to blend");
    std::vector<double> weights(probes.size(), 0.0);
    size_t atProbe = 0;
    for (size_t i = 0; i < probes.size(); ++i) {
        const glm::dvec3 d = position - probes[i].position;
        if (std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) <= kAtProbe) {
            weights[i] = 1.0;
            ++atProbe;
        }
    }
    if (atProbe > 0) {
        for (double& w : weights) w /= static_cast<double>(atProbe);
        return weights;
    }
    double total = 0.0;
    for (size_t i = 0; i < probes.size(); ++i) {
        const glm::dvec3 d = position - probes[i].position;
        weights[i] = 1.0 / std::pow(d.x * d.x + d.y * d.y + d.z * d.z, kInverseDistancePower / 2);
        total += weights[i];
    }
    for (double& w : weights) w /= total;
    return weights;
}

ShRgb blendProbes(std::span<const PlacedSh> probes, const glm::dvec3& position) {
    const std::vector<double> weights = blendWeights(probes, position);
    ShRgb out;
    out.bands = probes.front().sh.bands;
    out.coefficients.assign(coefficientCount(out.bands), glm::dvec3(0.0));
    for (size_t i = 0; i < probes.size(); ++i) {
        if (probes[i].sh.bands != out.bands || probes[i].sh.coefficients.size() != out.coefficients.size()) {
            throw std::invalid_argument("probes to blend have different SH orders");
        }
        for (size_t c = 0; c < out.coefficients.size(); ++c) out.coefficients[c] += weights[i] * probes[i].sh.coefficients[c];
    }
    return out;
}

}  // namespace phantom::sh
