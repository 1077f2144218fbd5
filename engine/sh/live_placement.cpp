#include "engine/sh/live_placement.h"

#include "engine/sh/rotation.h"

#include <glm/glm.hpp>

#include <stdexcept>

namespace phantom::sh {

namespace {

glm::dmat3 rotationOf(const glm::dmat4& m) {
    glm::dmat3 r(m);
    for (int c = 0; c < 3; ++c) r[c] = glm::normalize(r[c]);
    return r;
}

}  // namespace

std::vector<double> rotationMatrix(int bands, const glm::dmat3& rotation) {
    const size_t count = coefficientCount(bands);
    std::vector<double> matrix(count * count, 0.0);
    // Column k is the rotation of the k-th basis function (rotate is linear).
    for (size_t k = 0; k < count; ++k) {
        ShRgb unit;
        unit.bands = bands;
        unit.coefficients.assign(count, glm::dvec3(0.0));
        unit.coefficients[k] = glm::dvec3(1.0);
        const ShRgb turned = rotate(unit, rotation);
        for (size_t c = 0; c < count; ++c) matrix[c * count + k] = turned.coefficients[c].x;
    }
    return matrix;
}

LiveShare liveShare(std::span<const PlacedSh> fileProbes, const glm::dvec3& livePosition, const glm::dmat3& worldFromLiveProbe,
                    const glm::dmat4& worldFromModel, int bands) {
    std::vector<PlacedSh> all(fileProbes.begin(), fileProbes.end());
    for (const PlacedSh& p : all) {
        if (p.sh.bands != bands) throw std::invalid_argument("a file probe's SH order differs from the live probe's");
    }
    PlacedSh live;
    live.position = livePosition;
    live.sh.bands = bands;
    live.sh.coefficients.assign(coefficientCount(bands), glm::dvec3(0.0));
    all.push_back(live);
    const glm::dvec3 position(worldFromModel[3]);
    const std::vector<double> weights = blendWeights(all, position);
    const glm::dmat3 modelFromWorld = glm::transpose(rotationOf(worldFromModel));

    LiveShare share;
    share.weight = weights.back();
    share.rotation = rotationMatrix(bands, modelFromWorld * worldFromLiveProbe);
    ShRgb fixedWorld;
    fixedWorld.bands = bands;
    fixedWorld.coefficients.assign(coefficientCount(bands), glm::dvec3(0.0));
    for (size_t i = 0; i + 1 < all.size(); ++i) {
        for (size_t c = 0; c < fixedWorld.coefficients.size(); ++c) fixedWorld.coefficients[c] += weights[i] * all[i].sh.coefficients[c];
    }
    share.fixedShare = rotate(fixedWorld, modelFromWorld);
    return share;
}

}  // namespace phantom::sh
