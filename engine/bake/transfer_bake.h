// Per-vertex SH transfer (Sloan, Kautz & Snyder 2002), baked with Embree.
//
// Transfer maps lighting coefficients to irradiance: E(p) = T(p) . L. The shader multiplies by
// albedo / pi for exitant radiance. unshadowed: T_lm = int max(0, n.s) Y_lm(s) ds; shadowed: the
// same times the visibility V(p, s); interreflected: shadowed plus `bounces` diffuse bounces off the
// occluders, T^b(p) = T^0(p) + albedo / pi int (1 - V(p, s)) T^(b-1)(q(s)) max(0, n.s) ds with q(s)
// the first hit and T interpolated there.
//
// Each vertex draws its directions from its own generator, seeded by (seed, vertex index), so a
// bake is bit-identical whatever the thread count or shard split. A vertex's shadow rays are traced
// as one Embree stream, in tiles of the sample grid (so that rays traced together are coherent), and
// summed in that order in float blocks with double block sums (bake file version 2; version 1 summed
// a double basis per direction, the same transfer to within 1e-6, far below the sampling noise).
#pragma once

#include "engine/bake/ray_scene.h"
#include "engine/scene/mesh.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace phantom::bake {

enum class TransferKind : uint32_t { Unshadowed = 0, Shadowed = 1, Interreflected = 2 };
enum class Sampler : uint32_t { Stratified = 0, Random = 1 };

TransferKind parseTransferKind(const std::string& name);
const char* transferKindName(TransferKind kind);
Sampler parseSampler(const std::string& name);

struct BakeOptions {
    TransferKind transfer = TransferKind::Shadowed;
    int order = 3;
    uint32_t samples = 256;  // per vertex (stratified: rounded up to a square)
    Sampler sampler = Sampler::Stratified;
    uint64_t seed = 1;
    unsigned threads = 0;    // 0: all cores
    uint32_t bounces = 1;    // interreflected only
    float albedo = 0.7f;     // interreflected only
};

struct BakeProgress {
    std::atomic<uint64_t> verticesDone{0};
    std::atomic<uint64_t> rays{0};
};

// Transfer of vertices [first, first + count) of `receiver`, with `occluders` casting shadows (and
// bouncing light). Returns count * coefficientCount(order) floats, vertex-major.
std::vector<float> bakeTransfer(const scene::Mesh& receiver, const std::vector<const scene::Mesh*>& occluders,
                                const BakeOptions& options, size_t first, size_t count, BakeProgress* progress = nullptr);

// The shadow rays the bake traces for vertex `v` of `receiver`, in the order it traces them (tiles of
// the sample grid, so that each packet is coherent): for benches and tests that trace the same rays
// another way. No directions where the vertex has no normal. Pass b > 0: the rays of bounce b.
struct VertexRays {
    glm::vec3 origin{0.0f};
    std::vector<glm::vec3> directions;
};
VertexRays shadowRays(const scene::Mesh& receiver, size_t v, float sceneScale, const BakeOptions& options, uint32_t pass = 0);

// The ray origin offset that keeps surfaces from shadowing themselves: proportional to the scene
// scale (so 1 cm and 1 km scenes behave alike) and never below float resolution at the point.
float rayOffset(const glm::vec3& position, float sceneScale);

}  // namespace phantom::bake
