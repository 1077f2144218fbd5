// Two lights add (issue 4, point 7): two point lights whose box shadows overlap on a phantom plane;
// the stencil is cleared and counted per light, S is the sum of what each light gives where it is
// visible. The frame matches the Embree reference to 1 sRGB level off the shadow edges.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

namespace phantom::conformance {

CaseResult runTwoLightsAdditive(vk::Context& context) {
    LightingCaseScene scene;
    scene.phantoms = {floorMesh(3.0f)};
    scene.objects = {{flatBoxMesh({-0.3f, 0.0f, -0.3f}, {0.3f, 0.7f, 0.3f}), {0.9f, 0.9f, 0.9f}}};
    scene.lights = {pointLight({0.9f, 2.0f, 0.2f}, {1.6f, 1.2f, 0.8f}), pointLight({-0.6f, 2.2f, 0.5f}, {0.8f, 1.2f, 1.6f})};
    scene.camera.eye = {0.0, 2.4, 3.2};
    scene.camera.target = {0.0, 0.0, 0.0};
    return lightingResult(scene, renderLighting(context, scene), true, false);
}

}  // namespace phantom::conformance
