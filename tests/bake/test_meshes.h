// Meshes built in code for the bake tests: a UV sphere with exact radial normals and a flat grid.
#pragma once

#include "engine/scene/mesh.h"

#include <cmath>
#include <numbers>

namespace phantom::testing {

inline scene::Mesh makeSphere(glm::vec3 center, float radius, int rings, int segments) {
    scene::Mesh mesh;
    mesh.source = "sphere";
    for (int i = 0; i <= rings; ++i) {
        const double theta = std::numbers::pi * i / rings;
        for (int j = 0; j < segments; ++j) {
            const double phi = 2 * std::numbers::pi * j / segments;
            const glm::vec3 n(static_cast<float>(std::sin(theta) * std::cos(phi)), static_cast<float>(std::cos(theta)),
                              static_cast<float>(std::sin(theta) * std::sin(phi)));
            mesh.positions.push_back(center + radius * n);
            mesh.normals.push_back(n);
        }
    }
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            const auto a = static_cast<uint32_t>(i * segments + j), b = static_cast<uint32_t>(i * segments + (j + 1) % segments);
            const auto c = a + static_cast<uint32_t>(segments), d = b + static_cast<uint32_t>(segments);
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});  // outward winding
        }
    }
    return mesh;
}

// A square grid in the plane y = height, normals +y, n x n quads over [-half, half]^2.
inline scene::Mesh makeGrid(float half, int n, float height) {
    scene::Mesh mesh;
    mesh.source = "grid";
    for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
            const float step = 2 * half / static_cast<float>(n);
            mesh.positions.emplace_back(-half + step * static_cast<float>(j), height, -half + step * static_cast<float>(i));
            mesh.normals.emplace_back(0.0f, 1.0f, 0.0f);
        }
    }
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            const auto a = static_cast<uint32_t>(i * (n + 1) + j), b = a + 1, c = a + static_cast<uint32_t>(n + 1), d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
    }
    return mesh;
}

inline scene::Mesh scaled(scene::Mesh mesh, float factor) {
    for (glm::vec3& p : mesh.positions) p *= factor;
    return mesh;
}

}  // namespace phantom::testing
