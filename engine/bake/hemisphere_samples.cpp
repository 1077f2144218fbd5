#include "engine/bake/hemisphere_samples.h"

#include "engine/bake/simd_clones.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phantom::bake {

uint64_t vertexSeed(uint64_t seed, size_t vertex, uint32_t pass) {
    Generator g{seed * 0x2545f4914f6cdd1dull + vertex * 0x9e3779b97f4a7c15ull + pass};
    g.next();
    return g.next();
}

namespace {

constexpr double kPi = std::numbers::pi;

struct Frame {
    glm::dvec3 t, b, n;  // tangent, bitangent, normal
};

// The direction of z = u1, phi = 2 pi u2 in the frame, and its cosine to the normal.
template <typename SinCos>
inline void direction(const Frame& f, double u1, double u2, SinCos&& sinCos, double& x, double& y, double& z, double& cosine) {
    const double r = std::sqrt(std::max(0.0, 1 - u1 * u1)), phi = 2 * kPi * u2;
    double sine, cos;
    sinCos(phi, sine, cos);
    const double rc = r * cos, rs = r * sine;
    x = f.t.x * rc + f.b.x * rs + f.n.x * u1;
    y = f.t.y * rc + f.b.y * rs + f.n.y * u1;
    z = f.t.z * rc + f.b.z * rs + f.n.z * u1;
    cosine = f.n.x * x + f.n.y * y + f.n.z * z;
}

// A stratified grid's rows: the sine and cosine of phi by the angle sum from the centre of the
// sample's column, with sin and cos of the offset (at most half a column, pi / side <= pi / 16)
// from their Taylor series, exact to 1e-17 there. Columns run along the inner loop, so the
// compiler vectorises it.
PHANTOM_SIMD_CLONES
void gridDirections(const Frame& frame, const double* __restrict u1, const double* __restrict u2, size_t rows, size_t side,
                    const double* __restrict columnPhi, const double* __restrict columnSin, const double* __restrict columnCos,
                    double* __restrict x, double* __restrict y, double* __restrict z, double* __restrict cosine) {
    constexpr double k6 = 1.0 / 6, k20 = 1.0 / 20, k42 = 1.0 / 42, k72 = 1.0 / 72, k110 = 1.0 / 110;
    constexpr double k12 = 1.0 / 12, k30 = 1.0 / 30, k56 = 1.0 / 56, k90 = 1.0 / 90, k132 = 1.0 / 132;
    for (size_t row = 0; row < rows; ++row) {
        for (size_t j = 0; j < side; ++j) {
            const size_t k = row * side + j;
            auto sinCos = [&](double phi, double& sine, double& cos) {
                const double d = phi - columnPhi[j], d2 = d * d;
                const double sd = d * (1 - d2 * k6 * (1 - d2 * k20 * (1 - d2 * k42 * (1 - d2 * k72 * (1 - d2 * k110)))));
                const double cd = 1 - d2 * 0.5 * (1 - d2 * k12 * (1 - d2 * k30 * (1 - d2 * k56 * (1 - d2 * k90 * (1 - d2 * k132)))));
                sine = columnSin[j] * cd + columnCos[j] * sd;
                cos = columnCos[j] * cd - columnSin[j] * sd;
            };
            direction(frame, u1[k], u2[k], sinCos, x[k], y[k], z[k], cosine[k]);
        }
    }
}

// Any samples: libm's sine and cosine.
void anyDirections(const Frame& frame, const double* u1, const double* u2, size_t count, double* x, double* y, double* z,
                   double* cosine) {
    auto sinCos = [](double phi, double& sine, double& cos) {
        sine = std::sin(phi);
        cos = std::cos(phi);
    };
    for (size_t k = 0; k < count; ++k) direction(frame, u1[k], u2[k], sinCos, x[k], y[k], z[k], cosine[k]);
}

}  // namespace

