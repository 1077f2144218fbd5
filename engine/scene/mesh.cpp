#include "engine/scene/mesh.h"

#include "engine/scene/gltf_data_uris.h"
#include "engine/scene/ply_bounds.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstring>

namespace phantom::scene {
namespace {

// A face without indices (a damaged face list the importer read as count 0): the importer's
// steps count it as a polygon and then abort on an assertion in the triangulation (found by
// tests/fuzz).
void checkNoEmptyFaces(const aiScene& scene, const std::filesystem::path& path) {
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& part = *scene.mMeshes[m];
        for (unsigned f = 0; f < part.mNumFaces; ++f) {
            if (part.mFaces[f].mNumIndices == 0) {
                throw MeshError("mesh '" + path.string() + "': face " + std::to_string(f) +
                                (scene.mNumMeshes > 1 ? " of part " + std::to_string(m) : std::string()) +
                                " has no vertex indices (a damaged or cut-off face list)");
            }
        }
    }
}

}  // namespace

Mesh loadMesh(const std::filesystem::path& path, MeshReport* report) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw MeshError("mesh '" + path.string() + "' is a directory, not a mesh file");
    if (!std::filesystem::exists(path, error)) throw MeshError("cannot open mesh '" + path.string() + "': it does not exist");
    checkPlyCounts(path);
    checkGltfDataUris(path);
    Assimp::Importer importer;
    // The importer's own validation runs before its other steps: an index past the vertices is
    // refused there instead of crashing the triangulation. A face without indices passes it, so
    // the steps run only after checkNoEmptyFaces.
    const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
        throw MeshError("cannot load mesh '" + path.string() + "': " + importer.GetErrorString());
    }
    checkNoEmptyFaces(*scene, path);
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                         aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene) throw MeshError("cannot load mesh '" + path.string() + "': " + importer.GetErrorString());
    Mesh mesh;
    mesh.source = path.string();
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* part = scene->mMeshes[m];
        if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        const auto base = static_cast<uint32_t>(mesh.positions.size());
        for (unsigned v = 0; v < part->mNumVertices; ++v) {
            const aiVector3D& p = part->mVertices[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                throw MeshError("mesh '" + path.string() + "' has a non-finite position at vertex " + std::to_string(base + v));
            }
            mesh.positions.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < part->mNumFaces; ++f) {
            const aiFace& face = part->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
        }
    }
    if (mesh.indices.empty()) throw MeshError("mesh '" + path.string() + "' has no triangles");
    computeNormals(mesh, report);
    return mesh;
}

void computeNormals(Mesh& mesh, MeshReport* report) {
    MeshReport local;
    std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
            c(mesh.positions[mesh.indices[t + 2]]);
        const glm::dvec3 e1 = b - a, e2 = c - a;
        const glm::dvec3 n{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
        const double twiceArea = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
        const double scale = std::max({std::abs(e1.x), std::abs(e1.y), std::abs(e1.z), std::abs(e2.x), std::abs(e2.y),
                                       std::abs(e2.z), 1e-300});
        if (twiceArea <= 1e-12 * scale * scale) {
            ++local.degenerateTriangles;
            continue;
        }
        for (int k = 0; k < 3; ++k) sums[mesh.indices[t + k]] += n;  // area weighted
    }
    mesh.normals.resize(mesh.positions.size());
    for (size_t v = 0; v < sums.size(); ++v) {
        const double length = std::sqrt(sums[v].x * sums[v].x + sums[v].y * sums[v].y + sums[v].z * sums[v].z);
        if (length > 0 && std::isfinite(length)) {
            mesh.normals[v] = glm::vec3(sums[v] / length);
        } else {
            mesh.normals[v] = glm::vec3(0.0f);
            ++local.zeroNormals;
        }
    }
    if (report) *report = local;
}

uint64_t geometryHash(const Mesh& mesh) {
    uint64_t hash = 0xcbf29ce484222325ull;
    auto feed = [&](const void* data, size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 0x100000001b3ull;
    };
    feed(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
    feed(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    return hash;
}

}  // namespace phantom::scene
