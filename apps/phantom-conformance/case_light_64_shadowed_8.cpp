// 64 lights of which 8 cast shadows (issue 9, point 4): point and spot lights in rings over the
// phantom plane and its virtual box, a shadow budget of 8, so 8 lights resolve their stencil counts
// into 8 bits of the shadow mask and the shading pass lights every pixel with all 64 in one loop.
// Eight of the lights sit behind the camera with a 1.5 m range: culled on the CPU, they are not in
// the shading pass's list. The frame matches the Embree reference (every light, exact shadow rays
// for the 8 chosen ones) to 1 sRGB level off shadow edges.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"

#include <algorithm>
#include <numbers>

namespace phantom::conformance {

namespace {

std::vector<passes::GpuLight> sixtyFourLights() {
    std::vector<passes::GpuLight> lights;
    for (int l = 0; l < 64; ++l) {
        const double angle = 2.0 * std::numbers::pi * (l + 0.5) / 64.0;
        const float radius = 1.0f + 0.4f * float(l % 4), height = 1.4f + 0.3f * float(l % 3);
        const glm::vec3 position(radius * float(std::cos(angle)), height, radius * float(std::sin(angle)));
        const glm::vec3 tint(1.0f, 0.8f + 0.2f * float(l % 2), 0.7f + 0.3f * float(l % 5) / 4.0f);
        const glm::vec3 intensity = tint * float(3.0 / 64.0 * (1.0 + 0.8 * std::cos(angle)));
        if (l % 8 == 7) {
            // Behind the camera (z = 3.2, looking towards -z), its range ends before the near plane.
            lights.push_back(pointLight({position.x, 2.2f, 5.5f}, intensity, 1.5f));
        } else if (l % 8 == 3) {
            lights.push_back(spotLight(position, {0.0f, 0.0f, 0.0f}, intensity * 2.0f, 20.0f, 35.0f));
        } else {
            lights.push_back(pointLight(position, intensity, l % 2 ? 0.0f : 4.0f));
        }
    }
    return lights;
}

}  // namespace

CaseResult runSixtyFourLightsEightShadowed(vk::Context& context) {
    LightingCaseScene scene = phantomPlaneScene();
    scene.lights = sixtyFourLights();
    scene.shadowBudget = 8;
    const LightingRun run = renderLighting(context, scene);
    CaseResult result = lightingResult(scene, run, true, false);
    const auto shadowed = static_cast<size_t>(std::count(run.shadowed.begin(), run.shadowed.end(), true));
    const auto culled = static_cast<size_t>(std::count(run.culled.begin(), run.culled.end(), true));
    bool culledBehind = true;
    for (size_t l = 0; l < run.culled.size(); ++l) culledBehind = culledBehind && run.culled[l] == (l % 8 == 7);
    result.passed = result.passed && shadowed == 8 && culledBehind;
    result.detail += "; " + std::to_string(shadowed) + " lights shadowed, " + std::to_string(culled) +
                     " culled" + (culledBehind ? " (the 8 behind the camera)" : " (not the 8 behind the camera)");
    return result;
}

}  // namespace phantom::conformance
