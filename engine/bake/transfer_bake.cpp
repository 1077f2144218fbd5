#include "engine/bake/transfer_bake.h"

#include "engine/bake/parallel_for.h"
#include "engine/sh/basis.h"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phantom::bake {
namespace {

constexpr double kPi = std::numbers::pi;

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

uint64_t vertexSeed(uint64_t seed, size_t vertex, uint32_t pass) {
    Generator g{seed * 0x2545f4914f6cdd1dull + vertex * 0x9e3779b97f4a7c15ull + pass};
    g.next();
    return g.next();
}

// Samples are traced in tiles of kTile x kTile cells of the (cos theta, phi) sample grid: rays of
// one tile lie in a narrow cone (about 45 degrees at 1024 samples), so a packet of them traverses
// mostly the same nodes.
constexpr uint32_t kTile = 4;

// Directions on the hemisphere around `normal`, uniform in solid angle, each standing for 2 pi / N,
// with the tile of the grid each falls in.
struct HemisphereSamples {
    std::vector<glm::dvec3> directions;
    std::vector<uint32_t> tiles;
    uint32_t tileCount = 0;
};

HemisphereSamples hemisphereDirections(const glm::dvec3& normal, const BakeOptions& options, Generator& g) {
    const glm::dvec3 helper = std::abs(normal.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    glm::dvec3 t = glm::dvec3(helper.y * normal.z - helper.z * normal.y, helper.z * normal.x - helper.x * normal.z,
                              helper.x * normal.y - helper.y * normal.x);
    t /= std::sqrt(t.x * t.x + t.y * t.y + t.z * t.z);
    const glm::dvec3 b{normal.y * t.z - normal.z * t.y, normal.z * t.x - normal.x * t.z, normal.x * t.y - normal.y * t.x};
    const auto side = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(options.samples))));
    const uint32_t tilesAcross = (side + kTile - 1) / kTile;
    HemisphereSamples samples;
    samples.tileCount = tilesAcross * tilesAcross;
    const size_t count = options.sampler == Sampler::Stratified ? size_t{side} * side : options.samples;
    samples.directions.reserve(count);
    samples.tiles.reserve(count);
    auto add = [&](double u1, double u2, uint32_t cellZ, uint32_t cellPhi) {
        const double z = u1, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * kPi * u2;
        samples.directions.push_back(t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + normal * z);
        samples.tiles.push_back(cellZ / kTile * tilesAcross + cellPhi / kTile);
    };
    // The phi variate is drawn before the z one: the order earlier bakes (GCC, which evaluates call
    // arguments right to left) used, so files stay the same and no longer depend on the compiler.
    if (options.sampler == Sampler::Stratified) {
        for (uint32_t i = 0; i < side; ++i) {
            for (uint32_t j = 0; j < side; ++j) {
                const double u2 = (j + g.uniform()) / side;
                add((i + g.uniform()) / side, u2, i, j);
            }
        }
    } else {
        auto cell = [&](double u) { return std::min(side - 1, static_cast<uint32_t>(u * side)); };
        for (uint32_t i = 0; i < options.samples; ++i) {
            const double u2 = g.uniform(), u1 = g.uniform();
            add(u1, u2, cell(u1), cell(u2));
        }
    }
    return samples;
}

// The sample indices grouped by tile (a stable counting sort): the order in which rays are traced.
std::vector<uint32_t> traceOrder(const HemisphereSamples& samples) {
    std::vector<uint32_t> start(samples.tileCount + 1, 0);
    for (uint32_t tile : samples.tiles) ++start[tile + 1];
    for (uint32_t k = 0; k < samples.tileCount; ++k) start[k + 1] += start[k];
    std::vector<uint32_t> order(samples.tiles.size());
    for (uint32_t i = 0; i < samples.tiles.size(); ++i) order[start[samples.tiles[i]]++] = i;
    return order;
}

}  // namespace

TransferKind parseTransferKind(const std::string& name) {
    if (name == "unshadowed") return TransferKind::Unshadowed;
    if (name == "shadowed") return TransferKind::Shadowed;
    if (name == "interreflected") return TransferKind::Interreflected;
    throw std::invalid_argument("unknown transfer '" + name + "' (unshadowed, shadowed, interreflected)");
}

