// A mesh made ready to cast stencil shadow volumes (issue 4, point 6): its triangles and edge
// adjacency as the plain arrays the GPU silhouette pass uploads (passes/shadow_silhouette.h).
//
// Open and non-manifold meshes need no repair: the silhouette pass treats every triangle as the
// near cap of its own closed volume and extrudes each edge as often as its faces fail to cancel
// there (docs/shadow-volumes.md), so an edge may have one face (boundary), two, or more. What the
// mesh is made of is reported so that a loader can say what was done.
#pragma once

#include "engine/scene/mesh.h"

#include <glm/vec4.hpp>

#include <optional>
#include <string>
#include <vector>

namespace phantom::scene {

struct ShadowCaster {
    std::vector<glm::vec4> positions;  // w = 1
    std::vector<uint32_t> indices;     // three per triangle; zero-area triangles left out
    std::vector<glm::uvec4> edges;     // vertex a < vertex b, first entry in edgeFaces, number of faces
    std::vector<uint32_t> edgeFaces;   // triangles (indices into the kept triangles) using each edge
};

struct ShadowCasterReport {
    size_t triangles = 0;          // kept
    size_t zeroAreaTriangles = 0;  // skipped: they bound no volume
    size_t edges = 0;
    size_t boundaryEdges = 0;      // one face: extruded whenever that face is
    size_t nonManifoldEdges = 0;   // more than two faces: extruded as often as they fail to cancel
    bool skipped = false;          // no triangle with an area: casts nothing
    std::string summary(const std::string& name) const;
};

// No value (and report->skipped) when the mesh has no triangle with a non-zero area.
std::optional<ShadowCaster> buildShadowCaster(const Mesh& mesh, ShadowCasterReport* report = nullptr);

}  // namespace phantom::scene