void HemisphereSamples::buildGrid(uint32_t side) {
    side_ = side;
    columnPhi_.resize(side);
    columnSin_.resize(side);
    columnCos_.resize(side);
    for (uint32_t j = 0; j < side; ++j) {
        columnPhi_[j] = 2 * kPi * ((j + 0.5) / side);
        columnSin_[j] = std::sin(columnPhi_[j]);
        columnCos_[j] = std::cos(columnPhi_[j]);
    }
    // Where each cell of the stratified grid (one sample each, row by row) goes in trace order.
    const uint32_t tilesAcross = (side + kTile - 1) / kTile;
    std::vector<uint32_t> cells(size_t{side} * side);
    for (uint32_t i = 0; i < side; ++i) {
        for (uint32_t j = 0; j < side; ++j) cells[size_t{i} * side + j] = i / kTile * tilesAcross + j / kTile;
    }
    gridSlots_.resize(cells.size());
    tileStart_.assign(size_t{tilesAcross} * tilesAcross + 1, 0);
    for (uint32_t tile : cells) ++tileStart_[tile + 1];
    for (size_t k = 0; k + 1 < tileStart_.size(); ++k) tileStart_[k + 1] += tileStart_[k];
    for (size_t c = 0; c < cells.size(); ++c) gridSlots_[c] = tileStart_[cells[c]]++;
}

void HemisphereSamples::generate(const glm::dvec3& normal, const BakeOptions& options, Generator& g) {
    const glm::dvec3 helper = std::abs(normal.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    glm::dvec3 t = glm::dvec3(helper.y * normal.z - helper.z * normal.y, helper.z * normal.x - helper.x * normal.z,
                              helper.x * normal.y - helper.y * normal.x);
    t /= std::sqrt(t.x * t.x + t.y * t.y + t.z * t.z);
    const glm::dvec3 b{normal.y * t.z - normal.z * t.y, normal.z * t.x - normal.x * t.z, normal.x * t.y - normal.y * t.x};
    const auto side = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(options.samples))));
    if (side != side_) buildGrid(side);
    const bool stratified = options.sampler == Sampler::Stratified;
    const size_t count = stratified ? size_t{side} * side : options.samples;
    u1_.resize(count);
    u2_.resize(count);
    // The variates first, in the generator's order. The phi variate is drawn before the z one: the
    // order earlier bakes (GCC, which evaluates call arguments right to left) used, so the
    // directions stay the same and no longer depend on the compiler.
    if (stratified) {
        for (uint32_t i = 0, k = 0; i < side; ++i) {
            for (uint32_t j = 0; j < side; ++j, ++k) {
                u2_[k] = (j + g.uniform()) / side;
                u1_[k] = (i + g.uniform()) / side;
            }
        }
    } else {
        const uint32_t tilesAcross = (side + kTile - 1) / kTile;
        auto cell = [&](double u) { return std::min(side - 1, static_cast<uint32_t>(u * side)); };
        slots_.resize(count);
        for (size_t k = 0; k < count; ++k) {
            u2_[k] = g.uniform();
            u1_[k] = g.uniform();
            slots_[k] = cell(u1_[k]) / kTile * tilesAcross + cell(u2_[k]) / kTile;  // the tile, for now
        }
        // A stable counting sort by tile turns each sample's tile into its slot.
        tileStart_.assign(size_t{tilesAcross} * tilesAcross + 1, 0);
        for (size_t k = 0; k < count; ++k) ++tileStart_[slots_[k] + 1];
        for (size_t k = 0; k + 1 < tileStart_.size(); ++k) tileStart_[k + 1] += tileStart_[k];
        for (size_t k = 0; k < count; ++k) slots_[k] = tileStart_[slots_[k]]++;
    }
    const std::vector<uint32_t>& slots = stratified ? gridSlots_ : slots_;
    const size_t padded = (count + padding_ - 1) / padding_ * padding_;
    directions_.resize(count);
    for (std::vector<float>* component : {&x_, &y_, &z_, &cosine_}) {
        component->resize(padded);
        std::fill(component->begin() + static_cast<std::ptrdiff_t>(count), component->end(), 0.0f);
    }
    sx_.resize(count);
    sy_.resize(count);
    sz_.resize(count);
    cosines_.resize(count);
    if (stratified && side >= 16) {
        gridDirections({t, b, normal}, u1_.data(), u2_.data(), side, side, columnPhi_.data(), columnSin_.data(),
                       columnCos_.data(), sx_.data(), sy_.data(), sz_.data(), cosines_.data());
    } else {
        anyDirections({t, b, normal}, u1_.data(), u2_.data(), count, sx_.data(), sy_.data(), sz_.data(), cosines_.data());
    }
    for (size_t k = 0; k < count; ++k) {
        const size_t slot = slots[k];
        const glm::vec3 d(static_cast<float>(sx_[k]), static_cast<float>(sy_[k]), static_cast<float>(sz_[k]));
        directions_[slot] = d;
        x_[slot] = d.x;
        y_[slot] = d.y;
        z_[slot] = d.z;
        cosine_[slot] = static_cast<float>(cosines_[k]);
    }
}

}  // namespace phantom::bake
