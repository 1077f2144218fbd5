// Stencil shadow volumes (issue 4, point 7): two point lights whose box shadows overlap on the
// floor; the stencil is cleared and counted per light, and each light's mask matches its own
// Embree reference.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"

namespace phantom::conformance {

CaseResult runShadowTwoLights(vk::Context& context) {
    ShadowScene scene;
    scene.meshes = {floorMesh(6.0f), boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.5f})};
    scene.camera.eye = {2.5, 3.0, 4.0};
    scene.camera.target = {0.0, 0.5, 0.0};
    scene.lights = {{passes::ShadowLight::Kind::Point, {1.5f, 3.5f, 0.7f}, 0.0f},
                    {passes::ShadowLight::Kind::Point, {-1.2f, 3.0f, 1.0f}, 0.0f}};
    return shadowMaskResult(scene, renderShadowMasks(context, scene), passes::StencilMode::ZPass);
}

}  // namespace phantom::conformance
