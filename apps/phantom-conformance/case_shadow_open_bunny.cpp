// Stencil shadow volumes (issue 4, point 6): the real bunny scan, open (42 boundary edges), as the
// occluder over a floor under a point light. Its volumes stay closed because every triangle bounds
// its own and boundary edges always extrude; the mask matches the Embree reference, which lets
// light through nothing but the holes themselves.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowOpenBunny(vk::Context& context) {
    scene::Mesh bunny = scene::loadMesh(caseDataDirectory() / "meshes" / "probulator_bunny.obj");
    for (glm::vec3& p : bunny.positions) p = 6.0f * p + glm::vec3(0.0f, -0.1f, 0.0f);
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), std::move(bunny)};
    scene.camera.eye = {1.6, 1.6, 2.2};
    scene.camera.target = {0.0, 0.4, 0.0};
    scene.lights = {{passes::ShadowLight::Kind::Point, {-1.2f, 3.0f, 0.8f}, 0.0f}};
    const ShadowMaskRun run = renderShadowMasks(context, scene);
    CaseResult result = shadowMaskResult(scene, run, std::nullopt);
    result.detail += "; " + run.casterReports[1];
    return result;
}

}  // namespace phantom::conformance
