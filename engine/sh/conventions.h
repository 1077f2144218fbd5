// Phantom's spherical-harmonic conventions, pinned in one place (docs/sh-conventions.md says the same).
//
//  - Real SH, orthonormal over the unit sphere, WITHOUT the Condon-Shortley phase (as Ramamoorthi &
//    Hanrahan 2001 and Sloan's "Stupid SH tricks"): Y_1,-1 = c*y, Y_1,0 = c*z, Y_1,1 = c*x with
//    c = sqrt(3 / (4 pi)) > 0. Libraries with the phase (ARCore, Filament) differ in the sign of the
//    odd-m terms: (1,-1), (1,1), (2,-1), (2,1), ...
//  - Polar axis +z; azimuth phi = atan2(y, x), from +x towards +y; m < 0 uses sin(|m| phi), m > 0
//    uses cos(m phi).
//  - Coefficient order: index(l, m) = l * l + l + m, bands l = 0, 1, ..., m = -l..l within a band;
//    "order N" means N bands, N * N coefficients.
//  - Directions are in the probe's frame, which is OpenEXR's environment-map frame (ImfEnvmap.h):
//    +y up; latitude 0, longitude 0 is +z; latitude 0, longitude +pi/2 is +x.
//  - Lat-long pixels, per file (probe.h's LatLongPixels): OpenEXR's mapping, for files with an
//    envmap attribute: column x of W has longitude pi - 2 pi x / (W - 1), row y of H has latitude
//    pi/2 - pi y / (H - 1); the first and last rows sit on the poles and the first and last columns
//    on the same meridian, so those cells are half cells. Centred, for everything else: column x
//    at pi - 2 pi (x + 0.5) / W, row y at pi/2 - pi (y + 0.5) / H, every cell whole.
#pragma once

#include <cstddef>

namespace phantom::sh {

constexpr int kMaxBands = 16;

constexpr size_t coefficientCount(int bands) { return static_cast<size_t>(bands) * static_cast<size_t>(bands); }
constexpr size_t coefficientIndex(int l, int m) { return static_cast<size_t>(l * l + l + m); }

}  // namespace phantom::sh
