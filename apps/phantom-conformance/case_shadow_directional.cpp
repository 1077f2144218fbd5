// Stencil shadow volumes (issue 4): a directional light, whose volumes all meet at one point at
// infinity (w = 0), casting a box's shadow on a floor; matched against the Embree reference.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowDirectionalLight(vk::Context& context) {
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.5f})};
    scene.camera.eye = {2.5, 3.0, 4.0};
    scene.camera.target = {0.0, 0.5, 0.0};
    scene.lights = {{passes::ShadowLight::Kind::Directional, {0.4f, -1.0f, 0.25f}, 0.0f}};
    return shadowMaskResult(scene, renderShadowMasks(context, scene), std::nullopt);
}

}  // namespace phantom::conformance
