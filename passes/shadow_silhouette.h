// Stencil shadow volumes, step 3 of the paper's virtual-shadow sequence (ARCHITECTURE §2): the
// volume geometry of one (light, occluder) pair, built on the async compute lane from the
// occluder's edge adjacency (Everitt & Kilgard 2002: extrusion to infinity with w = 0, caps for
// z-fail). shaders/shadow_silhouette.comp explains why the counts stay right for open meshes.
//   reads:  the occluder's triangles and edges (one imported storage buffer, ShadowOccluder)
//   writes: the volume's vertices (transient, homogeneous world positions) and its
//           VkDrawIndirectCommand (transient, vertex count from an atomic counter)
//   records: a one-thread reset of the draw command, then one dispatch over triangles and edges
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"
#include "engine/vk/resources.h"
#include "passes/shadow_light.h"

#include <glm/glm.hpp>

#include <span>
#include <string>

namespace phantom::passes {

// An occluder's arrays as engine/scene/shadow_caster.h builds them: vec4 positions (w = 1), three
// indices per triangle, edges (a, b, first face, face count) over a flat list of their faces.
struct OccluderArrays {
    std::span<const glm::vec4> positions;
    std::span<const uint32_t> indices;
    std::span<const glm::uvec4> edges;
    std::span<const uint32_t> edgeFaces;
};

// The arrays uploaded once into one host-visible storage buffer, one aligned section each.
class ShadowOccluder {
public:
    // Throws std::invalid_argument naming the occluder when an index or a face is out of range or
    // there is no triangle.
    ShadowOccluder(const vk::Context& context, const OccluderArrays& arrays, const std::string& name);

    const vk::Buffer& buffer() const { return buffer_; }
    const std::string& name() const { return name_; }
    uint32_t triangleCount() const { return triangleCount_; }
    uint32_t edgeCount() const { return edgeCount_; }
    // The worst case: every triangle capped and every face of every edge extruded.
    uint64_t maxVolumeVertices() const { return 6 * uint64_t{triangleCount_} + 6 * uint64_t{edgeFaceCount_}; }

    struct Section {
        VkDeviceSize offset = 0, size = 0;
    };
    Section positions, indices, edges, edgeFaces;

private:
    vk::Buffer buffer_;
    std::string name_;
    uint32_t triangleCount_ = 0, edgeCount_ = 0, edgeFaceCount_ = 0;
};

// What the stencil pass draws: vertices and the indirect command that counts them.
struct ShadowVolume {
    graph::BufferRef vertices;
    graph::BufferRef drawCommand;
};

class ShadowSilhouettePass {
public:
    explicit ShadowSilhouettePass(const vk::Context& context);

    // `occluderBuffer`: the occluder's buffer imported into `graph` (usage storage); `occluder` is
    // read while frames are recorded, so it must outlive the graph. Caps are written only for
    // z-fail. Throws std::invalid_argument for a non-finite light.
    // The volume buffer holds the worst case, or as many vertices as one storage buffer binding may
    // (maxStorageBufferRange) when that is less; geometry past it is dropped, never written out of
    // bounds (a real silhouette is far smaller than the worst case).
    ShadowVolume add(graph::GraphBuilder& graph, const std::string& name, graph::BufferRef occluderBuffer,
                     const ShadowOccluder& occluder, const ShadowLight& light, const glm::mat4& worldFromModel,
                     bool caps);

    uint64_t volumeCapacity(const ShadowOccluder& occluder) const;

private:
    uint64_t maxStorageVertices_ = 0;
    vk::PipelineLayout resetLayout_;
    vk::Pipeline reset_;
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
