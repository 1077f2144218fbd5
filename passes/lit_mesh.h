// What the lighting passes (lit_surfaces, mixed_reality_lighting) draw: a mesh with world-space
// lighting inputs, and how lit_surface.vert/.frag receive one.
#pragma once

#include "passes/draw_mesh.h"
#include "engine/vk/pipelines.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace phantom::passes {

// Vertices: interleaved vec3 position and vec3 normal (model space, 24 bytes each).
struct LitVertex {
    glm::vec3 position;
    glm::vec3 normal;
};
static_assert(sizeof(LitVertex) == 24, "lit_surface.vert's vertex input");

struct LitMesh {
    graph::BufferRef vertices;
    std::optional<graph::BufferRef> indices;
    uint32_t vertexCount = 0;
    uint32_t indexCount = 0;
    glm::mat4 worldFromModel{1.0f};
    glm::vec3 baseColor{1.0f};  // albedo of a virtual object; phantoms ignore it
    // A virtual object whose environment light (its SH transfer under the probe) is already drawn
    // into the camera image D: the shading pass adds the virtual lights to D there, instead of
    // replacing D with baseColor times the constant ambient. Phantoms ignore it.
    bool environmentInCamera = false;
};

// lit_surface.vert's push block; the view's clip-from-world comes from the camera state.
struct LitSurfacePush {
    glm::vec4 worldFromModelRows[3];
    glm::vec4 material;  // w: the surface kind (kLitPhantom, or kLitFirstObject + the object's index)
};
static_assert(sizeof(LitSurfacePush) == 64, "lit_surface push block");

// The surface kind lit_surface.frag stores in the position's w (0 where nothing was drawn); the
// shading pass finds an object's albedo by its index.
constexpr float kLitPhantom = 1.0f;
constexpr float kLitFirstObject = 2.0f;

inline void recordLitMeshes(const graph::PassContext& ctx, const vk::PipelineLayout& layout,
                            const std::vector<LitMesh>& meshes, bool phantoms) {
    for (size_t m = 0; m < meshes.size(); ++m) {
        const LitMesh& mesh = meshes[m];
        LitSurfacePush push{};
        const glm::mat4 rows = glm::transpose(mesh.worldFromModel);
        for (int r = 0; r < 3; ++r) push.worldFromModelRows[r] = rows[r];
        push.material = glm::vec4(0.0f, 0.0f, 0.0f, phantoms ? kLitPhantom : kLitFirstObject + float(m));
        vkCmdPushConstants(ctx.cmd, layout.handle(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(push), &push);
        VkBuffer buffer = ctx.buffer(mesh.vertices);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &buffer, &offset);
        if (mesh.indices) {
            vkCmdBindIndexBuffer(ctx.cmd, ctx.buffer(*mesh.indices), 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(ctx.cmd, mesh.indexCount, 1, 0, 0, 0);
        } else {
            vkCmdDraw(ctx.cmd, mesh.vertexCount, 1, 0, 0);
        }
    }
}

}  // namespace phantom::passes