const char* transferKindName(TransferKind kind) {
    switch (kind) {
        case TransferKind::Unshadowed: return "unshadowed";
        case TransferKind::Shadowed: return "shadowed";
        case TransferKind::Interreflected: return "interreflected";
    }
    return "?";
}

Sampler parseSampler(const std::string& name) {
    if (name == "stratified") return Sampler::Stratified;
    if (name == "random") return Sampler::Random;
    throw std::invalid_argument("unknown sampler '" + name + "' (stratified, random)");
}

float rayOffset(const glm::vec3& position, float sceneScale) {
    const float magnitude = std::max({std::abs(position.x), std::abs(position.y), std::abs(position.z)});
    return std::max(1e-5f * sceneScale, 64.0f * magnitude * std::numeric_limits<float>::epsilon());
}

namespace {

struct VertexFrame {
    glm::dvec3 normal;
    glm::vec3 origin;
    bool defined;
};

VertexFrame frameOf(const scene::Mesh& mesh, size_t v, float sceneScale) {
    const glm::dvec3 normal(mesh.normals[v]);
    const bool defined = normal.x != 0 || normal.y != 0 || normal.z != 0;  // zero normals are reported at load
    const glm::vec3 p = mesh.positions[v];
    return {normal, p + glm::vec3(normal) * rayOffset(p, sceneScale), defined};
}

// Which of a vertex's directions are blocked, traced as coherent packets; indexed like `directions`.
std::vector<uint8_t> blockedDirections(const VertexFrame& frame, const HemisphereSamples& samples, const RayScene& scene) {
    const std::vector<uint32_t> order = traceOrder(samples);
    std::vector<glm::vec3> traced(order.size());
    for (size_t k = 0; k < order.size(); ++k) traced[k] = glm::vec3(samples.directions[order[k]]);
    std::vector<uint8_t> tracedBlocked(order.size()), blocked(order.size());
    scene.occludedFrom(frame.origin, traced, 0.0f, std::numeric_limits<float>::infinity(), tracedBlocked);
    for (size_t k = 0; k < order.size(); ++k) blocked[order[k]] = tracedBlocked[k];
    return blocked;
}

// T^0: the clamped cosine, times visibility unless unshadowed. Visibility is traced first, the sum
// then runs in sample order, so the result does not depend on how the rays were grouped.
void directTransfer(const scene::Mesh& mesh, size_t v, const RayScene& scene, const BakeOptions& options, double* out,
                    uint64_t& rays) {
    const VertexFrame frame = frameOf(mesh, v, scene.sceneScale());
    if (!frame.defined) return;
    Generator g{vertexSeed(options.seed, v, 0)};
    const HemisphereSamples samples = hemisphereDirections(frame.normal, options, g);
    const std::vector<glm::dvec3>& directions = samples.directions;
    const bool shadowed = options.transfer != TransferKind::Unshadowed;
    const std::vector<uint8_t> blocked = shadowed ? blockedDirections(frame, samples, scene) : std::vector<uint8_t>();
    if (shadowed) rays += directions.size();
    const double weight = 2 * kPi / static_cast<double>(directions.size());
    const size_t coefficients = sh::coefficientCount(options.order);
    std::array<double, sh::coefficientCount(sh::kMaxBands)> y{};
    for (size_t i = 0; i < directions.size(); ++i) {
        if (shadowed && blocked[i]) continue;
        const glm::dvec3& s = directions[i];
        const double cosine = frame.normal.x * s.x + frame.normal.y * s.y + frame.normal.z * s.z;
        sh::evaluateBasis(options.order, s, y);
        for (size_t c = 0; c < coefficients; ++c) out[c] += cosine * weight * y[c];
    }
}

// The light that arrives after one more diffuse bounce off the mesh itself, given the previous
// bounce's transfer at every vertex.
void bouncedTransfer(const scene::Mesh& mesh, size_t v, uint32_t bounce, const RayScene& scene, const BakeOptions& options,
                     const std::vector<double>& previous, double* out, uint64_t& rays) {
    const VertexFrame frame = frameOf(mesh, v, scene.sceneScale());
    if (!frame.defined) return;
    Generator g{vertexSeed(options.seed, v, bounce)};
    const std::vector<glm::dvec3> directions = hemisphereDirections(frame.normal, options, g).directions;
    const double weight = 2 * kPi / static_cast<double>(directions.size());
    const size_t coefficients = sh::coefficientCount(options.order);
    for (const glm::dvec3& s : directions) {
        ++rays;
        const std::optional<Hit> hit = scene.intersect(frame.origin, glm::vec3(s), 0.0f);
        if (!hit || hit->mesh != 0) continue;  // mesh 0 is the receiver: only its transfer is known
        const uint32_t* triangle = &mesh.indices[3 * static_cast<size_t>(hit->triangle)];
        const double w[3] = {1.0 - hit->u - hit->v, hit->u, hit->v};
        const double cosine = frame.normal.x * s.x + frame.normal.y * s.y + frame.normal.z * s.z;
        const double scale = options.albedo / kPi * cosine * weight;
        for (size_t c = 0; c < coefficients; ++c) {
            double value = 0;
            for (int k = 0; k < 3; ++k) value += w[k] * previous[triangle[k] * coefficients + c];
            out[c] += scale * value;
        }
    }
}

}  // namespace

