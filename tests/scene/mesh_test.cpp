// Meshes from files against the published facts of ../shared/data/MANIFEST.md (vertex and
// triangle counts after welding, and the open and non-manifold edges of each real model), and a
// glTF written by hand from the specification.
#include "engine/scene/mesh_topology.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

namespace phantom::scene {
namespace {

const std::filesystem::path kMeshes = PHANTOM_TEST_DATA "/meshes";

// Boundary edges of an OBJ's faces counted independently of assimp: a plain parse of the v and f
// lines, optionally with vertices at identical positions merged first.
size_t objBoundaryEdges(const std::filesystem::path& path, bool mergeIdenticalPositions) {
    std::ifstream in(path);
    std::vector<std::array<float, 3>> positions;
    std::vector<uint32_t> remap;
    std::map<std::array<float, 3>, uint32_t> first;
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string tag;
        words >> tag;
        if (tag == "v") {
            std::array<float, 3> p{};
            words >> p[0] >> p[1] >> p[2];
            const auto index = static_cast<uint32_t>(positions.size());
            positions.push_back(p);
            remap.push_back(mergeIdenticalPositions ? first.emplace(p, index).first->second : index);
        } else if (tag == "f") {
            std::vector<uint32_t> face;
            for (std::string vertex; words >> vertex;) face.push_back(remap[std::stoul(vertex.substr(0, vertex.find('/'))) - 1]);
            for (size_t k = 0; k < face.size(); ++k) {
                ++edges[std::minmax(face[k], face[(k + 1) % face.size()])];
            }
        }
    }
    size_t boundary = 0;
    for (const auto& [edge, count] : edges) boundary += count == 1 ? 1 : 0;
    return boundary;
}

TEST(MeshTopology, RealModelsReportTheirOpenAndNonManifoldEdges) {
    struct Model {
        const char* file;
        size_t vertices, triangles, boundary, nonManifold;
    };
    // MANIFEST.md: res4 453 v / 948 f, 26 / 70; probulator bunny 2503 v / 4968 f, 42 / 0.
    for (const Model& model : {Model{"stanford_bun_zipper_res4.ply", 453, 948, 26, 70},
                               Model{"probulator_bunny.obj", 2503, 4968, 42, 0}}) {
        MeshReport report;
        const Mesh mesh = loadMesh(kMeshes / model.file, &report);
        const Topology topology = buildTopology(mesh);
        EXPECT_EQ(mesh.positions.size(), model.vertices) << model.file;
        EXPECT_EQ(mesh.triangleCount(), model.triangles) << model.file;
        EXPECT_EQ(topology.boundaryEdges, model.boundary) << model.file;
        EXPECT_EQ(topology.nonManifoldEdges, model.nonManifold) << model.file;
        EXPECT_FALSE(topology.closed());
    }
}

TEST(MeshTopology, WeldingTheTeapotsSeamsLeavesOnlyItsRealRimsOpen) {
    // MANIFEST.md counts 1036 boundary edges on the file's 3644 vertices, which repeat along the
    // patch seams; welded, only the real rims stay open.
    const std::filesystem::path teapot = kMeshes / "utah_teapot.obj";
    ASSERT_EQ(objBoundaryEdges(teapot, false), 1036u);
    const Mesh mesh = loadMesh(teapot);
    const Topology topology = buildTopology(mesh);
    std::printf("utah_teapot.obj welded: %zu vertices, %zu boundary edges\n", mesh.positions.size(), topology.boundaryEdges);
    EXPECT_EQ(mesh.triangleCount(), 6320u);
    EXPECT_LT(mesh.positions.size(), 3644u);
    EXPECT_EQ(topology.boundaryEdges, objBoundaryEdges(teapot, true));
    EXPECT_EQ(topology.nonManifoldEdges, 0u);
}

TEST(MeshTopology, AClosedTetrahedronHasSixEdgesEachWithTwoTriangles) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    mesh.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    computeNormals(mesh);
    const Topology topology = buildTopology(mesh);
    EXPECT_EQ(topology.edges.size(), 6u);
    EXPECT_TRUE(topology.closed());
    for (const Edge& e : topology.edges) EXPECT_EQ(e.triangles.size(), 2u);
    for (const glm::vec3& t : tangents(mesh)) {
        EXPECT_NEAR(std::sqrt(t.x * t.x + t.y * t.y + t.z * t.z), 1.0f, 1e-6f);
    }
    const std::vector<glm::vec3> ts = tangents(mesh);
    for (size_t v = 0; v < ts.size(); ++v) {
        const glm::vec3 n = mesh.normals[v];
        EXPECT_NEAR(ts[v].x * n.x + ts[v].y * n.y + ts[v].z * n.z, 0.0f, 1e-6f);
    }
}

}  // namespace
}  // namespace phantom::scene

namespace phantom::scene {
namespace {

std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = (uint32_t{bytes[i]} << 16) | (i + 1 < bytes.size() ? uint32_t{bytes[i + 1]} << 8 : 0u) |
                           (i + 2 < bytes.size() ? bytes[i + 2] : 0u);
        out += digits[(n >> 18) & 63];
        out += digits[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
}

// A glTF 2.0 file written here by hand from the specification (a square of two indexed triangles in
// an embedded buffer), read through the importer: its four corners and two triangles come back.
TEST(MeshFormats, GltfSquareReadsBackItsCornersAndTriangles) {
    const std::vector<float> corners = {0, 0, 0, 2, 0, 0, 2, 1, 0, 0, 1, 0};
    const std::vector<uint16_t> indices = {0, 1, 2, 0, 2, 3};
    std::vector<uint8_t> bytes(corners.size() * 4 + indices.size() * 2);
    std::memcpy(bytes.data(), corners.data(), corners.size() * 4);
    std::memcpy(bytes.data() + corners.size() * 4, indices.data(), indices.size() * 2);
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "phantom_square.gltf";
    std::ofstream(path) << R"({"asset": {"version": "2.0"},
      "buffers": [{"byteLength": )" << bytes.size() << R"(, "uri": "data:application/octet-stream;base64,)" << base64(bytes) << R"("}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [2, 1, 0]},
                    {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
    const Mesh mesh = loadMesh(path);
    std::filesystem::remove(path);
    ASSERT_EQ(mesh.positions.size(), 4u);
    EXPECT_EQ(mesh.triangleCount(), 2u);
    float area = 0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::vec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                        c = mesh.positions[mesh.indices[3 * t + 2]];
        area += 0.5f * glm::length(glm::cross(b - a, c - a));
    }
    EXPECT_FLOAT_EQ(area, 2.0f);
    for (const glm::vec3& p : mesh.positions) {
        EXPECT_TRUE((p.x == 0 || p.x == 2) && (p.y == 0 || p.y == 1) && p.z == 0) << p.x << " " << p.y << " " << p.z;
    }
}

}  // namespace
}  // namespace phantom::scene
