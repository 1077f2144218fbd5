#include "engine/sh/probe.h"

#include "engine/sh/basis.h"
#include "engine/sh/latlong_projection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phantom::sh {
namespace {

constexpr double kPi = std::numbers::pi;

// OpenEXR's pixels: centres on the poles and the seam, so the edge rows and columns are half cells.
// Centred pixels: row y spans latitudes pi/2 - pi [y, y + 1] / H, column x a full 2 pi / W.
void forEachLatLong(const Probe& probe, const std::function<void(uint32_t, uint32_t, const glm::dvec3&, double)>& visit) {
    const uint32_t w = probe.width, h = probe.height;
    const bool centred = probe.latLongPixels == LatLongPixels::Centred;
    const double columnWidth = 2.0 * kPi / (centred ? w : w - 1);
    const double rowHeight = kPi / (centred ? h : h - 1);
    for (uint32_t y = 0; y < h; ++y) {
        const double latitude = kPi / 2 - rowHeight * (centred ? y + 0.5 : y);
        const double top = std::min(kPi / 2, latitude + rowHeight / 2);
        const double bottom = std::max(-kPi / 2, latitude - rowHeight / 2);
        const double band = std::sin(top) - std::sin(bottom);
        for (uint32_t x = 0; x < w; ++x) {
            const double width = !centred && (x == 0 || x == w - 1) ? columnWidth / 2 : columnWidth;
            visit(x, y, latLongDirection(x, y, w, h, probe.latLongPixels), width * band);
        }
    }
}

// Debevec's angular map: u = 2 (x + 0.5) / W - 1 to the right, v = 1 - 2 (y + 0.5) / H up; a
// point at radius r looks at angle pi r away from the centre direction; the centre looks along -z
// and the rim along +z, u towards +x and v towards +y. Solid angle: d omega = pi sin(pi r) / r du dv,
// integrated over each pixel with 8 x 8 sub-samples (the rim cuts pixels).
glm::dvec3 angularDirection(double u, double v) {
    const double r = std::sqrt(u * u + v * v);
    if (r < 1e-12) return {0.0, 0.0, -1.0};
    const double theta = kPi * r;
    const double s = std::sin(theta) / r;
    return {u * s, v * s, -std::cos(theta)};
}

void forEachAngular(const Probe& probe, const std::function<void(uint32_t, uint32_t, const glm::dvec3&, double)>& visit) {
    const uint32_t w = probe.width, h = probe.height;
    const int sub = 8;
    const double du = 2.0 / w, dv = 2.0 / h;
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            double weight = 0.0;
            for (int j = 0; j < sub; ++j) {
                for (int i = 0; i < sub; ++i) {
                    const double u = -1.0 + du * (x + (i + 0.5) / sub);
                    const double v = 1.0 - dv * (y + (j + 0.5) / sub);
                    const double r = std::sqrt(u * u + v * v);
                    if (r >= 1.0) continue;
                    weight += (r < 1e-12 ? kPi * kPi : kPi * std::sin(kPi * r) / r) * (du / sub) * (dv / sub);
                }
            }
            if (weight <= 0.0) continue;
            const double u = -1.0 + du * (x + 0.5), v = 1.0 - dv * (y + 0.5);
            visit(x, y, angularDirection(u, v), weight);
        }
    }
}

// Solid angle of the rectangle [a, b] x [c, d] on a cube face at distance 1.
double rectangleSolidAngle(double a, double b, double c, double d) {
    auto corner = [](double u, double v) { return std::atan2(u * v, std::sqrt(u * u + v * v + 1.0)); };
    return corner(b, d) - corner(a, d) - corner(b, c) + corner(a, c);
}

// OpenEXR's cube faces (ImfEnvmap.h): face f occupies rows [f s, (f + 1) s) of the strip; pixel
// (i, j) of a face has face coordinates p = 2 i / (s - 1) - 1 (right), q = 2 j / (s - 1) - 1 (down),
// so pixel centres sit on the cube's edges, which are shared by neighbouring faces as half cells.
glm::dvec3 cubeDirection(int face, double p, double q) {
    switch (face) {
        case 0: return {1.0, -q, p};     // +X
        case 1: return {-1.0, -q, -p};   // -X
        case 2: return {p, 1.0, -q};     // +Y
        case 3: return {p, -1.0, q};     // -Y
        case 4: return {-p, -q, 1.0};    // +Z
        default: return {p, -q, -1.0};   // -Z
    }
}

void forEachCube(const Probe& probe, const std::function<void(uint32_t, uint32_t, const glm::dvec3&, double)>& visit) {
    const uint32_t s = probe.width;
    const double step = 2.0 / (s - 1);
    for (int face = 0; face < 6; ++face) {
        for (uint32_t j = 0; j < s; ++j) {
            const double py = -1.0 + step * j;
            for (uint32_t i = 0; i < s; ++i) {
                const double px = -1.0 + step * i;
                const double weight = rectangleSolidAngle(std::max(-1.0, px - step / 2), std::min(1.0, px + step / 2),
                                                          std::max(-1.0, py - step / 2), std::min(1.0, py + step / 2));
                const glm::dvec3 d = cubeDirection(face, px, py);
                visit(i, static_cast<uint32_t>(face) * s + j, d / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z),
                      weight);
            }
        }
    }
}

