// The transfer bake against analytic integrals and a brute-force Embree integral, its Monte Carlo
// convergence, determinism, scale robustness, and bad geometry; its packet tracing against Embree's
// single-ray path on the same rays.
#include "engine/bake/ray_scene.h"
#include "engine/bake/transfer_bake.h"
#include "engine/reference/transfer_reference.h"
#include "engine/sh/basis.h"
#include "engine/sh/irradiance.h"
#include "tests/bake/test_meshes.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

namespace phantom::bake {
namespace {

using phantom::testing::makeGrid;
using phantom::testing::makeSphere;
using phantom::testing::scaled;

constexpr double kPi = std::numbers::pi;

BakeOptions options(TransferKind kind, int order, uint32_t samples, Sampler sampler = Sampler::Stratified) {
    BakeOptions o;
    o.transfer = kind;
    o.order = order;
    o.samples = samples;
    o.sampler = sampler;
    o.seed = 7;
    o.threads = 2;
    return o;
}

double unshadowedError(const scene::Mesh& sphere, const std::vector<float>& transfer, int order) {
    return reference::unshadowedTransferRmsError(sphere, transfer, order);
}

TEST(TransferBake, UnshadowedSphereEqualsTheClampedCosineProjection) {
    const scene::Mesh sphere = makeSphere({0, 0, 0}, 1.0f, 12, 24);
    const std::vector<float> transfer =
        bakeTransfer(sphere, {&sphere}, options(TransferKind::Unshadowed, 4, 4096), 0, sphere.positions.size());
    EXPECT_LT(unshadowedError(sphere, transfer, 4), 2e-3);
    // A sphere is convex: shadowed equals unshadowed up to the vertex offset (no self-hits).
    const std::vector<float> shadowed =
        bakeTransfer(sphere, {&sphere}, options(TransferKind::Shadowed, 4, 4096), 0, sphere.positions.size());
    for (size_t i = 0; i < transfer.size(); ++i) ASSERT_NEAR(shadowed[i], transfer[i], 1e-6) << i;
}

TEST(TransferBake, MonteCarloErrorFallsLikeOneOverRootSamples) {
    const scene::Mesh sphere = makeSphere({0, 0, 0}, 1.0f, 8, 16);
    std::vector<double> logN, logE;
    for (uint32_t samples : {64u, 256u, 1024u, 4096u}) {
        const std::vector<float> t =
            bakeTransfer(sphere, {&sphere}, options(TransferKind::Unshadowed, 3, samples, Sampler::Random), 0,
                         sphere.positions.size());
        logN.push_back(std::log(samples));
        logE.push_back(std::log(unshadowedError(sphere, t, 3)));
    }
    const double n = static_cast<double>(logN.size());
    double mx = 0, my = 0;
    for (size_t i = 0; i < logN.size(); ++i) {
        mx += logN[i] / n;
        my += logE[i] / n;
    }
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < logN.size(); ++i) {
        sxy += (logN[i] - mx) * (logE[i] - my);
        sxx += (logN[i] - mx) * (logN[i] - mx);
    }
    const double slope = sxy / sxx;
    std::printf("random sampling: error ~ samples^%.3f\n", slope);
    EXPECT_NEAR(slope, -0.5, 0.1);
}

TEST(TransferBake, ShadowedPlaneUnderASphereAgainstAnalyticAndBruteForceIntegrals) {
    const scene::Mesh plane = makeGrid(2.0f, 8, 0.0f);
    const scene::Mesh sphere = makeSphere({0, 1, 0}, 0.5f, 24, 48);
    const int order = 3;
    const size_t coefficients = 9;
    const std::vector<float> t =
        bakeTransfer(plane, {&sphere}, options(TransferKind::Shadowed, order, 16384), 0, plane.positions.size());

    // Directly below the centre the sphere is a cap of half-angle a, sin a = r / d, centred on the
    // normal: T_00 = Y_00 (pi - pi sin^2 a).
    const size_t centre = 4 * 9 + 4;
    ASSERT_EQ(plane.positions[centre], glm::vec3(0, 0, 0));
    const double sinA = 0.5 / 1.0;
    EXPECT_NEAR(t[centre * coefficients], 0.5 / std::sqrt(kPi) * kPi * (1 - sinA * sinA), 2e-3);

    // Elsewhere: a brute-force integral with Embree over 2 x 10^5 directions of a Fibonacci sphere.
    const RayScene occluder({&sphere});
    std::vector<double> y(coefficients);
    const int directions = 200000;
    for (size_t v : {size_t{0}, size_t{12}, size_t{30}, size_t{41}, size_t{58}}) {
        std::vector<double> reference(coefficients, 0.0);
        const glm::vec3 p = plane.positions[v];
        for (int i = 0; i < directions; ++i) {
            const double z = 1 - (i + 0.5) * 2.0 / directions, ring = std::sqrt(1 - z * z), phi = i * 2.399963229728653;
            const glm::dvec3 s{ring * std::cos(phi), z, ring * std::sin(phi)};  // y is the plane normal
            if (s.y <= 0) continue;
            if (occluder.occluded(p, glm::vec3(s), 1e-4f, 1e30f)) continue;
            sh::evaluateBasis(order, s, y);
            for (size_t c = 0; c < coefficients; ++c) reference[c] += s.y * y[c] * 4 * kPi / directions;
        }
        for (size_t c = 0; c < coefficients; ++c) EXPECT_NEAR(t[v * coefficients + c], reference[c], 3e-3) << v << " " << c;
    }
}

TEST(TransferBake, IdenticalWhateverTheThreadsOrTheSplit) {
    const scene::Mesh sphere = makeSphere({0, 0, 0}, 1.0f, 10, 20);
    const scene::Mesh plane = makeGrid(3.0f, 6, -1.2f);
    BakeOptions one = options(TransferKind::Interreflected, 3, 100), many = one;
    one.threads = 1;
    many.threads = 5;
    const size_t n = plane.positions.size();
    const std::vector<float> a = bakeTransfer(plane, {&sphere}, one, 0, n);
    const std::vector<float> b = bakeTransfer(plane, {&sphere}, many, 0, n);
    EXPECT_EQ(a, b);
    std::vector<float> joined = bakeTransfer(plane, {&sphere}, many, 0, n / 3);
    const std::vector<float> rest = bakeTransfer(plane, {&sphere}, one, n / 3, n - n / 3);
    joined.insert(joined.end(), rest.begin(), rest.end());
    EXPECT_EQ(joined, a);
}

TEST(TransferBake, InterreflectionAddsLightOnlyWhereSurfacesSeeEachOther) {
    // Inside a half-open box light bounces; on a convex sphere there is nothing to bounce off.
    scene::Mesh box = makeGrid(1.0f, 4, 0.0f);
    scene::Mesh wall = makeGrid(1.0f, 4, 0.0f);
    for (size_t v = 0; v < wall.positions.size(); ++v) {
        const glm::vec3 p = wall.positions[v];
        wall.positions[v] = {p.x, p.z + 1.0f, -1.0f};
        wall.normals[v] = {0, 0, 1};
    }
    const auto offset = static_cast<uint32_t>(box.positions.size());
    box.positions.insert(box.positions.end(), wall.positions.begin(), wall.positions.end());
    box.normals.insert(box.normals.end(), wall.normals.begin(), wall.normals.end());
    for (uint32_t i : wall.indices) box.indices.push_back(i + offset);
    BakeOptions shadowed = options(TransferKind::Shadowed, 2, 400);
    BakeOptions bounced = options(TransferKind::Interreflected, 2, 400);
    bounced.bounces = 2;
    const std::vector<float> s = bakeTransfer(box, {&box}, shadowed, 0, box.positions.size());
    const std::vector<float> b = bakeTransfer(box, {&box}, bounced, 0, box.positions.size());
    const size_t nearWall = 7;  // on the floor, half a unit from the wall
    ASSERT_EQ(box.positions[nearWall], glm::vec3(0.0f, 0.0f, -0.5f));
    EXPECT_GT(b[nearWall * 4], s[nearWall * 4] * 1.02);
    for (size_t v = 0; v < box.positions.size(); ++v) ASSERT_GE(b[v * 4] + 1e-6f, s[v * 4]) << v;  // L00: light only adds

    const scene::Mesh sphere = makeSphere({0, 0, 0}, 1.0f, 8, 16);
    const std::vector<float> direct = bakeTransfer(sphere, {&sphere}, shadowed, 0, sphere.positions.size());
    const std::vector<float> sphereBounced = bakeTransfer(sphere, {&sphere}, bounced, 0, sphere.positions.size());
    for (size_t i = 0; i < direct.size(); ++i) ASSERT_NEAR(sphereBounced[i], direct[i], 1e-6);
}

TEST(TransferBake, ScenesFromOneCentimetreToOneKilometreGiveTheSameTransfer) {
    const scene::Mesh plane = makeGrid(2.0f, 6, 0.0f);
    const scene::Mesh sphere = makeSphere({0, 1, 0}, 0.5f, 12, 24);
    const BakeOptions o = options(TransferKind::Shadowed, 3, 256);
    const std::vector<float> unit = bakeTransfer(plane, {&sphere}, o, 0, plane.positions.size());
    for (float scale : {0.01f, 1000.0f}) {
        const scene::Mesh p = scaled(plane, scale), s = scaled(sphere, scale);
        const std::vector<float> t = bakeTransfer(p, {&s}, o, 0, p.positions.size());
        size_t differing = 0;
        for (size_t i = 0; i < t.size(); ++i) differing += std::abs(t[i] - unit[i]) > 1e-5f ? 1 : 0;
        EXPECT_EQ(differing, 0u) << "scale " << scale;
        // A plane alone never shadows itself (no acne).
        const std::vector<float> alone = bakeTransfer(p, {}, o, 0, p.positions.size());
        const std::vector<float> open = bakeTransfer(p, {}, options(TransferKind::Unshadowed, 3, 256), 0, p.positions.size());
        EXPECT_EQ(alone, open) << "scale " << scale;
        // Nor does a convex, curved surface.
        const scene::Mesh ball = scaled(makeSphere({0, 0, 0}, 1.0f, 12, 24), scale);
        const std::vector<float> ballShadowed = bakeTransfer(ball, {&ball}, o, 0, ball.positions.size());
        const std::vector<float> ballOpen =
            bakeTransfer(ball, {&ball}, options(TransferKind::Unshadowed, 3, 256), 0, ball.positions.size());
        EXPECT_EQ(ballShadowed, ballOpen) << "scale " << scale;
    }
}

TEST(TransferBake, DegenerateTrianglesAndZeroNormalsAreReportedNeverNaN) {
    scene::Mesh mesh = makeGrid(1.0f, 2, 0.0f);
    const auto lonely = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.push_back({5, 5, 5});
    mesh.positions.push_back({5, 5, 5});
    mesh.positions.push_back({5, 5, 5});
    mesh.indices.insert(mesh.indices.end(), {lonely, lonely + 1, lonely + 2});
    scene::MeshReport report;
    scene::computeNormals(mesh, &report);
    EXPECT_EQ(report.degenerateTriangles, 1u);
    EXPECT_EQ(report.zeroNormals, 3u);
    const std::vector<float> t = bakeTransfer(mesh, {&mesh}, options(TransferKind::Shadowed, 3, 64), 0, mesh.positions.size());
    for (float value : t) ASSERT_TRUE(std::isfinite(value));
    for (size_t c = 0; c < 9; ++c) EXPECT_EQ(t[lonely * 9 + c], 0.0f);
}

TEST(TransferBake, BadOptionsAreRefused) {
    const scene::Mesh plane = makeGrid(1.0f, 1, 0.0f);
    EXPECT_THROW(bakeTransfer(plane, {}, options(TransferKind::Shadowed, 0, 16), 0, 4), std::invalid_argument);
    EXPECT_THROW(bakeTransfer(plane, {}, options(TransferKind::Shadowed, 3, 0), 0, 4), std::invalid_argument);
    EXPECT_THROW(bakeTransfer(plane, {}, options(TransferKind::Shadowed, 3, 16), 2, 4), std::invalid_argument);
    EXPECT_THROW(parseTransferKind("ambient"), std::invalid_argument);
}


const scene::Mesh& dataMesh(const std::string& name) {
    static std::map<std::string, scene::Mesh> meshes;
    auto found = meshes.find(name);
    if (found == meshes.end()) found = meshes.emplace(name, scene::loadMesh(PHANTOM_TEST_DATA "/meshes/" + name)).first;
    return found->second;
}

// Every shadow ray the bake traces, through rtcOccluded1 one by one, as packets of each native width
// and as the bake's stream: the same rays must be blocked (and packets of first hits find the same
// hits as rtcIntersect1), on real scanned meshes (open, with holes) and a plane under
// a sphere, for both samplers.
TEST(TransferBakePackets, BlockExactlyTheRaysSingleRaysBlock) {
    const scene::Mesh plane = makeGrid(2.0f, 8, 0.0f), sphere = makeSphere({0, 1, 0}, 0.5f, 24, 48);
    struct Case {
        const scene::Mesh* receiver;
        const scene::Mesh* occluder;
        Sampler sampler;
        uint32_t samples;
        size_t stride;  // every stride-th vertex keeps the test short
    };
    const std::vector<Case> cases{{&dataMesh("probulator_bunny.obj"), nullptr, Sampler::Stratified, 1024, 7},
                                  {&dataMesh("utah_teapot.obj"), nullptr, Sampler::Random, 256, 5},
                                  {&dataMesh("stanford_bun_zipper_res4.ply"), nullptr, Sampler::Stratified, 300, 1},
                                  {&plane, &sphere, Sampler::Stratified, 1024, 1}};
    for (const Case& c : cases) {
        std::vector<const scene::Mesh*> meshes{c.receiver};
        if (c.occluder) meshes.push_back(c.occluder);
        const RayScene scene(meshes);
        ASSERT_EQ(scene.packetWidths().front(), 1u);
        const BakeOptions o = options(TransferKind::Shadowed, 3, c.samples, c.sampler);
        size_t rays = 0, blocked = 0, disagreeing = 0, streamDisagreeing = 0, hitsDisagreeing = 0;
        for (size_t v = 0; v < c.receiver->positions.size(); v += c.stride) {
            const VertexRays r = shadowRays(*c.receiver, v, scene.sceneScale(), o);
            std::vector<uint8_t> single(r.directions.size());
            for (size_t i = 0; i < r.directions.size(); ++i) single[i] = scene.occluded(r.origin, r.directions[i], 0.0f, 1e30f);
            for (unsigned width : scene.packetWidths()) {
                std::vector<uint8_t> packet(r.directions.size(), 2);
                scene.occludedFrom(r.origin, r.directions, 0.0f, 1e30f, packet, width);
                for (size_t i = 0; i < single.size(); ++i) disagreeing += packet[i] != single[i] ? 1 : 0;
            }
            std::vector<uint8_t> stream(r.directions.size(), 2);
            scene.occludedStream(r.origin, r.directions, 0.0f, 1e30f, stream);
            for (size_t i = 0; i < single.size(); ++i) streamDisagreeing += stream[i] != single[i] ? 1 : 0;
            // First hits as packets (the bounce pass): hits at the same distance as one by one. (Where
            // a scan has duplicated faces the two kernels may name either of two coincident triangles.)
            std::vector<std::optional<Hit>> hits(r.directions.size());
            scene.intersectFrom(r.origin, r.directions, 0.0f, hits);
            for (size_t i = 0; i < single.size(); ++i) {
                const std::optional<Hit> one = scene.intersect(r.origin, r.directions[i], 0.0f);
                const bool same = one.has_value() == hits[i].has_value() &&
                                  (!one || (one->mesh == hits[i]->mesh && std::abs(one->distance - hits[i]->distance) <= 1e-6f * one->distance));
                hitsDisagreeing += same ? 0 : 1;
            }
            rays += single.size();
            blocked += static_cast<size_t>(std::count(single.begin(), single.end(), 1));
        }
        EXPECT_EQ(disagreeing, 0u) << c.receiver->source;
        EXPECT_EQ(streamDisagreeing, 0u) << c.receiver->source;
        EXPECT_EQ(hitsDisagreeing, 0u) << c.receiver->source;
        // Both answers occur, so agreement is not trivial.
        EXPECT_GT(blocked, rays / 50) << c.receiver->source;
        EXPECT_LT(blocked, rays - rays / 50) << c.receiver->source;
    }
}

// The bake's transfer equals the sum, over the same rays, of the unblocked ones found by single
// rays: visibility is all that packets change, and the sum order only moves the last bits.
TEST(TransferBakePackets, BakeEqualsTheSingleRaySumOverTheSameRays) {
    const scene::Mesh& bunny = dataMesh("probulator_bunny.obj");
    const RayScene scene({&bunny});
    const BakeOptions o = options(TransferKind::Shadowed, 4, 1024);
    const size_t first = 1000, count = 64, coefficients = 16;
    const std::vector<float> baked = bakeTransfer(bunny, {&bunny}, o, first, count);
    std::vector<double> y(coefficients);
    for (size_t v = first; v < first + count; ++v) {
        const VertexRays r = shadowRays(bunny, v, scene.sceneScale(), o);
        const glm::dvec3 n(bunny.normals[v]);
        std::vector<double> sum(coefficients, 0.0);
        for (const glm::vec3& d : r.directions) {
            if (scene.occluded(r.origin, d, 0.0f, 1e30f)) continue;
            // The bake sums the double directions the float rays were rounded from.
            const glm::dvec3 s(d);
            sh::evaluateBasis(4, s, y);
            const double cosine = glm::dot(n, s) / std::sqrt(glm::dot(s, s));
            for (size_t c = 0; c < coefficients; ++c) sum[c] += cosine * 2 * kPi / 1024 * y[c];
        }
        for (size_t c = 0; c < coefficients; ++c) {
            ASSERT_NEAR(baked[(v - first) * coefficients + c], sum[c], 2e-6) << v << " " << c;
        }
    }
}

// Rays are traced in tiles of the sample grid: every packet of 16 stays within a narrow cone, where
// the grid's own order (rows of constant cos theta) would spread a packet over half the hemisphere.
TEST(TransferBakePackets, TraceOrderKeepsPacketsCoherent) {
    const scene::Mesh& bunny = dataMesh("probulator_bunny.obj");
    const BakeOptions o = options(TransferKind::Shadowed, 3, 1024);
    auto widestAngle = [](const glm::vec3* d, size_t n) {
        double smallestDot = 1;
        for (size_t i = 0; i < n; ++i) {
            for (size_t j = i + 1; j < n; ++j) smallestDot = std::min<double>(smallestDot, glm::dot(d[i], d[j]));
        }
        return std::acos(smallestDot) * 180 / kPi;
    };
    for (size_t v : {size_t{0}, size_t{777}, size_t{2000}}) {
        const VertexRays r = shadowRays(bunny, v, 1.0f, o);
        ASSERT_EQ(r.directions.size(), 1024u);
        double widest = 0;
        for (size_t begin = 0; begin < r.directions.size(); begin += 16) {
            widest = std::max(widest, widestAngle(&r.directions[begin], 16));
        }
        EXPECT_LT(widest, 60.0) << v;
    }
}

TEST(TransferBakePackets, UnsupportedWidthsAndShortResultsAreRefused) {
    const scene::Mesh plane = makeGrid(1.0f, 1, 0.0f);
    const RayScene scene({&plane});
    const std::vector<glm::vec3> directions(5, glm::vec3(0, 1, 0));
    std::vector<uint8_t> blocked(5);
    EXPECT_THROW(scene.occludedFrom({0, 1, 0}, directions, 0, 1, blocked, 3), std::invalid_argument);
    EXPECT_THROW(scene.occludedFrom({0, 1, 0}, directions, 0, 1, std::span(blocked).first(4)), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::bake
