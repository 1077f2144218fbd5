// Virtual lights, bad input (issue 4): a light with a NaN position and a spot whose inner cone is
// not inside its outer cone are rejected with the light's name before any GPU work; an empty
// occluder is rejected by name; a virtual box holding zero-area triangles and an all-degenerate
// mesh are reported, and the frame they are drawn in holds no NaN and matches the reference.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/lighting_scene.h"
#include "engine/graph/builder.h"
#include "passes/mixed_reality_lighting.h"
#include "passes/shadow_silhouette.h"

#include <limits>

namespace phantom::conformance {

namespace {

template <typename Call>
std::string errorOf(Call&& call) {
    try {
        call();
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    return {};
}

bool mentions(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace

CaseResult runLightingBadInput(vk::Context& context) {
    passes::MixedRealityLighting lighting(context, depthStencilFormat(context), VK_FORMAT_R8G8B8A8_SRGB);
    const auto addWith = [&](const passes::GpuLight& light) {
        return errorOf([&] {
            graph::GraphBuilder graph;
            passes::MixedRealityFrame frame;
            frame.lights = {pointLight({0, 2, 0}, glm::vec3(1.0f)), light};
            frame.view = shadowView(ShadowCamera{});
            lighting.add(graph, frame);
        });
    };
    const std::string nan =
        addWith(pointLight({0.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f}, glm::vec3(1.0f)));
    const std::string cone = addWith(spotLight({0, 2, 0}, {0, 0, 0}, glm::vec3(1.0f), 30.0f, 30.0f));
    const std::string empty = errorOf([&] { passes::ShadowOccluder(context, {}, "empty_occluder"); });

    LightingCaseScene scene = phantomPlaneScene();
    scene::Mesh& box = scene.objects[0].mesh;
    box.indices.insert(box.indices.end(), {0, 0, 1, 2, 2, 2});
    scene::Mesh degenerate;
    degenerate.positions = {{0, 2, 0}, {1, 2, 0}, {2, 2, 0}};
    degenerate.normals.assign(3, glm::vec3(0.0f));
    degenerate.indices = {0, 1, 2};
    scene.objects.push_back({std::move(degenerate), glm::vec3(1.0f)});
    const LightingRun run = renderLighting(context, scene);
    CaseResult result = lightingResult(scene, run, true, false);

    const bool named = mentions(nan, "light 1") && mentions(nan, "position is not finite") && mentions(cone, "light 1") &&
                       mentions(cone, "inner cone angle") && mentions(empty, "empty_occluder");
    const bool reported = mentions(run.casterReports[0], "2 zero-area skipped") &&
                          mentions(run.casterReports[1], "skipped, no triangle");
    result.passed = result.passed && named && reported;
    result.detail += "; errors: \"" + nan + "\", \"" + cone + "\", \"" + empty + "\"; " + run.casterReports[0] + "; " +
                     run.casterReports[1];
    return result;
}

}  // namespace phantom::conformance