// The horizontal cross: a 4 x 3 grid of faces; each face has its centre direction, the direction
// its image-right points to and the direction its image-up points to. Across the middle row the
// faces follow the lat-long map's left-to-right order, so every seam that touches in the image
// touches on the cube.
struct CrossFace {
    int column, row;
    glm::dvec3 centre, right, up;
};
constexpr CrossFace kCrossFaces[6] = {
    {0, 1, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}},    // +X
    {1, 1, {0, 0, 1}, {-1, 0, 0}, {0, 1, 0}},   // +Z
    {2, 1, {-1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  // -X
    {3, 1, {0, 0, -1}, {1, 0, 0}, {0, 1, 0}},   // -Z
    {1, 0, {0, 1, 0}, {-1, 0, 0}, {0, 0, -1}},  // +Y
    {1, 2, {0, -1, 0}, {-1, 0, 0}, {0, 0, 1}},  // -Y
};

void forEachCross(const Probe& probe, const std::function<void(uint32_t, uint32_t, const glm::dvec3&, double)>& visit) {
    const uint32_t s = probe.width / 4;
    const double step = 2.0 / s;
    for (const CrossFace& face : kCrossFaces) {
        for (uint32_t j = 0; j < s; ++j) {
            const double q = 1.0 - step * (j + 0.5);
            for (uint32_t i = 0; i < s; ++i) {
                const double p = -1.0 + step * (i + 0.5);
                const glm::dvec3 d = face.centre + face.right * p + face.up * q;
                visit(static_cast<uint32_t>(face.column) * s + i, static_cast<uint32_t>(face.row) * s + j,
                      d / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z),
                      rectangleSolidAngle(p - step / 2, p + step / 2, q - step / 2, q + step / 2));
            }
        }
    }
}

}  // namespace

const char* latLongPixelsName(LatLongPixels pixels) { return pixels == LatLongPixels::Centred ? "centred" : "openexr"; }

const char* probeLayoutName(ProbeLayout layout) {
    switch (layout) {
        case ProbeLayout::LatLong: return "latlong";
        case ProbeLayout::AngularMap: return "angular";
        case ProbeLayout::CubeStrip: return "cube-strip";
        case ProbeLayout::CubeCross: return "cube-cross";
    }
    return "?";
}

glm::dvec3 latLongDirection(double x, double y, uint32_t width, uint32_t height, LatLongPixels pixels) {
    const bool centred = pixels == LatLongPixels::Centred;
    const double longitude = centred ? kPi - 2.0 * kPi * (x + 0.5) / width : kPi - 2.0 * kPi * x / (width - 1);
    const double latitude = centred ? kPi / 2 - kPi * (y + 0.5) / height : kPi / 2 - kPi * y / (height - 1);
    return {std::sin(longitude) * std::cos(latitude), std::sin(latitude), std::cos(longitude) * std::cos(latitude)};
}

void forEachTexel(const Probe& probe,
                  const std::function<void(uint32_t, uint32_t, const glm::dvec3&, double)>& visit) {
    if (probe.width < 2 || probe.height < 2) throw std::invalid_argument("probe '" + probe.source + "' is too small");
    switch (probe.layout) {
        case ProbeLayout::LatLong: forEachLatLong(probe, visit); break;
        case ProbeLayout::AngularMap: forEachAngular(probe, visit); break;
        case ProbeLayout::CubeStrip: forEachCube(probe, visit); break;
        case ProbeLayout::CubeCross:
            if (probe.width % 4 != 0 || probe.width / 4 * 3 != probe.height) {
                throw std::invalid_argument("probe '" + probe.source + "' is not a 4:3 cross of square faces");
            }
            forEachCross(probe, visit);
            break;
    }
}

ShRgb project(const Probe& probe, int bands) {
    return probe.layout == ProbeLayout::LatLong ? projectLatLong(probe, bands) : projectTexels(probe, bands);
}

ShRgb projectTexels(const Probe& probe, int bands) {
    ShRgb sh;
    sh.bands = bands;
    sh.coefficients.assign(coefficientCount(bands), glm::dvec3(0.0));
    std::array<double, coefficientCount(kMaxBands)> basis{};
    forEachTexel(probe, [&](uint32_t x, uint32_t y, const glm::dvec3& direction, double weight) {
        evaluateBasis(bands, direction, basis);
        const glm::dvec3 radiance = glm::dvec3(probe.pixel(x, y)) * weight;
        for (size_t i = 0; i < sh.coefficients.size(); ++i) sh.coefficients[i] += radiance * basis[i];
    });
    return sh;
}

glm::dvec3 evaluate(const ShRgb& sh, const glm::dvec3& direction) {
    std::array<double, coefficientCount(kMaxBands)> basis{};
    evaluateBasis(sh.bands, direction, basis);
    glm::dvec3 sum(0.0);
    for (size_t i = 0; i < sh.coefficients.size(); ++i) sum += sh.coefficients[i] * basis[i];
    return sum;
}

}  // namespace phantom::sh
