// CPU reference for unshadowed transfer: by Funk-Hecke's theorem the clamped cosine about n has
// the SH coefficients A_l Y_lm(n), with no sampling at all.
#pragma once

#include "engine/scene/mesh.h"

#include <span>

namespace phantom::reference {

// RMS over the mesh's vertices and the order's coefficients of `transfer` (vertex-major) against
// A_l Y_lm(normal).
double unshadowedTransferRmsError(const scene::Mesh& mesh, std::span<const float> transfer, int order);

}  // namespace phantom::reference
