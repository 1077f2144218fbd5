// The shadow budget (issue 4): with a budget of one, the stronger of two lights at the phantoms'
// centre casts shadows and the other lights unshadowed (one stencil clear, no volume). The frame
// matches the Embree reference given the same choice, to 1 sRGB level off shadow edges.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

namespace phantom::conformance {

CaseResult runLightBudgetUnshadowed(vk::Context& context) {
    LightingCaseScene scene = phantomPlaneScene();
    scene.shadowBudget = 1;
    const LightingRun run = renderLighting(context, scene);
    CaseResult result = lightingResult(scene, run, true, false);
    // At the plane's centre the spot (luminance 4.64 over 9.48 m^2: 0.49) outweighs the point light
    // (2.54 over 5.8 m^2: 0.44).
    const bool chosen = run.shadowed == std::vector<bool>{true, false};
    result.passed = result.passed && chosen;
    result.detail += chosen ? "; the spot casts shadows, the point light does not" : "; the wrong light was chosen";
    return result;
}

}  // namespace phantom::conformance