VertexRays shadowRays(const scene::Mesh& receiver, size_t v, float sceneScale, const BakeOptions& options) {
    const VertexFrame frame = frameOf(receiver, v, sceneScale);
    VertexRays rays{frame.origin, {}};
    if (!frame.defined) return rays;
    Generator g{vertexSeed(options.seed, v, 0)};
    const HemisphereSamples samples = hemisphereDirections(frame.normal, options, g);
    for (uint32_t i : traceOrder(samples)) rays.directions.emplace_back(samples.directions[i]);
    return rays;
}

std::vector<float> bakeTransfer(const scene::Mesh& receiver, const std::vector<const scene::Mesh*>& occluders,
                                const BakeOptions& options, size_t first, size_t count, BakeProgress* progress) {
    if (options.order < 1 || options.order > sh::kMaxBands) throw std::invalid_argument("bake order must be 1..16");
    if (options.samples == 0) throw std::invalid_argument("bake needs at least one sample per vertex");
    if (first + count > receiver.positions.size()) throw std::invalid_argument("bake vertex range exceeds the mesh");
    const size_t coefficients = sh::coefficientCount(options.order);
    std::vector<const scene::Mesh*> meshes{&receiver};
    for (const scene::Mesh* occluder : occluders) {
        if (occluder != &receiver) meshes.push_back(occluder);
    }
    const RayScene scene(meshes);

    // A bounce needs the previous bounce at every vertex a ray may hit, so all passes but the last
    // cover the whole mesh; the last covers the requested range.
    const bool bouncing = options.transfer == TransferKind::Interreflected && options.bounces > 0;
    const size_t all = receiver.positions.size();
    auto runPass = [&](size_t begin, size_t span, bool counted, const std::function<void(size_t, double*, uint64_t&)>& work) {
        std::vector<double> result(span * coefficients, 0.0);
        parallelFor(span, options.threads, [&](size_t local) {
            uint64_t rays = 0;
            work(begin + local, &result[local * coefficients], rays);
            if (progress && counted) {
                progress->verticesDone.fetch_add(1);
                progress->rays.fetch_add(rays);
            }
        });
        return result;
    };
    auto direct = [&](size_t v, double* out, uint64_t& rays) { directTransfer(receiver, v, scene, options, out, rays); };
    if (!bouncing) {
        const std::vector<double> result = runPass(first, count, true, direct);
        return std::vector<float>(result.begin(), result.end());
    }
    const std::vector<double> direct0 = runPass(0, all, false, direct);
    auto bounceWork = [&](uint32_t bounce, const std::vector<double>& previous) {
        return [&, bounce](size_t v, double* out, uint64_t& rays) {
            for (size_t c = 0; c < coefficients; ++c) out[c] = direct0[v * coefficients + c];
            bouncedTransfer(receiver, v, bounce, scene, options, previous, out, rays);
        };
    };
    std::vector<double> previous = direct0;
    for (uint32_t bounce = 1; bounce < options.bounces; ++bounce) previous = runPass(0, all, false, bounceWork(bounce, previous));
    const std::vector<double> result = runPass(first, count, true, bounceWork(options.bounces, previous));
    return std::vector<float>(result.begin(), result.end());
}

}  // namespace phantom::bake
