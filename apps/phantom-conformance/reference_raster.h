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
CoverageReference referenceCoverage(const std::array<Vec2, 3>& ndc, uint32_t width, uint32_t height);

}  // namespace phantom::conformance
