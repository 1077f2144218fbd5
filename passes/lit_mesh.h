// What the lighting passes (phantom_light, lit_object, mixed_reality_lighting) draw: a mesh with
// world-space lighting inputs, and the pipeline state they share for shaders/lit_surface.*.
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
    graph::ResourceRef vertices;
    std::optional<graph::ResourceRef> indices;
    uint32_t vertexCount = 0;
    uint32_t indexCount = 0;
    glm::mat4 worldFromModel{1.0f};
    glm::vec3 baseColor{1.0f};  // albedo of a virtual object; phantoms ignore it
};

// lit_surface.vert's push block: 128 bytes, the most every device must allow.
struct LitSurfacePush {
    glm::mat4 clipFromModel;
    glm::vec4 worldFromModelRows[3];
    glm::vec4 material;  // ambient draw: rgb = albedo x ambient, w = -1; light draw: rgb = albedo, w = light index
};
static_assert(sizeof(LitSurfacePush) == 128, "lit_surface push block");

enum class LitDraw {
    Coverage,  // depth written (less-or-equal), colour = albedo x ambient with alpha 1
    Light,     // depth tested equal-or-less, not written; stencil count 0 only; added to the colour
};

inline vk::GraphicsPipelineDesc litSurfaceDesc(LitDraw draw, VkFormat colorFormat, VkFormat depthStencilFormat) {
    vk::GraphicsPipelineDesc desc;
    desc.vertexShader = "lit_surface.vert";
    desc.fragmentShader = "lit_surface.frag";
    desc.vertexInput = {sizeof(LitVertex), {VK_FORMAT_R32G32B32_SFLOAT, VK_FORMAT_R32G32B32_SFLOAT}};
    desc.colorFormats = {colorFormat};
    desc.depthFormat = desc.stencilFormat = depthStencilFormat;
    desc.depthTest = true;
    desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    if (draw == LitDraw::Coverage) {
        desc.depthWrite = true;
    } else {
        desc.blend = vk::GraphicsPipelineDesc::Blend::Additive;
        desc.stencilTest = true;
        desc.stencilFront = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_EQUAL, 0xff, 0, 0};
        desc.stencilBack = desc.stencilFront;
    }
    return desc;
}

// `lightIndex` < 0: the ambient draw (albedo x `ambient`); phantoms have albedo 1.
inline void recordLitMeshes(const graph::PassContext& ctx, const vk::PipelineLayout& layout,
                            const std::vector<LitMesh>& meshes, const glm::mat4& clipFromWorld, const glm::vec3& ambient,
                            int lightIndex, bool phantoms) {
    for (const LitMesh& mesh : meshes) {
        const glm::vec3 albedo = phantoms ? glm::vec3(1.0f) : mesh.baseColor;
        LitSurfacePush push{};
        push.clipFromModel = clipFromWorld * mesh.worldFromModel;
        const glm::mat4 rows = glm::transpose(mesh.worldFromModel);
        for (int r = 0; r < 3; ++r) push.worldFromModelRows[r] = rows[r];
        push.material = lightIndex < 0 ? glm::vec4(albedo * ambient, -1.0f) : glm::vec4(albedo, float(lightIndex));
        vkCmdPushConstants(ctx.cmd, layout.handle(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(push), &push);
        VkBuffer buffer = ctx.buffer(mesh.vertices.id);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &buffer, &offset);
        if (mesh.indices) {
            vkCmdBindIndexBuffer(ctx.cmd, ctx.buffer(mesh.indices->id), 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(ctx.cmd, mesh.indexCount, 1, 0, 0, 0);
        } else {
            vkCmdDraw(ctx.cmd, mesh.vertexCount, 1, 0, 0);
        }
    }
}

}  // namespace phantom::passes
