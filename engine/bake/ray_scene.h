// Embree 3 scenes of triangle meshes, for visibility (occlusion) and first hits.
#pragma once

#include "engine/scene/mesh.h"

#include <embree3/rtcore.h>
#include <glm/common.hpp>

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace phantom::bake {

struct Hit {
    uint32_t mesh = 0;      // index in the order meshes were given
    uint32_t triangle = 0;
    float u = 0, v = 0;     // barycentrics of vertices 1 and 2
    float distance = 0;
};

class RayScene {
public:
    explicit RayScene(const std::vector<const scene::Mesh*>& meshes);
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    bool occluded(const glm::vec3& origin, const glm::vec3& direction, float near, float far) const;
    // Occlusion of rays that share `origin` (the samples of one vertex), traced as packets of
    // `width` rays (0: the widest this CPU traces natively) in the order given, so callers order
    // the directions to keep each packet coherent. The same rays as occluded(), in fewer traversals.
    void occludedFrom(const glm::vec3& origin, std::span<const glm::vec3> directions, float near, float far,
                      std::span<uint8_t> blocked, unsigned width = 0) const;
    // The same, handed to Embree as one stream (rtcOccluded1M, incoherent), which sorts the rays
    // by octant and traces each octant's rays in batches, one traversal per batch that keeps a mask
    // of the rays still live: the bake's way, faster than packets of 16 for shadow rays that share
    // an origin (docs/benchmarks.md). The same rays are blocked as by occluded().
    void occludedStream(const glm::vec3& origin, std::span<const glm::vec3> directions, float near, float far,
                        std::span<uint8_t> blocked) const;
    // The packet widths (1, 4, 8, 16) that Embree traces natively on this CPU, narrowest first.
    const std::vector<unsigned>& packetWidths() const { return packetWidths_; }
    std::optional<Hit> intersect(const glm::vec3& origin, const glm::vec3& direction, float near) const;
    // First hits of rays that share `origin`, traced as packets of the widest native width in the
    // order given (coherent when the directions are): the same hits as intersect() one by one.
    void intersectFrom(const glm::vec3& origin, std::span<const glm::vec3> directions, float near,
                       std::span<std::optional<Hit>> hits) const;
    // The diagonal of the bounding box of every mesh: the scale that ray offsets follow.
    float sceneScale() const { return scale_; }

private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    float scale_ = 1.0f;
    std::vector<unsigned> packetWidths_{1};
};

}  // namespace phantom::bake
