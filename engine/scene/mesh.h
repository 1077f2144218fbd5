// Triangle meshes from files (OBJ, PLY, glTF and the rest assimp reads): welded, triangulated,
// with smooth vertex normals where the file has none. Degenerate triangles and vertices whose
// normal cannot be defined are counted and reported, never turned into NaN.
#pragma once

#include <glm/vec3.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace phantom::scene {

class MeshError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Mesh {
    std::string source;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // unit length, or zero where undefined (see MeshReport)
    std::vector<uint32_t> indices;   // three per triangle
    size_t triangleCount() const { return indices.size() / 3; }
};

struct MeshReport {
    size_t degenerateTriangles = 0;  // zero area: kept (they cast nothing) but counted
    size_t zeroNormals = 0;          // vertices only on degenerate triangles, or with cancelling normals
};

// Throws MeshError naming the file and the problem (missing, a directory, unreadable, a PLY header
// whose counts the file cannot hold, an index past the vertices, no triangles, a non-finite position).
Mesh loadMesh(const std::filesystem::path& path, MeshReport* report = nullptr);

// Recomputes area-weighted vertex normals and fills the report (used by loadMesh, and for meshes
// built in code).
void computeNormals(Mesh& mesh, MeshReport* report = nullptr);

// A 64-bit FNV-1a hash of the positions and indices: ties a bake file to the mesh it was made for.
uint64_t geometryHash(const Mesh& mesh);

}  // namespace phantom::scene
