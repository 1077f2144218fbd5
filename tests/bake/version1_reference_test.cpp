// The bake (file version 2: directions from a column table and series, one Embree stream per
// vertex, float SH sums in blocks) against version 1's bake, kept here as the independent reference:
// per vertex the same seeded SplitMix64 variates, directions with libm's sine and cosine in double,
// every ray through rtcOccluded1 alone, sh::evaluateBasis in double per direction, summed in double
// in sample order. They must agree far below the Monte Carlo noise, which the test measures as the
// change between two seeds.
#include "engine/bake/ray_scene.h"
#include "engine/bake/transfer_bake.h"
#include "engine/sh/basis.h"
#include "tests/bake/test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace phantom::bake {
namespace {

constexpr double kPi = std::numbers::pi;

struct SplitMix {
    uint64_t state;
    uint64_t next() {
        uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

std::vector<glm::dvec3> version1Directions(const glm::dvec3& n, const BakeOptions& o, size_t v) {
    SplitMix seeder{o.seed * 0x2545f4914f6cdd1dull + v * 0x9e3779b97f4a7c15ull};
    seeder.next();
    SplitMix g{seeder.next()};
    const glm::dvec3 helper = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    glm::dvec3 t(helper.y * n.z - helper.z * n.y, helper.z * n.x - helper.x * n.z, helper.x * n.y - helper.y * n.x);
    t /= std::sqrt(t.x * t.x + t.y * t.y + t.z * t.z);
    const glm::dvec3 b{n.y * t.z - n.z * t.y, n.z * t.x - n.x * t.z, n.x * t.y - n.y * t.x};
    const auto side = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(o.samples))));
    std::vector<glm::dvec3> directions;
    auto add = [&](double z, double u2) {
        const double r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * kPi * u2;
        directions.push_back(t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + n * z);
    };
    if (o.sampler == Sampler::Stratified) {
        for (uint32_t i = 0; i < side; ++i) {
            for (uint32_t j = 0; j < side; ++j) {
                const double u2 = (j + g.uniform()) / side;
                add((i + g.uniform()) / side, u2);
            }
        }
    } else {
        for (uint32_t i = 0; i < o.samples; ++i) {
            const double u2 = g.uniform(), u1 = g.uniform();
            add(u1, u2);
        }
    }
    return directions;
}

std::vector<double> version1Transfer(const scene::Mesh& mesh, const RayScene& scene, const BakeOptions& o, size_t v) {
    const size_t coefficients = sh::coefficientCount(o.order);
    std::vector<double> out(coefficients, 0.0), y(coefficients);
    const glm::dvec3 n(mesh.normals[v]);
    if (n.x == 0 && n.y == 0 && n.z == 0) return out;  // no normal (a degenerate corner): no transfer
    const glm::vec3 p = mesh.positions[v];
    const glm::vec3 origin = p + glm::vec3(n) * rayOffset(p, scene.sceneScale());
    const std::vector<glm::dvec3> directions = version1Directions(n, o, v);
    const double weight = 2 * kPi / static_cast<double>(directions.size());
    for (const glm::dvec3& s : directions) {
        if (o.transfer != TransferKind::Unshadowed &&
            scene.occluded(origin, glm::vec3(s), 0.0f, std::numeric_limits<float>::infinity())) {
            continue;
        }
        sh::evaluateBasis(o.order, s, y);
        const double cosine = n.x * s.x + n.y * s.y + n.z * s.z;
        for (size_t c = 0; c < coefficients; ++c) out[c] += cosine * weight * y[c];
    }
    return out;
}

const scene::Mesh& dataMesh(const std::string& name) {
    static std::map<std::string, scene::Mesh> meshes;
    auto found = meshes.find(name);
    if (found == meshes.end()) found = meshes.emplace(name, scene::loadMesh(PHANTOM_TEST_DATA "/meshes/" + name)).first;
    return found->second;
}

// A few float roundings of the stored value (the differences seen are 1-2e-7), and 800 times
// below the smallest sampling noise here (8e-4 at 4096 samples).
constexpr double kTolerance = 1e-6;

TEST(Version1Reference, TheBakeAgreesWithTheDoublePathFarBelowTheSamplingNoise) {
    const scene::Mesh plane = testing::makeGrid(2.0f, 8, 0.0f), sphere = testing::makeSphere({0, 1, 0}, 0.5f, 24, 48);
    struct Case {
        const scene::Mesh* receiver;
        const scene::Mesh* occluder;
        TransferKind transfer;
        int order;
        uint32_t samples;
        Sampler sampler;
        size_t first, count;
    };
    const std::vector<Case> cases{
        {&dataMesh("probulator_bunny.obj"), nullptr, TransferKind::Shadowed, 3, 1024, Sampler::Stratified, 700, 120},
        {&dataMesh("stanford_bun_zipper_res4.ply"), nullptr, TransferKind::Shadowed, 4, 300, Sampler::Stratified, 0, 453},
        {&dataMesh("utah_teapot.obj"), nullptr, TransferKind::Shadowed, 8, 256, Sampler::Random, 100, 60},
        {&dataMesh("probulator_bunny.obj"), nullptr, TransferKind::Unshadowed, 16, 1024, Sampler::Stratified, 0, 40},
        {&plane, &sphere, TransferKind::Shadowed, 3, 4096, Sampler::Stratified, 0, 81},
        {&dataMesh("probulator_bunny.obj"), nullptr, TransferKind::Shadowed, 3, 100, Sampler::Stratified, 1500, 80},
    };
    for (const Case& c : cases) {
        std::vector<const scene::Mesh*> meshes{c.receiver};
        if (c.occluder) meshes.push_back(c.occluder);
        const RayScene scene(meshes);
        BakeOptions o;
        o.transfer = c.transfer;
        o.order = c.order;
        o.samples = c.samples;
        o.sampler = c.sampler;
        o.seed = 7;
        o.threads = 2;
        const std::vector<float> baked = bakeTransfer(*c.receiver, {meshes.begin() + 1, meshes.end()}, o, c.first, c.count);
        BakeOptions reseeded = o;
        reseeded.seed = 8;
        const std::vector<float> other = bakeTransfer(*c.receiver, {meshes.begin() + 1, meshes.end()}, reseeded, c.first, c.count);
        const size_t coefficients = sh::coefficientCount(c.order);
        double worst = 0, noise = 0;
        for (size_t v = c.first; v < c.first + c.count; ++v) {
            const std::vector<double> reference = version1Transfer(*c.receiver, scene, o, v);
            for (size_t k = 0; k < coefficients; ++k) {
                const size_t i = (v - c.first) * coefficients + k;
                worst = std::max(worst, std::abs(baked[i] - reference[k]));
                noise += (baked[i] - other[i]) * (baked[i] - other[i]);
            }
        }
        noise = std::sqrt(noise / static_cast<double>(baked.size()) / 2);  // per seed: the difference has twice its variance
        const std::string name = c.receiver->source + " " + transferKindName(c.transfer) + " order " + std::to_string(c.order) +
                                 " samples " + std::to_string(c.samples);
        EXPECT_LT(worst, kTolerance) << name;
        EXPECT_LT(100 * kTolerance, noise) << name << ": the tolerance is not far below the noise";
        std::printf("%s: largest difference %.2e, sampling noise (RMS) %.2e\n", name.c_str(), worst, noise);
    }
}

}  // namespace
}  // namespace phantom::bake
