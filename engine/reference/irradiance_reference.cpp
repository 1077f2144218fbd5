#include "engine/reference/irradiance_reference.h"

#include <cmath>

namespace phantom::reference {

std::vector<double> bruteForceIrradiance(const sh::Probe& probe, const std::vector<glm::dvec3>& normals) {
    std::vector<double> result(normals.size(), 0.0);
    sh::forEachTexel(probe, [&](uint32_t x, uint32_t y, const glm::dvec3& w, double dw) {
        const double radiance = probe.pixel(x, y).g * dw;
        for (size_t i = 0; i < normals.size(); ++i) {
            const double c = normals[i].x * w.x + normals[i].y * w.y + normals[i].z * w.z;
            if (c > 0) result[i] += radiance * c;
        }
    });
    return result;
}

std::vector<glm::dvec3> spreadNormals(int count) {
    std::vector<glm::dvec3> normals;
    for (int i = 0; i < count; ++i) {
        const double z = 1 - (i + 0.5) * 2.0 / count, ring = std::sqrt(1 - z * z), phi = i * 2.399963229728653;
        normals.push_back({ring * std::cos(phi), ring * std::sin(phi), z});
    }
    return normals;
}

}  // namespace phantom::reference
