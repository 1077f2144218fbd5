// Shadow casters from meshes: edge counts of a closed and an opened box worked out by hand, the
// real bunny's open edges from MANIFEST.md, and the skips and counts for bad geometry.
#include "engine/scene/shadow_caster.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace phantom::scene {
namespace {

Mesh unitBox() {
    Mesh mesh;
    for (int i = 0; i < 8; ++i) mesh.positions.emplace_back(i & 1 ? 1 : 0, i & 2 ? 1 : 0, i & 4 ? 1 : 0);
    const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) mesh.indices.insert(mesh.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    return mesh;
}

TEST(ShadowCaster, ClosedBoxHasEighteenEdgesOfTwoFacesEach) {
    ShadowCasterReport report;
    const auto caster = buildShadowCaster(unitBox(), &report);
    ASSERT_TRUE(caster);
    EXPECT_EQ(report.triangles, 12u);
    EXPECT_EQ(report.edges, 18u);  // 12 box edges and 6 face diagonals
    EXPECT_EQ(report.boundaryEdges, 0u);
    EXPECT_EQ(caster->edges.size(), 18u);
    EXPECT_EQ(caster->edgeFaces.size(), 36u);
    // Every listed face really uses its edge.
    for (const glm::uvec4& e : caster->edges) {
        EXPECT_LT(e.x, e.y);
        for (uint32_t k = 0; k < e.w; ++k) {
            const uint32_t t = caster->edgeFaces[e.z + k];
            const auto first = caster->indices.begin() + 3 * t;
            EXPECT_TRUE(std::count(first, first + 3, e.x) == 1 && std::count(first, first + 3, e.y) == 1);
        }
    }
    EXPECT_NE(report.summary("box").find("closed"), std::string::npos);
}

TEST(ShadowCaster, OpenBoxReportsItsRimAsBoundaryEdges) {
    Mesh box = unitBox();
    box.indices.resize(box.indices.size() - 6);  // remove the x = 1 face
    ShadowCasterReport report;
    ASSERT_TRUE(buildShadowCaster(box, &report));
    EXPECT_EQ(report.boundaryEdges, 4u);
    EXPECT_EQ(report.edges, 17u);
    EXPECT_NE(report.summary("open box").find("4 boundary"), std::string::npos);
}

TEST(ShadowCaster, ZeroAreaTrianglesAreSkippedAndCounted) {
    Mesh box = unitBox();
    box.indices.insert(box.indices.end(), {0, 0, 1, 0, 1, 3});  // a repeated vertex, then a real (13th) triangle
    box.positions.emplace_back(2, 0, 0);
    box.indices.insert(box.indices.end(), {0, 1, 8});  // collinear along x
    ShadowCasterReport report;
    const auto caster = buildShadowCaster(box, &report);
    ASSERT_TRUE(caster);
    EXPECT_EQ(report.zeroAreaTriangles, 2u);
    EXPECT_EQ(report.triangles, 13u);
    EXPECT_EQ(caster->indices.size(), 39u);
}

TEST(ShadowCaster, AMeshWithNoAreaIsSkippedWithAReport) {
    Mesh flat;
    flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    flat.indices = {0, 1, 2};
    ShadowCasterReport report;
    EXPECT_FALSE(buildShadowCaster(flat, &report));
    EXPECT_TRUE(report.skipped);
    EXPECT_NE(report.summary("flat").find("skipped"), std::string::npos);
    EXPECT_FALSE(buildShadowCaster(Mesh{}, &report));
    EXPECT_TRUE(report.skipped);
}

TEST(ShadowCaster, RealBunnyKeepsItsFortyTwoOpenEdges) {
    ShadowCasterReport report;
    const auto caster = buildShadowCaster(loadMesh(PHANTOM_TEST_DATA "/meshes/probulator_bunny.obj"), &report);
    ASSERT_TRUE(caster);
    EXPECT_EQ(report.triangles + report.zeroAreaTriangles, 4968u);  // MANIFEST.md: 4968 f
    EXPECT_EQ(report.boundaryEdges, 42u);                            // MANIFEST.md: 42 / 0
    EXPECT_EQ(report.nonManifoldEdges, 0u);
}

}  // namespace
}  // namespace phantom::scene
