// The directions a vertex's samples take: stratified (or random) on the hemisphere about its normal,
// uniform in solid angle, drawn from a generator seeded by (seed, vertex, pass) so that a bake is the
// same whatever the thread count or shard split.
#pragma once

#include "engine/bake/transfer_bake.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phantom::bake {

// SplitMix64: small, fast, and good enough to jitter strata.
struct Generator {
    uint64_t state;
    uint64_t next() {
        uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

uint64_t vertexSeed(uint64_t seed, size_t vertex, uint32_t pass);

// Samples are traced in tiles of kTile x kTile cells of the (cos theta, phi) sample grid: rays of
// one tile lie in a narrow cone (about 45 degrees at 1024 samples), so they traverse mostly the
// same nodes.
constexpr uint32_t kTile = 4;

// One vertex's directions, in trace order (grouped by tile, in sample order within a tile), refilled
// per vertex so that the buffers are allocated once per thread. Each direction is computed in double
// and rounded to the float ray that is traced. On stratified grids of 256 samples or more the sine
// and cosine of phi come from a table of the column centres and short series in the offset, not
// from a libm call per sample: the same directions as libm's to a few units in the last place of a
// double.
class HemisphereSamples {
public:
    void generate(const glm::dvec3& normal, const BakeOptions& options, Generator& g);

    size_t size() const { return directions_.size(); }
    const std::vector<glm::vec3>& directions() const { return directions_; }
    // The same directions as separate components, and the cosine to the normal, each padded with
    // zeros to a multiple of `padding` (set before generate) for block-wise sums.
    const float* x() const { return x_.data(); }
    const float* y() const { return y_.data(); }
    const float* z() const { return z_.data(); }
    const float* cosine() const { return cosine_.data(); }
    size_t paddedSize() const { return x_.size(); }
    void setPadding(size_t padding) { padding_ = padding; }

private:
    void buildGrid(uint32_t side);

    std::vector<glm::vec3> directions_;
    std::vector<float> x_, y_, z_, cosine_;
    std::vector<double> u1_, u2_, sx_, sy_, sz_, cosines_;
    std::vector<uint32_t> slots_, gridSlots_, tileStart_;
    size_t padding_ = 1;
    uint32_t side_ = 0;
    std::vector<double> columnPhi_, columnSin_, columnCos_;
};

}  // namespace phantom::bake
