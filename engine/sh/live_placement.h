// A live probe's share of an object's light (issue 13, point 4), split so that the GPU applies it
// each frame to whatever the live probe measured: lighting_model = weight * M * live + fixedShare,
// where M turns probe-frame coefficients into the object's model frame (L_model(d) = L_world(R d),
// R world-from-model), weight is the live probe's inverse-distance weight at the object's position
// among all the scene's probes (probe_blend.h), and fixedShare is the file probes' weighted sum,
// already in the model frame. For a constant live probe this is blendProbes at the object's
// position turned into its frame: the light a file probe of the same content would give.
#pragma once

#include "engine/sh/probe_blend.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <span>
#include <vector>

namespace phantom::sh {

// The matrix M (count x count, row-major) with rotate(sh, rotation) = M sh in every channel.
std::vector<double> rotationMatrix(int bands, const glm::dmat3& rotation);

struct LiveShare {
    std::vector<double> rotation;  // row-major, coefficientCount(bands) squared
    double weight = 0;
    ShRgb fixedShare;
};

// `fileProbes` in the world frame (may be empty); the live probe is taken at `livePosition`, its
// coefficients in the frame worldFromLiveProbe turns into the world. `worldFromModel` is a rigid
// transform (with uniform scale); the object's position is its origin. Throws
// std::invalid_argument for file probes of another order.
LiveShare liveShare(std::span<const PlacedSh> fileProbes, const glm::dvec3& livePosition, const glm::dmat3& worldFromLiveProbe,
                    const glm::dmat4& worldFromModel, int bands);

}  // namespace phantom::sh
