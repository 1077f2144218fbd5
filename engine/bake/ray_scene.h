// Embree 3 scenes of triangle meshes, for visibility (occlusion) and first hits.
#pragma once

#include "engine/scene/mesh.h"

#include <embree3/rtcore.h>
#include <glm/common.hpp>

#include <glm/vec3.hpp>

#include <optional>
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
    std::optional<Hit> intersect(const glm::vec3& origin, const glm::vec3& direction, float near) const;
    // The diagonal of the bounding box of every mesh: the scale that ray offsets follow.
    float sceneScale() const { return scale_; }

private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    float scale_ = 1.0f;
};

}  // namespace phantom::bake
