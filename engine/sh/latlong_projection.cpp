#include "engine/sh/latlong_projection.h"

#include "engine/sh/basis.h"
#include "engine/sh/rotation.h"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace phantom::sh {
namespace {

constexpr double kPi = std::numbers::pi;

// Eight float lanes (two SSE registers without -mavx, one with): the compiler's vector extension,
// so the lanes add independently and no fast-math reassociation is needed.
typedef float Lanes __attribute__((vector_size(32)));
constexpr size_t kLanes = 8;
// Columns summed in float before the block's sum goes to double: 64 lanes-wide steps (512 columns)
// keep each lane's float sum to 64 terms.
constexpr size_t kBlockSteps = 64;

// Per column, cos/sin(m lon) times the column's share of a full column width (1, or 1/2 for
// OpenEXR's seam columns); term 0 is the share alone, term 2m - 1 the cosine, term 2m the sine.
// The multiples come from the angle-addition recurrence in double, two trig calls per column.
std::vector<std::vector<Lanes>> columnTables(const Probe& probe, int bands, size_t steps) {
    const int terms = 2 * bands - 1;
    std::vector<std::vector<Lanes>> tables(terms, std::vector<Lanes>(steps, Lanes{}));
    const bool centred = probe.latLongPixels == LatLongPixels::Centred;
    for (uint32_t x = 0; x < probe.width; ++x) {
        const double longitude = centred ? kPi - 2.0 * kPi * (x + 0.5) / probe.width : kPi - 2.0 * kPi * x / (probe.width - 1);
        const double share = !centred && (x == 0 || x == probe.width - 1) ? 0.5 : 1.0;
        const double c1 = std::cos(longitude), s1 = std::sin(longitude);
        double c = 1.0, s = 0.0;
        tables[0][x / kLanes][x % kLanes] = static_cast<float>(share);
        for (int m = 1; m < bands; ++m) {
            const double next = c * c1 - s * s1;
            s = s * c1 + c * s1;
            c = next;
            tables[2 * m - 1][x / kLanes][x % kLanes] = static_cast<float>(share * c);
            tables[2 * m][x / kLanes][x % kLanes] = static_cast<float>(share * s);
        }
    }
    return tables;
}

// The cyclic turn d' = (d.z, d.x, d.y) as a rotation R = P^T, R d' = d: coefficients of f(d) from
// those of g(d') = f(R d') are rotate(g, R) (rotation.h: f(R'^T d) with R'^T = P).
glm::dmat3 probeFromPolarFrame() {
    return glm::dmat3(glm::dvec3(0.0, 0.0, 1.0), glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0));
}

}  // namespace

ShRgb projectLatLong(const Probe& probe, int bands) {
    if (probe.layout != ProbeLayout::LatLong) throw std::invalid_argument("probe '" + probe.source + "' is not lat-long");
    if (probe.width < 2 || probe.height < 2) throw std::invalid_argument("probe '" + probe.source + "' is too small");
    if (bands < 1 || bands > kMaxBands) throw std::invalid_argument("SH bands must be 1.." + std::to_string(kMaxBands));
    const uint32_t w = probe.width, h = probe.height;
    const bool centred = probe.latLongPixels == LatLongPixels::Centred;
    const size_t steps = (w + kLanes - 1) / kLanes;
    const int terms = 2 * bands - 1;
    const std::vector<std::vector<Lanes>> tables = columnTables(probe, bands, steps);
    const double columnWidth = 2.0 * kPi / (centred ? w : w - 1);
    const double rowHeight = kPi / (centred ? h : h - 1);

    std::vector<Lanes> red(steps, Lanes{}), green(steps, Lanes{}), blue(steps, Lanes{});
    std::vector<glm::dvec3> rowSums(terms);
    std::array<double, coefficientCount(kMaxBands)> legendre{};
    ShRgb polar;
    polar.bands = bands;
    polar.coefficients.assign(coefficientCount(bands), glm::dvec3(0.0));
    for (uint32_t y = 0; y < h; ++y) {
        const float* row = &probe.rgb[3 * size_t{y} * w];
        for (uint32_t x = 0; x < w; ++x) {
            red[x / kLanes][x % kLanes] = row[3 * x];
            green[x / kLanes][x % kLanes] = row[3 * x + 1];
            blue[x / kLanes][x % kLanes] = row[3 * x + 2];
        }
        for (int k = 0; k < terms; ++k) {
            const std::vector<Lanes>& table = tables[k];
            glm::dvec3 sum(0.0);
            for (size_t begin = 0; begin < steps; begin += kBlockSteps) {
                const size_t end = std::min(steps, begin + kBlockSteps);
                Lanes r{}, g{}, b{};
                for (size_t i = begin; i < end; ++i) {
                    r += red[i] * table[i];
                    g += green[i] * table[i];
                    b += blue[i] * table[i];
                }
                for (size_t lane = 0; lane < kLanes; ++lane) sum += glm::dvec3(r[lane], g[lane], b[lane]);
            }
            rowSums[k] = sum;
        }
        const double latitude = kPi / 2 - rowHeight * (centred ? y + 0.5 : y);
        const double top = std::min(kPi / 2, latitude + rowHeight / 2);
        const double bottom = std::max(-kPi / 2, latitude - rowHeight / 2);
        const double weight = (std::sin(top) - std::sin(bottom)) * columnWidth;
        // Polar angle from +z' is the colatitude: the basis at azimuth 0 is the Legendre part alone.
        evaluateBasis(bands, glm::dvec3(std::cos(latitude), 0.0, std::sin(latitude)), legendre);
        for (int l = 0; l < bands; ++l) {
            polar.coefficients[coefficientIndex(l, 0)] += weight * legendre[coefficientIndex(l, 0)] * rowSums[0];
            for (int m = 1; m <= l; ++m) {
                const double k = weight * legendre[coefficientIndex(l, m)];
                polar.coefficients[coefficientIndex(l, m)] += k * rowSums[2 * m - 1];
                polar.coefficients[coefficientIndex(l, -m)] += k * rowSums[2 * m];
            }
        }
    }
    return rotate(polar, probeFromPolarFrame());
}

}  // namespace phantom::sh
