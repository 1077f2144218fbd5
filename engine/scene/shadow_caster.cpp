#include "engine/scene/shadow_caster.h"

#include "engine/scene/mesh_topology.h"

#include <glm/glm.hpp>

namespace phantom::scene {

std::string ShadowCasterReport::summary(const std::string& name) const {
    if (skipped) {
        return "shadow caster '" + name + "': skipped, no triangle with an area (" + std::to_string(zeroAreaTriangles) +
               " zero-area)";
    }
    return "shadow caster '" + name + "': " + std::to_string(triangles) + " triangles (" +
           std::to_string(zeroAreaTriangles) + " zero-area skipped), " + std::to_string(edges) + " edges, " +
           std::to_string(boundaryEdges) + " boundary and " + std::to_string(nonManifoldEdges) +
           " non-manifold: " +
           (boundaryEdges + nonManifoldEdges == 0 ? "closed"
                                                  : "open, counted per triangle so the volumes stay closed");
}

std::optional<ShadowCaster> buildShadowCaster(const Mesh& mesh, ShadowCasterReport* report) {
    ShadowCasterReport local;
    ShadowCasterReport& r = report ? *report : local;
    r = {};

    Mesh kept;
    kept.positions = mesh.positions;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3 p0 = mesh.positions[mesh.indices[3 * t]];
        const glm::dvec3 p1 = mesh.positions[mesh.indices[3 * t + 1]];
        const glm::dvec3 p2 = mesh.positions[mesh.indices[3 * t + 2]];
        if (glm::cross(p1 - p0, p2 - p0) == glm::dvec3(0.0)) {
            ++r.zeroAreaTriangles;
            continue;
        }
        kept.indices.insert(kept.indices.end(), mesh.indices.begin() + std::ptrdiff_t(3 * t),
                            mesh.indices.begin() + std::ptrdiff_t(3 * t + 3));
    }
    r.triangles = kept.triangleCount();
    if (r.triangles == 0) {
        r.skipped = true;
        return std::nullopt;
    }

    const Topology topology = buildTopology(kept);
    r.edges = topology.edges.size();
    r.boundaryEdges = topology.boundaryEdges;
    r.nonManifoldEdges = topology.nonManifoldEdges;

    ShadowCaster caster;
    caster.positions.reserve(kept.positions.size());
    for (const glm::vec3& p : kept.positions) caster.positions.emplace_back(p, 1.0f);
    caster.indices = std::move(kept.indices);
    caster.edges.reserve(topology.edges.size());
    for (const Edge& edge : topology.edges) {
        caster.edges.emplace_back(edge.a, edge.b, static_cast<uint32_t>(caster.edgeFaces.size()),
                                  static_cast<uint32_t>(edge.triangles.size()));
        caster.edgeFaces.insert(caster.edgeFaces.end(), edge.triangles.begin(), edge.triangles.end());
    }
    return caster;
}

}  // namespace phantom::scene
