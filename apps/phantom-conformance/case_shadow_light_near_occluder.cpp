// Stencil shadow volumes (issue 4): a point light 15 cm above a box's top, so its volume fans out
// almost flat and covers most of the floor; matched against the Embree reference.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowLightNearOccluder(vk::Context& context) {
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.5f})};
    scene.camera.eye = {2.5, 3.0, 4.0};
    scene.camera.target = {0.0, 0.5, 0.0};
    scene.lights = {{passes::ShadowLight::Kind::Point, {0.1f, 1.45f, 0.05f}, 0.0f}};
    return shadowMaskResult(scene, renderShadowMasks(context, scene), std::nullopt);
}

}  // namespace phantom::conformance
