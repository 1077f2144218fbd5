#version 460
// Resets a VkDrawIndirectCommand before a pass appends vertices to it with an atomic counter.
layout(local_size_x = 1) in;
layout(set = 0, binding = 0, std430) writeonly buffer Draw {
    uint vertexCount;
    uint instanceCount;
    uint firstVertex;
    uint firstInstance;
} draw;

void main() {
    draw.vertexCount = 0u;
    draw.instanceCount = 1u;
    draw.firstVertex = 0u;
    draw.firstInstance = 0u;
}
