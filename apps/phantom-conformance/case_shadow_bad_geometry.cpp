// Stencil shadow volumes (issue 4), bad input: an occluder with no triangles is rejected by name, a
// light with a NaN position is rejected by name, and a scene holding a mesh of zero-area triangles
// (skipped and reported) and a box with zero-area triangles among its own (skipped and counted)
// still renders a mask that matches the Embree reference.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/shadow_scene.h"
#include "engine/graph/builder.h"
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

}  // namespace

CaseResult runShadowBadGeometry(vk::Context& context) {
    const std::string empty = errorOf([&] { passes::ShadowOccluder(context, {}, "empty_occluder"); });
    const std::vector<glm::vec4> positions = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
    const std::vector<uint32_t> indices = {0, 1, 2};
    const passes::ShadowOccluder triangle(context, {positions, indices, {}, {}}, "one_triangle");
    passes::ShadowSilhouettePass silhouettes(context);
    graph::GraphBuilder graph;
    graph::ImportDesc storage;
    storage.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    const graph::BufferRef ref = graph.importBuffer("one_triangle", triangle.buffer().size(), storage);
    const passes::ShadowLight nanLight{passes::ShadowLight::Kind::Point,
                                       {0.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f}, 0.0f};
    const std::string nan = errorOf([&] { silhouettes.add(graph, "lamp", ref, triangle, nanLight, glm::mat4(1.0f), false); });

    ShadowScene scene;
    scene::Mesh box = boxMesh({-0.5f, 0.5f, -0.5f}, {0.5f, 1.3f, 0.5f});
    box.indices.insert(box.indices.end(), {0, 0, 1, 2, 2, 2});
    scene::Mesh degenerate;
    degenerate.positions = {{0, 2, 0}, {1, 2, 0}, {2, 2, 0}};
    degenerate.indices = {0, 1, 2};
    scene.meshes = {floorMesh(6.0f), std::move(box), std::move(degenerate)};
    scene.camera.eye = {2.5, 3.0, 4.0};
    scene.camera.target = {0.0, 0.5, 0.0};
    scene.lights = {{passes::ShadowLight::Kind::Point, {1.0f, 3.5f, 0.6f}, 0.0f}};
    const ShadowMaskRun run = renderShadowMasks(context, scene);
    CaseResult result = shadowMaskResult(scene, run, std::nullopt);

    const bool named = empty.find("empty_occluder") != std::string::npos && nan.find("lamp") != std::string::npos &&
                       nan.find("not finite") != std::string::npos;
    const bool reported = run.casterReports[1].find("2 zero-area skipped") != std::string::npos &&
                          run.casterReports[2].find("skipped, no triangle") != std::string::npos;
    result.passed = result.passed && named && reported;
    result.detail += "; errors: \"" + empty + "\", \"" + nan + "\"; " + run.casterReports[1] + "; " + run.casterReports[2];
    return result;
}

}  // namespace phantom::conformance
