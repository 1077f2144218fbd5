#include "passes/shadow_silhouette.h"

#include "engine/graph/execute.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace phantom::passes {

using namespace phantom::graph;

namespace {

struct Push {
    glm::mat4 worldFromModel;
    glm::vec4 light;
    uint32_t triangleCount;
    uint32_t edgeCount;
    uint32_t caps;
    uint32_t capacity;
};

constexpr uint32_t kWorkgroupSize = 64;  // shadow_silhouette.comp's local_size_x

void checkArrays(const OccluderArrays& arrays, const std::string& name) {
    const std::string what = "shadow occluder '" + name + "': ";
    if (arrays.indices.empty() || arrays.indices.size() % 3 != 0) {
        throw std::invalid_argument(what + "needs a whole number of triangles, at least one (" +
                                    std::to_string(arrays.indices.size()) + " indices)");
    }
    for (uint32_t index : arrays.indices) {
        if (index >= arrays.positions.size()) {
            throw std::invalid_argument(what + "index " + std::to_string(index) + " is past its " +
                                        std::to_string(arrays.positions.size()) + " positions");
        }
    }
    const size_t triangles = arrays.indices.size() / 3;
    for (const glm::uvec4& edge : arrays.edges) {
        if (edge.x >= arrays.positions.size() || edge.y >= arrays.positions.size() ||
            size_t{edge.z} + edge.w > arrays.edgeFaces.size()) {
            throw std::invalid_argument(what + "an edge names a vertex or faces out of range");
        }
    }
    for (uint32_t face : arrays.edgeFaces) {
        if (face >= triangles) throw std::invalid_argument(what + "an edge's face " + std::to_string(face) + " is past its triangles");
    }
}

}  // namespace

ShadowOccluder::ShadowOccluder(const vk::Context& context, const OccluderArrays& arrays, const std::string& name)
    : name_(name) {
    checkArrays(arrays, name);
    triangleCount_ = static_cast<uint32_t>(arrays.indices.size() / 3);
    edgeCount_ = static_cast<uint32_t>(arrays.edges.size());
    edgeFaceCount_ = static_cast<uint32_t>(arrays.edgeFaces.size());

    // Each section starts at the storage-buffer offset alignment, so one buffer serves four bindings.
    const VkDeviceSize align = std::max<VkDeviceSize>(context.properties().limits.minStorageBufferOffsetAlignment, 16);
    VkDeviceSize end = 0;
    auto place = [&](Section& section, size_t bytes) {
        section.offset = (end + align - 1) / align * align;
        section.size = std::max<VkDeviceSize>(bytes, 16);  // an empty binding still needs a range
        end = section.offset + section.size;
    };
    place(positions, arrays.positions.size_bytes());
    place(indices, arrays.indices.size_bytes());
    place(edges, arrays.edges.size_bytes());
    place(edgeFaces, arrays.edgeFaces.size_bytes());
    buffer_ = vk::Buffer(context, {end, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}}, name);
    auto* bytes = static_cast<std::byte*>(buffer_.mapped());
    std::memcpy(bytes + positions.offset, arrays.positions.data(), arrays.positions.size_bytes());
    std::memcpy(bytes + indices.offset, arrays.indices.data(), arrays.indices.size_bytes());
    if (!arrays.edges.empty()) std::memcpy(bytes + edges.offset, arrays.edges.data(), arrays.edges.size_bytes());
    if (!arrays.edgeFaces.empty()) {
        std::memcpy(bytes + edgeFaces.offset, arrays.edgeFaces.data(), arrays.edgeFaces.size_bytes());
    }
}

ShadowSilhouettePass::ShadowSilhouettePass(const vk::Context& context)
    : maxStorageVertices_(context.properties().limits.maxStorageBufferRange / sizeof(glm::vec4)),
      resetLayout_(context, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}}, 0, 0,
                   "draw_indirect_reset.layout"),
      reset_(context, resetLayout_, "draw_indirect_reset.comp", "draw_indirect_reset"),
      layout_(context, std::vector<vk::Binding>(6, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}),
              sizeof(Push), VK_SHADER_STAGE_COMPUTE_BIT, "shadow_silhouette.layout"),
      pipeline_(context, layout_, "shadow_silhouette.comp", "shadow_silhouette") {}

uint64_t ShadowSilhouettePass::volumeCapacity(const ShadowOccluder& occluder) const {
    return std::min(occluder.maxVolumeVertices(), maxStorageVertices_);
}

ShadowVolume ShadowSilhouettePass::add(GraphBuilder& graph, const std::string& name, BufferRef occluderBuffer,
                                       const ShadowOccluder& occluder, const ShadowLight& light,
                                       const glm::mat4& worldFromModel, bool caps) {
    validateShadowLight(light, name);
    ShadowVolume volume;
    graph.addPass("shadow_volume_reset." + name, QueueClass::Compute, true, [&](PassBuilder& pass) {
        volume.drawCommand = pass.write(pass.createBuffer("shadow_volume_draw." + name, 4 * sizeof(uint32_t)),
                                        Access::StorageWriteCompute);
        return [this, command = volume.drawCommand](PassContext& ctx) {
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, reset_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(command))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, resetLayout_);
            vkCmdDispatch(ctx.cmd, 1, 1, 1);
        };
    });
    graph.addPass("shadow_silhouette." + name, QueueClass::Compute, true, [&](PassBuilder& pass) {
        pass.read(occluderBuffer, Access::StorageReadCompute);
        const uint64_t capacity = volumeCapacity(occluder);
        const VkDeviceSize bytes = capacity * sizeof(glm::vec4);
        volume.vertices = pass.write(pass.createBuffer("shadow_volume." + name, bytes), Access::StorageWriteCompute);
        volume.drawCommand = pass.write(volume.drawCommand, Access::StorageReadWriteCompute);
        const Push push{worldFromModel, homogeneousLight(light), occluder.triangleCount(), occluder.edgeCount(),
                        caps ? 1u : 0u, static_cast<uint32_t>(capacity)};
        const uint32_t threads = occluder.triangleCount() + occluder.edgeCount();
        return [this, &occluder, input = occluderBuffer, vertices = volume.vertices,
                command = volume.drawCommand, push, threads](PassContext& ctx) {
            const VkBuffer source = ctx.buffer(input);
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.handle());
            vk::DescriptorPush()
                .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, source, occluder.positions.offset, occluder.positions.size)
                .buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, source, occluder.indices.offset, occluder.indices.size)
                .buffer(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, source, occluder.edges.offset, occluder.edges.size)
                .buffer(3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, source, occluder.edgeFaces.offset, occluder.edgeFaces.size)
                .buffer(4, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(vertices))
                .buffer(5, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, ctx.buffer(command))
                .push(*ctx.context, ctx.cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_);
            vkCmdPushConstants(ctx.cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
            vkCmdDispatch(ctx.cmd, (threads + kWorkgroupSize - 1) / kWorkgroupSize, 1, 1);
        };
    });
    return volume;
}

}  // namespace phantom::passes
