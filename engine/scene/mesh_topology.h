// Edge adjacency and closedness of a triangle mesh: what the shadow-volume silhouettes and caps
// need, and the report of how far a real scan is from closed (edges used by one triangle are
// boundary, by more than two non-manifold).
#pragma once

#include "engine/scene/mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace phantom::scene {

struct Edge {
    uint32_t a = 0, b = 0;            // vertex indices, a < b
    std::vector<uint32_t> triangles;  // the triangles that use it
};

struct Topology {
    std::vector<Edge> edges;
    std::vector<std::array<uint32_t, 3>> triangleEdges;  // per triangle, its edges (indices into `edges`)
    size_t boundaryEdges = 0;     // used by one triangle
    size_t nonManifoldEdges = 0;  // used by more than two
    bool closed() const { return boundaryEdges == 0 && nonManifoldEdges == 0; }
};

Topology buildTopology(const Mesh& mesh);

// Unit tangents perpendicular to each normal (the mesh has no texture coordinates to follow): the
// normal's cross product with the axis it is least aligned with. Zero where the normal is zero.
std::vector<glm::vec3> tangents(const Mesh& mesh);

}  // namespace phantom::scene
