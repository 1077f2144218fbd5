// Several probes in space: the SH lighting at a point, blended from probes taken at known places.
//
// Inverse-distance weighting (Shepard), w_i = 1 / |x - p_i|^2, normalised: it takes any number of
// probes in any arrangement (two, or coplanar ones, where a tetrahedralisation has no cells), its
// weights are non-negative and sum to 1, so the light stays a convex blend of measured light and
// never overshoots beyond the probes; with power 2 it is smooth away from the probes and flat at
// each probe, so an object moving between probes changes its light smoothly. At a probe's position
// (within kAtProbe) the weights are that probe's alone; coincident probes share it equally.
#pragma once

#include "engine/sh/probe.h"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace phantom::sh {

struct PlacedSh {
    glm::dvec3 position{0.0};  // where the probe was taken, in the frame of the query point
    ShRgb sh;                  // all with the same bands, in one common frame
};

constexpr double kInverseDistancePower = 2.0;
constexpr double kAtProbe = 1e-9;  // metres: closer than this is at the probe

// Each probe's weight at `position` (summing to 1). Throws std::invalid_argument for no probes.
std::vector<double> blendWeights(std::span<const PlacedSh> probes, const glm::dvec3& position);

// The weighted sum of the probes' coefficients. Throws std::invalid_argument for no probes or
// probes with different bands.
ShRgb blendProbes(std::span<const PlacedSh> probes, const glm::dvec3& position);

}  // namespace phantom::sh
