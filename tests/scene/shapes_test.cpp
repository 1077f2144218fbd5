// The generated shapes against their closed forms: volume and area from the divergence theorem
// (positive only when every triangle is wound outwards), closedness from edge counts, and normals.
#include "engine/scene/shapes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace phantom::scene {
namespace {

// Sum over triangles of p0 . (p1 x p2) / 6: the enclosed volume, positive when wound outwards.
double signedVolume(const Mesh& mesh) {
    double volume = 0;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
            c(mesh.positions[mesh.indices[t + 2]]);
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return volume;
}

// Every directed edge appears once and its reverse once: closed and consistently wound.
bool closedAndConsistent(const Mesh& mesh) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        for (int e = 0; e < 3; ++e) ++directed[{mesh.indices[t + size_t(e)], mesh.indices[t + size_t((e + 1) % 3)]}];
    }
    for (const auto& [edge, count] : directed) {
        if (count != 1) return false;
        const auto reverse = directed.find({edge.second, edge.first});
        if (reverse == directed.end() || reverse->second != 1) return false;
    }
    return true;
}

// Each triangle's geometric normal agrees with its vertices' normals.
bool normalsAgreeWithWinding(const Mesh& mesh) {
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const glm::vec3 face = glm::cross(mesh.positions[i1] - mesh.positions[i0], mesh.positions[i2] - mesh.positions[i0]);
        for (uint32_t i : {i0, i1, i2}) {
            if (glm::dot(face, mesh.normals[i]) <= 0.0f) return false;
        }
    }
    return true;
}

TEST(Shapes, TheBoxIsClosedWoundOutwardsWithItsVolume) {
    const Mesh box = boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.7f});
    EXPECT_EQ(box.positions.size(), 8u);
    EXPECT_EQ(box.triangleCount(), 12u);
    EXPECT_TRUE(closedAndConsistent(box));
    EXPECT_NEAR(signedVolume(box), 1.0 * 0.8 * 1.2, 1e-6);
}

TEST(Shapes, TheFlatBoxHasItsVolumeAndFaceNormals) {
    const Mesh box = flatBoxMesh({0.3f, 0.0f, -0.4f}, {0.9f, 0.7f, 0.2f});
    EXPECT_EQ(box.positions.size(), 24u);
    ASSERT_EQ(box.normals.size(), 24u);
    EXPECT_NEAR(signedVolume(box), 0.6 * 0.7 * 0.6, 1e-6);
    EXPECT_TRUE(normalsAgreeWithWinding(box));
}

TEST(Shapes, TheFloorFacesUp) {
    const Mesh floor = floorMesh(3.0f);
    ASSERT_EQ(floor.normals.size(), 4u);
    EXPECT_TRUE(normalsAgreeWithWinding(floor));
    for (const glm::vec3& n : floor.normals) EXPECT_EQ(n, glm::vec3(0, 1, 0));
    double area = 0;
    for (size_t t = 0; t < floor.indices.size(); t += 3) {
        const glm::dvec3 a(floor.positions[floor.indices[t]]), b(floor.positions[floor.indices[t + 1]]),
            c(floor.positions[floor.indices[t + 2]]);
        area += glm::length(glm::cross(b - a, c - a)) / 2.0;
    }
    EXPECT_NEAR(area, 36.0, 1e-6);
}

TEST(Shapes, TheSphereIsClosedWithRadialNormalsAndNearlyItsVolume) {
    const glm::vec3 centre(-0.6f, 0.4f, 0.2f);
    const float radius = 0.4f;
    const Mesh sphere = uvSphere(centre, radius, 50, 100);
    EXPECT_EQ(sphere.triangleCount(), 2u * 100u * 49u);
    EXPECT_TRUE(closedAndConsistent(sphere));
    EXPECT_TRUE(normalsAgreeWithWinding(sphere));
    for (size_t v = 0; v < sphere.positions.size(); ++v) {
        EXPECT_NEAR(glm::length(sphere.positions[v] - centre), radius, 1e-6f);
        EXPECT_NEAR(glm::length(sphere.positions[v] - (centre + radius * sphere.normals[v])), 0.0f, 1e-6f);
    }
    // An inscribed polyhedron: slightly less than the sphere (0.2% at this tessellation).
    const double exact = 4.0 / 3.0 * std::numbers::pi * std::pow(double(radius), 3);
    const double volume = signedVolume(sphere);
    EXPECT_LT(volume, exact);
    EXPECT_GT(volume, 0.997 * exact);
}

}  // namespace
}  // namespace phantom::scene
