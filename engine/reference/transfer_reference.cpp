#include "engine/reference/transfer_reference.h"

#include "engine/sh/basis.h"
#include "engine/sh/irradiance.h"

#include <cmath>
#include <vector>

namespace phantom::reference {

double unshadowedTransferRmsError(const scene::Mesh& mesh, std::span<const float> transfer, int order) {
    const size_t coefficients = sh::coefficientCount(order);
    std::vector<double> y(coefficients);
    double sum = 0;
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        sh::evaluateBasis(order, glm::dvec3(mesh.normals[v]), y);
        for (int l = 0; l < order; ++l) {
            for (int m = -l; m <= l; ++m) {
                const size_t c = sh::coefficientIndex(l, m);
                const double e = transfer[v * coefficients + c] - sh::clampedCosineBand(l) * y[c];
                sum += e * e;
            }
        }
    }
    return std::sqrt(sum / static_cast<double>(mesh.positions.size() * coefficients));
}

}  // namespace phantom::reference
