#include "engine/reference/shadow_reference.h"

#include "engine/bake/ray_scene.h"

#include <glm/glm.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace phantom::reference {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void validate(const std::vector<const scene::Mesh*>& meshes, const PinholeView& view, const ReferenceLight& light) {
    if (meshes.empty()) throw std::invalid_argument("shadow reference: no meshes");
    if (view.width == 0 || view.height == 0) throw std::invalid_argument("shadow reference: the image is empty");
    if (!(view.fx > 0) || !(view.fy > 0)) throw std::invalid_argument("shadow reference: focal lengths must be positive");
    if (!finite(light.vector)) throw std::invalid_argument("shadow reference: the light's position or direction is not finite");
    if (light.directional && glm::length(light.vector) == 0.0) {
        throw std::invalid_argument("shadow reference: the directional light's direction is zero");
    }
}

glm::dvec3 geometricNormal(const scene::Mesh& mesh, uint32_t triangle) {
    const glm::dvec3 p0 = mesh.positions[mesh.indices[3 * triangle]];
    const glm::dvec3 p1 = mesh.positions[mesh.indices[3 * triangle + 1]];
    const glm::dvec3 p2 = mesh.positions[mesh.indices[3 * triangle + 2]];
    return glm::normalize(glm::cross(p1 - p0, p2 - p0));
}

}  // namespace

ReferenceShadowMask referenceShadowMask(const std::vector<const scene::Mesh*>& meshes, const PinholeView& view,
                                        const ReferenceLight& light) {
    validate(meshes, view, light);
    const bake::RayScene scene(meshes);
    // Off-surface start of the shadow ray: far above float round-off at the scene's scale, far
    // below any feature the tests resolve.
    const double offset = 1e-4 * scene.sceneScale();

    const glm::dmat4 worldFromCamera = glm::inverse(view.cameraFromWorld);
    const glm::dvec3 eye = glm::dvec3(worldFromCamera[3]);
    const glm::dmat3 rotation(worldFromCamera);

    ReferenceShadowMask mask;
    mask.width = view.width;
    mask.height = view.height;
    const size_t pixels = size_t{view.width} * view.height;
    mask.state.assign(pixels, PixelState::NoSurface);
    mask.hitMesh.assign(pixels, ~0u);
    mask.hitTriangle.assign(pixels, ~0u);
    for (uint32_t y = 0; y < view.height; ++y) {
        for (uint32_t x = 0; x < view.width; ++x) {
            const glm::dvec3 cameraRay{(x - view.cx) / view.fx, (y - view.cy) / view.fy, 1.0};
            const glm::dvec3 direction = glm::normalize(rotation * cameraRay);
            const auto hit = scene.intersect(glm::vec3(eye), glm::vec3(direction), 0.0f);
            if (!hit) continue;
            const size_t i = size_t{y} * view.width + x;
            mask.hitMesh[i] = hit->mesh;
            mask.hitTriangle[i] = hit->triangle;

            const glm::dvec3 point = eye + double(hit->distance) * direction;
            glm::dvec3 normal = geometricNormal(*meshes[hit->mesh], hit->triangle);
            if (glm::dot(normal, direction) > 0) normal = -normal;
            const glm::dvec3 toLight = light.directional ? -light.vector : light.vector - point;
            const double lightDistance = light.directional ? std::numeric_limits<double>::infinity() : glm::length(toLight);
            if (!(glm::dot(normal, toLight) > 0)) {
                mask.state[i] = PixelState::Shadowed;
                continue;
            }
            const glm::dvec3 origin = point + offset * normal;
            const bool blocked = scene.occluded(glm::vec3(origin), glm::vec3(glm::normalize(toLight)), 0.0f,
                                                static_cast<float>(lightDistance));
            mask.state[i] = blocked ? PixelState::Shadowed : PixelState::Lit;
        }
    }
    return mask;
}

std::vector<uint8_t> shadowEdgePixels(const ReferenceShadowMask& mask) {
    const auto w = static_cast<int>(mask.width), h = static_cast<int>(mask.height);
    std::vector<uint8_t> edge(mask.state.size(), 0);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * mask.width + size_t(x);
            for (int dy = -1; dy <= 1 && !edge[i]; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    const size_t n = size_t(ny) * mask.width + size_t(nx);
                    if (mask.state[n] != mask.state[i] || mask.hitMesh[n] != mask.hitMesh[i]) {
                        edge[i] = 1;
                        break;
                    }
                }
            }
        }
    }
    return edge;
}

}  // namespace phantom::reference
