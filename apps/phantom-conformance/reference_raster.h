// CPU reference for rasterisation: which pixel centres a triangle covers (Vulkan's rule: a sample
// is covered when it is inside all three edges), from the analytic edge functions in double.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace phantom::conformance {

struct Vec2 {
    double x, y;
};

struct CoverageReference {
    std::vector<uint8_t> covered;    // 1 where the centre is inside
    std::vector<uint8_t> uncertain;  // 1 where the centre lies within the rasteriser's snapping of an edge
    double areaPixels = 0.0;         // the triangle's exact area
    double perimeterPixels = 0.0;
};

// `ndc` in Vulkan normalised device coordinates; the viewport covers the whole width x height.
// Centres closer to an edge than `uncertainPixels` count as uncertain (see rasterSnapPixels).
CoverageReference referenceCoverage(const std::array<Vec2, 3>& ndc, uint32_t width, uint32_t height,
                                    double uncertainPixels);

// How far the rasteriser's snapping of vertices to its sub-pixel grid (subPixelPrecisionBits, at
// least 4 in Vulkan: lavapipe has 8, SwiftShader 4) can move an edge: half a grid step for each of
// its two vertices.
double rasterSnapPixels(uint32_t subPixelPrecisionBits);

}  // namespace phantom::conformance
