// Stencil shadow volumes (issue 4): a box over a floor under a point light, seen from outside every
// volume, so z-pass must be chosen; its mask matches the Embree reference except on shadow edges.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowBoxPointLightZPass(vk::Context& context) {
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.5f})};
    scene.camera.eye = {2.5, 3.0, 4.0};
    scene.camera.target = {0.0, 0.5, 0.0};
    scene.lights = {{passes::ShadowLight::Kind::Point, {1.0f, 3.5f, 0.6f}, 0.0f}};
    return shadowMaskResult(scene, renderShadowMasks(context, scene), passes::StencilMode::ZPass);
}

}  // namespace phantom::conformance
