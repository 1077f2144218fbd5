// Real-on-virtual shadows (issue 4, point 7): a phantom box (a real object) stands between a point
// light and a virtual floor; the phantom's volumes are in the stencil, so the floor's lit colour,
// C = base (ambient + sum E visibility), is dark where the Embree reference says, to 1 sRGB level.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

namespace phantom::conformance {

CaseResult runPhantomShadowOnVirtualObject(vk::Context& context) {
    LightingCaseScene scene;
    scene.phantoms = {flatBoxMesh({-0.35f, 0.3f, -0.35f}, {0.35f, 0.9f, 0.35f})};
    scene.objects = {{floorMesh(3.0f), {0.6f, 0.7f, 0.5f}}};
    scene.lights = {pointLight({0.5f, 2.4f, 0.3f}, {3.0f, 3.0f, 3.0f})};
    scene.camera.eye = {0.0, 2.4, 3.0};
    scene.camera.target = {0.0, 0.3, 0.0};
    return lightingResult(scene, renderLighting(context, scene), false, true);
}

}  // namespace phantom::conformance
