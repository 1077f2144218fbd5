#include "engine/scene/mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace phantom::scene {

Topology buildTopology(const Mesh& mesh) {
    Topology topology;
    std::unordered_map<uint64_t, uint32_t> index;
    topology.triangleEdges.resize(mesh.triangleCount());
    for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
            if (a > b) std::swap(a, b);
            const uint64_t key = (uint64_t{a} << 32) | b;
            auto [it, inserted] = index.emplace(key, static_cast<uint32_t>(topology.edges.size()));
            if (inserted) topology.edges.push_back({a, b, {}});
            topology.edges[it->second].triangles.push_back(t);
            topology.triangleEdges[t][static_cast<size_t>(k)] = it->second;
        }
    }
    for (const Edge& edge : topology.edges) {
        if (edge.triangles.size() == 1) ++topology.boundaryEdges;
        if (edge.triangles.size() > 2) ++topology.nonManifoldEdges;
    }
    return topology;
}

std::vector<glm::vec3> tangents(const Mesh& mesh) {
    std::vector<glm::vec3> result(mesh.normals.size(), glm::vec3(0.0f));
    for (size_t v = 0; v < mesh.normals.size(); ++v) {
        const glm::vec3 n = mesh.normals[v];
        if (n == glm::vec3(0.0f)) continue;
        const glm::vec3 axis = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z) ? glm::vec3(1, 0, 0)
                               : std::abs(n.y) <= std::abs(n.z)                                  ? glm::vec3(0, 1, 0)
                                                                                                 : glm::vec3(0, 0, 1);
        const glm::vec3 t{n.y * axis.z - n.z * axis.y, n.z * axis.x - n.x * axis.z, n.x * axis.y - n.y * axis.x};
        result[v] = t / std::sqrt(t.x * t.x + t.y * t.y + t.z * t.z);
    }
    return result;
}

}  // namespace phantom::scene
