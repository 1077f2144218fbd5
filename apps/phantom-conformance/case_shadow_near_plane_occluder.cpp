// Stencil shadow volumes (issue 4): the camera stands beside a box that reaches behind its near
// plane, inside the box's shadow; z-fail must be chosen (with its far caps at w = 0) and the mask
// match the Embree reference.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowOccluderBehindNearPlane(vk::Context& context) {
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.5f})};
    scene.camera.eye = {0.6, 1.0, -0.3};
    scene.camera.target = {0.2, 0.0, 1.5};
    scene.lights = {{passes::ShadowLight::Kind::Point, {-1.0f, 3.0f, 0.2f}, 0.0f}};
    return shadowMaskResult(scene, renderShadowMasks(context, scene), passes::StencilMode::ZFail);
}

}  // namespace phantom::conformance
