// Darken/restore at its extreme F = 1 (issue 4, point 3): nothing real changes, every pixel without
// a virtual object is the camera pixel D, whatever S is. Checked against the reference composite and
// directly against sRGB(D) off the virtual box.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

namespace phantom::conformance {

CaseResult runLightOnPhantomPlaneDarkenF1(vk::Context& context) {
    LightingCaseScene scene = phantomPlaneScene();
    scene.mode = {passes::RealCompositeMode::Kind::DarkenRestore, 1.0f};
    const LightingRun run = renderLighting(context, scene);
    CaseResult result = lightingResult(scene, run, true, false);
    const LightingComparison c = compareLighting(scene, run);
    result.passed = result.passed && c.maxLevelsFromCamera <= 1;
    result.detail += "; against sRGB(D) off the box: max " + std::to_string(c.maxLevelsFromCamera) + " levels";
    return result;
}

}  // namespace phantom::conformance
