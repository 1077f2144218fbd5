// Binds a mesh's vertex buffer (and index buffer, if any) and draws it: shared by the passes that
// draw baked meshes.
#pragma once

#include "engine/graph/builder.h"
#include "engine/graph/execute.h"

#include <optional>

namespace phantom::passes {

// A colour target and the depth buffer it is tested against, after a pass wrote both.
struct ColorDepth {
    graph::ImageRef color;
    graph::ImageRef depth;
};

inline void drawMesh(const graph::PassContext& ctx, graph::BufferRef positions,
                     const std::optional<graph::BufferRef>& indices, uint32_t vertexCount, uint32_t indexCount) {
    VkBuffer buffer = ctx.buffer(positions);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &buffer, &offset);
    if (indices) {
        vkCmdBindIndexBuffer(ctx.cmd, ctx.buffer(*indices), 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(ctx.cmd, indexCount, 1, 0, 0, 0);
    } else {
        vkCmdDraw(ctx.cmd, vertexCount, 1, 0, 0);
    }
}

}  // namespace phantom::passes
