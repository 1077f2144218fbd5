// CPU reference for environment lighting: irradiance by direct summation over a probe's texels,
// E(n) = sum L(w) max(0, n . w) dw, with no SH involved. The accuracy half of the SH figures.
#pragma once

#include "engine/sh/probe.h"

#include <vector>

namespace phantom::reference {

// Green-channel irradiance for each normal.
std::vector<double> bruteForceIrradiance(const sh::Probe& probe, const std::vector<glm::dvec3>& normals);

// `count` normals spread evenly over the sphere (a spherical Fibonacci set).
std::vector<glm::dvec3> spreadNormals(int count);

}  // namespace phantom::reference
