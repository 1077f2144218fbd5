#include "engine/sh/latlong_projection.h"

#include "engine/sh/basis.h"
#include "engine/sh/rotation.h"

#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace phantom::sh {
namespace {

constexpr double kPi = std::numbers::pi;

// Four float lanes (one SSE register, the x86-64 baseline): the compiler's vector extension, so the
// lanes add independently and no fast-math reassociation is needed. Two accumulators per channel
// hide the add latency.
typedef float Lanes __attribute__((vector_size(16)));
constexpr size_t kLanes = 4;
// Columns summed in float before the block's sum goes to double: 64 steps of two lanes-wide
// accumulators (512 columns) keep each lane's float sum to 64 terms.
constexpr size_t kBlockSteps = 128;

// Columns x and W - 1 - x lie at longitudes lon and -lon in both conventions, so a cosine term
// sees the pair's sum and a sine term its difference: the rows are folded in half first.
//
// Per folded column, cos/sin(m lon) times the column's share of a full column width (1, or 1/2 for
// OpenEXR's seam columns); term 0 is the share alone, term 2m - 1 the cosine, term 2m the sine;
// zero past the last column. The multiples come from the angle-addition recurrence in double, two
// trig calls per column.
std::vector<std::vector<float>> columnTables(const Probe& probe, int bands, uint32_t half, size_t padded) {
    const int terms = 2 * bands - 1;
    std::vector<std::vector<float>> tables(terms, std::vector<float>(padded, 0.0f));
    const bool centred = probe.latLongPixels == LatLongPixels::Centred;
    for (uint32_t x = 0; x < half; ++x) {
        const double longitude = centred ? kPi - 2.0 * kPi * (x + 0.5) / probe.width : kPi - 2.0 * kPi * x / (probe.width - 1);
        const double share = !centred && x == 0 ? 0.5 : 1.0;
        const double c1 = std::cos(longitude), s1 = std::sin(longitude);
        double c = 1.0, s = 0.0;
        tables[0][x] = static_cast<float>(share);
        for (int m = 1; m < bands; ++m) {
            const double next = c * c1 - s * s1;
            s = s * c1 + c * s1;
            c = next;
            tables[2 * m - 1][x] = static_cast<float>(share * c);
            tables[2 * m][x] = static_cast<float>(share * s);
        }
    }
    return tables;
}

Lanes load(const float* at) {
    Lanes v;
    std::memcpy(&v, at, sizeof(v));
    return v;
}

// The folded row: red, green, blue of the pairs' sums, then of their differences, `stride` apart.
// The stride is not a multiple of 4 KiB, so the six streams written together do not alias.
struct FoldedRow {
    size_t stride = 0;
    std::vector<float> values;
    float* channel(int c) { return values.data() + c * stride; }
};

// sum_x table[x] channel[x] for three channels `stride` apart, float lanes per block of columns,
// each block's lanes added in double; `steps` is a multiple of 2.
glm::dvec3 weightedSum(const float* table, const float* channel, size_t stride, size_t steps) {
    const float *red = channel, *green = channel + stride, *blue = channel + 2 * stride;
    glm::dvec3 sum(0.0);
    for (size_t begin = 0; begin < steps; begin += kBlockSteps) {
        const size_t end = std::min(steps, begin + kBlockSteps);
        Lanes r0{}, g0{}, b0{}, r1{}, g1{}, b1{};
        for (size_t i = begin * kLanes; i < end * kLanes; i += 2 * kLanes) {
            const Lanes t0 = load(table + i), t1 = load(table + i + kLanes);
            r0 += load(red + i) * t0;
            g0 += load(green + i) * t0;
            b0 += load(blue + i) * t0;
            r1 += load(red + i + kLanes) * t1;
            g1 += load(green + i + kLanes) * t1;
            b1 += load(blue + i + kLanes) * t1;
        }
        const Lanes r = r0 + r1, g = g0 + g1, b = b0 + b1;
        for (size_t lane = 0; lane < kLanes; ++lane) sum += glm::dvec3(r[lane], g[lane], b[lane]);
    }
    return sum;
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
    const uint32_t half = (w + 1) / 2;  // with an odd width the middle column (longitude 0) pairs with itself
    const size_t steps = (half + 2 * kLanes - 1) / (2 * kLanes) * 2, padded = steps * kLanes;
    const int terms = 2 * bands - 1;
    const std::vector<std::vector<float>> tables = columnTables(probe, bands, half, padded);
    const double columnWidth = 2.0 * kPi / (centred ? w : w - 1);
    const double rowHeight = kPi / (centred ? h : h - 1);

    FoldedRow folded;
    folded.stride = padded + 16;
    folded.values.assign(6 * folded.stride, 0.0f);
    std::vector<glm::dvec3> rowSums(terms);
    std::array<double, coefficientCount(kMaxBands)> legendre{};
    ShRgb polar;
    polar.bands = bands;
    polar.coefficients.assign(coefficientCount(bands), glm::dvec3(0.0));
    for (uint32_t y = 0; y < h; ++y) {
        const float* row = &probe.rgb[3 * size_t{y} * w];
        float* out[6];
        for (int c = 0; c < 6; ++c) out[c] = folded.channel(c);
        for (uint32_t x = 0; x < w / 2; ++x) {
            const float* a = row + 3 * x;
            const float* b = row + 3 * (w - 1 - x);
            out[0][x] = a[0] + b[0];
            out[1][x] = a[1] + b[1];
            out[2][x] = a[2] + b[2];
            out[3][x] = a[0] - b[0];
            out[4][x] = a[1] - b[1];
            out[5][x] = a[2] - b[2];
        }
        if (w % 2 == 1) {
            for (int c = 0; c < 3; ++c) {
                out[c][w / 2] = row[3 * (w / 2) + c];
                out[3 + c][w / 2] = 0.0f;
            }
        }
        for (int k = 0; k < terms; ++k) {
            const bool sine = k > 0 && k % 2 == 0;
            rowSums[k] = weightedSum(tables[k].data(), folded.channel(sine ? 3 : 0), folded.stride, steps);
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
