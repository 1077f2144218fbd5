#include "apps/phantom-conformance/reference_raster.h"

#include <cmath>

namespace phantom::conformance {

double rasterSnapPixels(uint32_t subPixelPrecisionBits) { return 1.0 / static_cast<double>(1u << subPixelPrecisionBits); }

CoverageReference referenceCoverage(const std::array<Vec2, 3>& ndc, uint32_t width, uint32_t height,
                                    double uncertainPixels) {
    std::array<Vec2, 3> p;
    for (int i = 0; i < 3; ++i) p[i] = {(ndc[i].x + 1.0) * 0.5 * width, (ndc[i].y + 1.0) * 0.5 * height};
    CoverageReference ref;
    ref.covered.assign(size_t{width} * height, 0);
    ref.uncertain.assign(size_t{width} * height, 0);
    const double doubleArea = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
    ref.areaPixels = std::abs(doubleArea) * 0.5;
    for (int i = 0; i < 3; ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % 3];
        ref.perimeterPixels += std::hypot(b.x - a.x, b.y - a.y);
    }
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const Vec2 c{x + 0.5, y + 0.5};
            bool inside = true, near = false;
            for (int i = 0; i < 3; ++i) {
                const Vec2 a = p[i], b = p[(i + 1) % 3];
                const double edge = ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) * (doubleArea > 0 ? 1 : -1);
                const double distance = edge / std::hypot(b.x - a.x, b.y - a.y);
                if (distance < 0) inside = false;
                if (std::abs(distance) < uncertainPixels) near = true;
            }
            ref.covered[size_t{y} * width + x] = inside ? 1 : 0;
            ref.uncertain[size_t{y} * width + x] = near ? 1 : 0;
        }
    }
    return ref;
}

}  // namespace phantom::conformance
