#include "engine/scene/shapes.h"

#include <cmath>
#include <numbers>

namespace phantom::scene {

Mesh floorMesh(float halfExtent) {
    Mesh mesh;
    const float e = halfExtent;
    mesh.positions = {{-e, 0, -e}, {e, 0, -e}, {e, 0, e}, {-e, 0, e}};
    mesh.normals.assign(4, glm::vec3(0, 1, 0));
    mesh.indices = {0, 2, 1, 0, 3, 2};
    return mesh;
}

Mesh boxMesh(const glm::vec3& lo, const glm::vec3& hi) {
    Mesh mesh;
    for (int i = 0; i < 8; ++i) mesh.positions.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) mesh.indices.insert(mesh.indices.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    return mesh;
}

Mesh flatBoxMesh(const glm::vec3& lo, const glm::vec3& hi) {
    Mesh mesh;
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = 0; side < 2; ++side) {
            glm::vec3 normal(0.0f);
            normal[axis] = side ? 1.0f : -1.0f;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const auto base = static_cast<uint32_t>(mesh.positions.size());
            for (int corner = 0; corner < 4; ++corner) {
                glm::vec3 p;
                p[axis] = side ? hi[axis] : lo[axis];
                p[u] = (corner == 1 || corner == 2) ? hi[u] : lo[u];
                p[v] = corner >= 2 ? hi[v] : lo[v];
                mesh.positions.push_back(p);
                mesh.normals.push_back(normal);
            }
            // (u, v) runs counter-clockwise seen from +axis; the minus side turns the other way.
            if (side) mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
            else mesh.indices.insert(mesh.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
        }
    }
    return mesh;
}

Mesh uvSphere(const glm::vec3& centre, float radius, int rings, int segments) {
    Mesh mesh;
    const auto addVertex = [&](const glm::vec3& normal) {
        mesh.positions.push_back(centre + radius * normal);
        mesh.normals.push_back(normal);
    };
    addVertex({0.0f, 1.0f, 0.0f});
    for (int r = 1; r < rings; ++r) {
        const double theta = std::numbers::pi * r / rings;
        for (int s = 0; s < segments; ++s) {
            const double phi = 2 * std::numbers::pi * s / segments;
            addVertex({float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)), float(std::sin(theta) * std::sin(phi))});
        }
    }
    addVertex({0.0f, -1.0f, 0.0f});
    const auto ring = [&](int r, int s) { return uint32_t(1 + (r - 1) * segments + (s % segments)); };
    const auto bottom = uint32_t(mesh.positions.size() - 1);
    for (int s = 0; s < segments; ++s) {
        mesh.indices.insert(mesh.indices.end(), {0u, ring(1, s + 1), ring(1, s)});
        mesh.indices.insert(mesh.indices.end(), {bottom, ring(rings - 1, s), ring(rings - 1, s + 1)});
        for (int r = 1; r < rings - 1; ++r) {
            mesh.indices.insert(mesh.indices.end(), {ring(r, s), ring(r, s + 1), ring(r + 1, s + 1)});
            mesh.indices.insert(mesh.indices.end(), {ring(r, s), ring(r + 1, s + 1), ring(r + 1, s)});
        }
    }
    return mesh;
}

}  // namespace phantom::scene
