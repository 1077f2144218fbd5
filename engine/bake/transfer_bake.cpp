#include "engine/bake/transfer_bake.h"

#include "engine/bake/hemisphere_samples.h"
#include "engine/bake/parallel_for.h"
#include "engine/bake/sh_block_sum.h"
#include "engine/sh/conventions.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phantom::bake {
namespace {

constexpr double kPi = std::numbers::pi;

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

// A thread's buffers, reused from vertex to vertex.
struct DirectScratch {
    HemisphereSamples samples;
    std::vector<uint8_t> blocked;
    std::vector<float> weight;
};

// T^0: the clamped cosine, times visibility unless unshadowed. The rays are traced in tile order as
// one stream; the sum then runs in that order, in float blocks added in double (sh_block_sum.h).
void directTransfer(const scene::Mesh& mesh, size_t v, const RayScene& scene, const BakeOptions& options,
                    const ShBlockSum& basisSum, double* out, uint64_t& rays) {
    const VertexFrame frame = frameOf(mesh, v, scene.sceneScale());
    if (!frame.defined) return;
    thread_local DirectScratch scratch;
    HemisphereSamples& samples = scratch.samples;
    Generator g{vertexSeed(options.seed, v, 0)};
    samples.setPadding(kShBlock);
    samples.generate(frame.normal, options, g);
    const size_t count = samples.size(), padded = samples.paddedSize();
    const auto perSample = static_cast<float>(2 * kPi / static_cast<double>(count));
    scratch.weight.resize(padded);
    const float* cosine = samples.cosine();
    for (size_t k = 0; k < padded; ++k) scratch.weight[k] = cosine[k] * perSample;
    if (options.transfer != TransferKind::Unshadowed) {
        scratch.blocked.resize(count);
        scene.occludedStream(frame.origin, samples.directions(), 0.0f, std::numeric_limits<float>::infinity(), scratch.blocked);
        for (size_t k = 0; k < count; ++k) {
            if (scratch.blocked[k]) scratch.weight[k] = 0.0f;
        }
        rays += count;
    }
    for (size_t begin = 0; begin < padded; begin += kShBlock) {
        basisSum.add(samples.x() + begin, samples.y() + begin, samples.z() + begin, &scratch.weight[begin], out);
    }
}

// The light that arrives after one more diffuse bounce off the mesh itself, given the previous
// bounce's transfer at every vertex.
void bouncedTransfer(const scene::Mesh& mesh, size_t v, uint32_t bounce, const RayScene& scene, const BakeOptions& options,
                     const std::vector<double>& previous, double* out, uint64_t& rays) {
    const VertexFrame frame = frameOf(mesh, v, scene.sceneScale());
    if (!frame.defined) return;
    Generator g{vertexSeed(options.seed, v, bounce)};
    thread_local HemisphereSamples samples;
    thread_local std::vector<std::optional<Hit>> hits;
    samples.generate(frame.normal, options, g);
    hits.resize(samples.size());
    scene.intersectFrom(frame.origin, samples.directions(), 0.0f, hits);
    rays += samples.size();
    const double weight = 2 * kPi / static_cast<double>(samples.size());
    const size_t coefficients = sh::coefficientCount(options.order);
    for (size_t k = 0; k < samples.size(); ++k) {
        const std::optional<Hit>& hit = hits[k];
        if (!hit || hit->mesh != 0) continue;  // mesh 0 is the receiver: only its transfer is known
        const uint32_t* triangle = &mesh.indices[3 * static_cast<size_t>(hit->triangle)];
        const double w[3] = {1.0 - hit->u - hit->v, hit->u, hit->v};
        const double scale = options.albedo / kPi * samples.cosine()[k] * weight;
        for (size_t c = 0; c < coefficients; ++c) {
            double value = 0;
            for (int j = 0; j < 3; ++j) value += w[j] * previous[triangle[j] * coefficients + c];
            out[c] += scale * value;
        }
    }
}

}  // namespace

VertexRays shadowRays(const scene::Mesh& receiver, size_t v, float sceneScale, const BakeOptions& options, uint32_t pass) {
    const VertexFrame frame = frameOf(receiver, v, sceneScale);
    VertexRays rays{frame.origin, {}};
    if (!frame.defined) return rays;
    Generator g{vertexSeed(options.seed, v, pass)};
    HemisphereSamples samples;
    samples.generate(frame.normal, options, g);
    rays.directions = samples.directions();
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
    const ShBlockSum basisSum(options.order);
    auto direct = [&](size_t v, double* out, uint64_t& rays) { directTransfer(receiver, v, scene, options, basisSum, out, rays); };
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
