// What the virtual-lighting cases share (issue 4): a scene of phantoms and virtual objects in world
// space (y up) under GpuLights, a real camera image behind it (tests/data/calib/left01.jpg at the
// view's size, linear, half float), the GPU frame through passes/mixed_reality_lighting (with S and
// the object colour written too, for the finiteness check), and the comparison of its sRGB output
// with engine/reference/light_reference after sRGB encoding.
#pragma once

#include "apps/phantom-conformance/conformance_case.h"
#include "apps/phantom-conformance/shadow_scene.h"
#include "engine/scene/mesh.h"
#include "passes/light_types.h"
#include "passes/real_composite.h"

#include <glm/glm.hpp>

#include <limits>
#include <string>
#include <vector>

namespace phantom::conformance {

struct LightingObject {
    scene::Mesh mesh;  // world space, with normals
    glm::vec3 baseColor{1.0f};
};

struct LightingCaseScene {
    std::vector<scene::Mesh> phantoms;  // world space, with normals
    std::vector<LightingObject> objects;
    std::vector<passes::GpuLight> lights;
    ShadowCamera camera;
    passes::RealCompositeMode mode;
    glm::vec3 objectAmbient{0.05f};
    size_t shadowBudget = std::numeric_limits<size_t>::max();
};

using scene::flatBoxMesh;  // four vertices and one normal per face, wound outwards

passes::GpuLight pointLight(const glm::vec3& position, const glm::vec3& intensity, float range = 0.0f);
passes::GpuLight spotLight(const glm::vec3& position, const glm::vec3& target, const glm::vec3& intensity,
                           float innerDegrees, float outerDegrees);

struct LightingRun {
    std::vector<uint8_t> rgba;          // the sRGB8 frame
    std::vector<uint16_t> phantomLight; // S, RGBA16F bits
    std::vector<uint16_t> objectColor;  // RGBA16F bits
    std::vector<glm::dvec3> camera;     // D as uploaded (half values, decoded)
    std::vector<bool> shadowed;
    std::vector<bool> culled;  // not in the shading pass's light list
    std::vector<std::string> casterReports;  // per occluder (objects, then phantoms)
};

// Every phantom and object is an occluder.
LightingRun renderLighting(vk::Context& context, const LightingCaseScene& scene);

struct LightingComparison {
    size_t pixels = 0, phantomPixels = 0, objectPixels = 0;
    size_t shadowedPhantom = 0, shadowedObject = 0;  // non-edge pixels some shadowed light misses
    size_t edgeExcluded = 0;    // differing by more than the tolerance, on a reference edge
    size_t nonFinite = 0;       // NaN or infinite values in S or the object colour
    int maxLevels = 0;          // largest difference in 8-bit sRGB levels off the edges
    int maxLevelsFromCamera = 0;  // the same between the frame and sRGB(D), off virtual objects and edges
    std::string describe() const;
};

LightingComparison compareLighting(const LightingCaseScene& scene, const LightingRun& run);

// Passes when max error <= 1 level off the edges, no non-finite value, and the scene has the
// shadowed pixels the case is about (`needPhantomShadow`, `needObjectShadow`).
CaseResult lightingResult(const LightingCaseScene& scene, const LightingRun& run, bool needPhantomShadow,
                          bool needObjectShadow);

// The case of issue 9 (case_light_64_shadowed_8.cpp), declared here beside the scene it uses.
CaseResult runSixtyFourLightsEightShadowed(vk::Context& context);

// The default lighting scene: a phantom plane (a real table), a virtual box on it, a flashlight and a point light.
LightingCaseScene phantomPlaneScene();

}  // namespace phantom::conformance
