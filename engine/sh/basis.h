// Evaluation of the real SH basis (conventions.h) for any direction, up to kMaxBands bands.
//
// The associated Legendre part is computed already normalised, by the three-term recurrence on
// P_l^m / sin^m(theta), and the sin^m(theta) cos/sin(m phi) part as Re/Im of (x + i y)^m: no
// factorial is ever formed (no overflow), and nothing divides by sin(theta), so the poles are exact.
#pragma once

#include "engine/sh/conventions.h"

#include <glm/vec3.hpp>

#include <span>

namespace phantom::sh {

// Writes coefficientCount(bands) values into `out`. `direction` need not be unit length: it is
// normalised first (a zero vector throws std::invalid_argument).
void evaluateBasis(int bands, const glm::dvec3& direction, std::span<double> out);

}  // namespace phantom::sh
