// Stencil shadow volumes (issue 4, point 6): the open bunny scan turned upside down, so the holes
// in its base face the light and the camera looks in through them. Light falls through the holes
// onto inner faces that face away from the light as the file winds them; only volumes that stay
// closed at the holes' boundary edges and treat every triangle as an occluder match the Embree
// reference here.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowBunnyHolesToLight(vk::Context& context) {
    scene::Mesh bunny = scene::loadMesh(caseDataDirectory() / "meshes" / "probulator_bunny.obj");
    for (glm::vec3& p : bunny.positions) p = glm::vec3(6.0f * p.x, 6.0f * (0.19f - p.y) + 0.1f, 6.0f * p.z);
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), std::move(bunny)};
    scene.camera.eye = {0.5, 2.4, 0.9};
    scene.camera.target = {-0.1, 0.9, 0.1};
    scene.lights = {{passes::ShadowLight::Kind::Point, {-0.3f, 3.0f, -0.2f}, 0.0f}};
    const ShadowMaskRun run = renderShadowMasks(context, scene);
    CaseResult result = shadowMaskResult(scene, run, std::nullopt);
    result.detail += "; " + run.casterReports[1];
    return result;
}

}  // namespace phantom::conformance
