// An HDR light probe in memory, its pixel-to-direction mappings with exact solid angles, and its
// projection onto SH (accumulated in double).
#pragma once

#include "engine/sh/conventions.h"

#include <glm/vec3.hpp>

#include <functional>
#include <string>
#include <vector>

namespace phantom::sh {

enum class ProbeLayout {
    LatLong,      // latitude-longitude, its pixels placed by LatLongPixels (conventions.h)
    AngularMap,   // Debevec's angular map (probe.cpp): the centre looks along -z, the rim along +z
    CubeStrip,    // OpenEXR's cube map: faces +X, -X, +Y, -Y, +Z, -Z stacked top to bottom
    CubeCross,    // the horizontal cross, 4 x 3 faces (probe.cpp): +X +Z -X -Z across, +Y above and
                  // -Y below +Z, seen from inside like the lat-long map
};

// Where a lat-long map's pixels sit (docs/sh-conventions.md): the same frame, half a pixel apart.
enum class LatLongPixels {
    OpenExr,  // ImfEnvmap's LatLongMap: pixel centres on the poles and on the seam, so the first and
              // last rows and columns are half cells (OpenEXR files with an envmap attribute)
    Centred,  // the equirect texture: pixel (i, j) covers [i, i + 1] x [j, j + 1] / size (Radiance
              // .hdr, PFM and plain EXR probes, and any renderer that samples the map as a texture)
};
const char* latLongPixelsName(LatLongPixels pixels);  // "openexr", "centred"
const char* probeLayoutName(ProbeLayout layout);      // "latlong", "angular", "cube-strip", "cube-cross"

struct Probe {
    std::string source;  // file name, for messages
    ProbeLayout layout = ProbeLayout::LatLong;
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> rgb;  // linear radiance, rows top to bottom
    glm::vec3 pixel(uint32_t x, uint32_t y) const {
        const size_t i = 3 * (static_cast<size_t>(y) * width + x);
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
    LatLongPixels latLongPixels = LatLongPixels::OpenExr;  // lat-long layout only
};

// Calls `visit(x, y, direction, solidAngle)` for every pixel that sees the sphere; the solid angles
// sum to 4 pi (exactly, up to rounding, for lat-long and cube maps).
void forEachTexel(const Probe& probe,
                  const std::function<void(uint32_t, uint32_t, const glm::dvec3&, double)>& visit);

// The direction a lat-long pixel centre looks in (conventions.h).
glm::dvec3 latLongDirection(double x, double y, uint32_t width, uint32_t height,
                            LatLongPixels pixels = LatLongPixels::OpenExr);

struct ShRgb {
    int bands = 0;
    std::vector<glm::dvec3> coefficients;  // coefficientCount(bands), index(l, m)
};

// Lat-long probes take the separable path (latlong_projection.h), every other layout projectTexels.
ShRgb project(const Probe& probe, int bands);

// The plain projection: every texel's basis evaluated in double (the reference for the fast path).
ShRgb projectTexels(const Probe& probe, int bands);

// Reconstructed radiance in a direction.
glm::dvec3 evaluate(const ShRgb& sh, const glm::dvec3& direction);

}  // namespace phantom::sh
