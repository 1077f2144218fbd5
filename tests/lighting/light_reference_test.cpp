// The lighting reference (engine/reference/light_reference.h) against closed forms: a point light
// over a plane seen from straight above, a box's shadow under a light above it, a spot's cone, and
// the composite formulas.
#include "engine/reference/light_reference.h"

#include <gtest/gtest.h>

#include <cmath>

namespace phantom::reference {
namespace {

scene::Mesh plane(float e) {
    scene::Mesh mesh;
    mesh.positions = {{-e, 0, -e}, {e, 0, -e}, {e, 0, e}, {-e, 0, e}};
    mesh.normals.assign(4, glm::vec3(0, 1, 0));
    mesh.indices = {0, 2, 1, 0, 3, 2};
    return mesh;
}

scene::Mesh square(float y, float e) {
    scene::Mesh mesh = plane(e);
    for (glm::vec3& p : mesh.positions) p.y = y;
    return mesh;
}

lighting::GpuLight pointAt(const glm::vec3& p, float intensity) {
    lighting::GpuLight light{};
    light.position = glm::vec4(p, 1.0f);
    light.color = glm::vec4(glm::vec3(intensity), 0.0f);
    light.cone.z = float(lighting::LightType::Point);
    return light;
}

// Looking straight down from (0, height, 0): camera x = world x, camera y = world z.
PinholeView downView(double height, uint32_t size) {
    PinholeView view{100.0, 100.0, (size - 1) / 2.0, (size - 1) / 2.0, size, size, glm::dmat4(1.0)};
    glm::dmat4 m(0.0);
    m[0][0] = 1.0;   // x -> x
    m[2][1] = 1.0;   // z -> y (down in the image)
    m[1][2] = -1.0;  // -y -> forward
    m[3] = glm::dvec4(0.0, 0.0, height, 1.0);
    view.cameraFromWorld = m;
    return view;
}

TEST(LightReference, PointLightOverAPlaneIsIntensityTimesHeightOverDistanceCubed) {
    const scene::Mesh floor = plane(5.0f);
    LightingScene scene;
    scene.surfaces = {{&floor, true, glm::dvec3(1.0)}};
    scene.lights = {pointAt({0.5f, 2.0f, 0.0f}, 3.0f)};
    const PinholeView view = downView(4.0, 33);
    const ReferenceLighting lit = referenceLighting(scene, view);
    for (uint32_t px : {0u, 16u, 30u}) {
        const size_t i = size_t{16} * 33 + px;
        ASSERT_EQ(lit.kind[i], SurfaceKind::Phantom);
        const double x = (px - 16.0) / 100.0 * 4.0;  // the ray meets the floor at depth 4
        const double d2 = (x - 0.5) * (x - 0.5) + 4.0;
        EXPECT_NEAR(lit.phantomLight[i].x, 3.0 * 2.0 / std::pow(d2, 1.5), 1e-5) << px;
    }
}

TEST(LightReference, ABoxAboveTheFloorShadowsTheFloorUnderIt) {
    const scene::Mesh floor = plane(5.0f);
    const scene::Mesh lid = square(1.0f, 0.5f);
    LightingScene scene;
    scene.surfaces = {{&floor, true, glm::dvec3(1.0)}, {&lid, false, glm::dvec3(0.5)}};
    scene.lights = {pointAt({0.0f, 3.0f, 0.0f}, 1.0f)};
    scene.objectAmbient = glm::dvec3(0.1);
    const PinholeView view = downView(4.0, 65);
    const ReferenceLighting lit = referenceLighting(scene, view);
    // The lid covers |x| <= 0.5 at depth 3: pixel offsets up to 16.7 see it.
    const size_t centre = size_t{32} * 65 + 32;
    EXPECT_EQ(lit.kind[centre], SurfaceKind::Object);
    EXPECT_NEAR(lit.objectColor[centre].x, 0.5 * (0.1 + 1.0 / 4.0), 1e-6);  // lit from 2 m above
    // Pixel offset 18 meets the floor at x = 0.72, in the lid's shadow (which reaches x = 0.75).
    const size_t shadowed = size_t{32} * 65 + 32 + 18;
    EXPECT_EQ(lit.kind[shadowed], SurfaceKind::Phantom);
    EXPECT_EQ(lit.phantomLight[shadowed].x, 0.0);
    EXPECT_TRUE(lit.anyShadow[shadowed]);
    const size_t open = size_t{32} * 65 + 32 + 24;  // x = 0.96: lit
    EXPECT_GT(lit.phantomLight[open].x, 0.0);
    EXPECT_FALSE(lit.anyShadow[open]);
    // Without shadows the light reaches it.
    scene.shadowed = {false};
    EXPECT_GT(referenceLighting(scene, view).phantomLight[shadowed].x, 0.0);
}

TEST(LightReference, SpotConeAndDirectionalIrradiance) {
    lighting::GpuLight spot = pointAt({0, 1, 0}, 2.0f);
    spot.direction = {0, -1, 0, 0};
    spot.cone = {std::cos(0.1f), std::cos(0.5f), float(lighting::LightType::Spot), 0.0f};
    EXPECT_NEAR(referenceIrradiance(spot, {0, 0, 0}, {0, 1, 0}).x, 2.0, 1e-6);
    const double angle = 0.3, t = (std::cos(angle) - std::cos(0.5)) / (std::cos(0.1) - std::cos(0.5));
    const glm::dvec3 p(std::tan(angle), 0, 0);
    const double d2 = 1.0 + p.x * p.x;
    EXPECT_NEAR(referenceIrradiance(spot, p, {0, 1, 0}).x, 2.0 * t * t * (3 - 2 * t) / d2 / std::sqrt(d2), 1e-5);
    lighting::GpuLight sun{};
    sun.direction = glm::vec4(0.0f, -std::sqrt(0.5f), -std::sqrt(0.5f), 0.0f);
    sun.color = {1.0f, 1.0f, 1.0f, 0.0f};
    sun.cone.z = float(lighting::LightType::Directional);
    EXPECT_NEAR(referenceIrradiance(sun, {9, 9, 9}, {0, 1, 0}).x, std::sqrt(0.5), 1e-6);
}

TEST(LightReference, CompositeFormulas) {
    ReferenceLighting lit;
    lit.kind = {SurfaceKind::Phantom, SurfaceKind::Phantom, SurfaceKind::None, SurfaceKind::Object};
    lit.phantomLight = {glm::dvec3(0.5), glm::dvec3(3.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    lit.objectColor = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.25)};
    const std::vector<glm::dvec3> d(4, glm::dvec3(0.4));
    const auto bright = referenceComposite(lit, d, CompositeKind::Brighten, 0.0);
    EXPECT_DOUBLE_EQ(bright[0].x, 0.6);
    EXPECT_DOUBLE_EQ(bright[1].x, 0.8);  // S clamped to 1
    EXPECT_DOUBLE_EQ(bright[2].x, 0.4);
    EXPECT_DOUBLE_EQ(bright[3].x, 0.25);
    const auto dark = referenceComposite(lit, d, CompositeKind::DarkenRestore, 0.1);
    EXPECT_NEAR(dark[0].x, 0.4 * (0.1 + 0.9 * 0.5), 1e-12);
    EXPECT_NEAR(dark[1].x, 0.4, 1e-12);  // fully lit: restored
    EXPECT_NEAR(dark[2].x, 0.04, 1e-12);
    EXPECT_THROW(referenceComposite(lit, {glm::dvec3(0.0)}, CompositeKind::Brighten, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace phantom::reference
