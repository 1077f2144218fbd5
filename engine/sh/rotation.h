// Rotation of SH coefficients (the probe's frame against the marker's or the world's).
#pragma once

#include "engine/sh/probe.h"

#include <glm/mat3x3.hpp>

namespace phantom::sh {

// Coefficients of f(R^T d), given those of f(d): the environment turned by R. Each band's matrix
// is the exact integral of Y_l,i(d) Y_l,j(R^T d) over the sphere, by a product quadrature that is
// exact for the band-limited integrand.
ShRgb rotate(const ShRgb& sh, const glm::dmat3& rotation);

}  // namespace phantom::sh
