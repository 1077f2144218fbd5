#include "engine/reference/light_reference.h"

#include "engine/bake/ray_scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace phantom::reference {

namespace {

void validate(const LightingScene& scene, const PinholeView& view) {
    if (scene.surfaces.empty()) throw std::invalid_argument("lighting reference: no surfaces");
    if (view.width == 0 || view.height == 0) throw std::invalid_argument("lighting reference: the image is empty");
    if (!(view.fx > 0) || !(view.fy > 0)) throw std::invalid_argument("lighting reference: focal lengths must be positive");
    for (size_t i = 0; i < scene.surfaces.size(); ++i) {
        const scene::Mesh* mesh = scene.surfaces[i].mesh;
        if (!mesh || mesh->normals.size() != mesh->positions.size()) {
            throw std::invalid_argument("lighting reference: surface " + std::to_string(i) +
                                        " has no mesh or not one normal per vertex");
        }
    }
    if (!scene.shadowed.empty() && scene.shadowed.size() != scene.lights.size()) {
        throw std::invalid_argument("lighting reference: the shadowed list does not have one entry per light");
    }
}

double smoothstep(double edge0, double edge1, double x) {
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

}  // namespace

glm::dvec3 referenceIrradiance(const lighting::GpuLight& light, const glm::dvec3& point, const glm::dvec3& normal) {
    const glm::dvec3 intensity(light.color);
    const auto type = static_cast<lighting::LightType>(static_cast<uint32_t>(light.cone.z));
    if (type == lighting::LightType::Directional) {
        return intensity * std::max(0.0, -glm::dot(normal, glm::dvec3(light.direction)));
    }
    const glm::dvec3 toLight = glm::dvec3(light.position) - point;
    const double distance2 = std::max(glm::dot(toLight, toLight), 1e-8);
    const double distance = std::sqrt(distance2);
    const glm::dvec3 l = toLight / distance;
    double window = 1.0;
    if (light.color.w > 0) {
        const double q = distance / light.color.w;
        window = std::pow(std::clamp(1.0 - std::pow(q, 4.0), 0.0, 1.0), 2.0);
    }
    double falloff = std::max(0.0, glm::dot(normal, l)) / distance2 * window;
    if (type == lighting::LightType::Spot) {
        falloff *= smoothstep(light.cone.y, light.cone.x, glm::dot(-l, glm::dvec3(light.direction)));
    }
    return intensity * falloff;
}

ReferenceLighting referenceLighting(const LightingScene& scene, const PinholeView& view) {
    validate(scene, view);
    std::vector<const scene::Mesh*> meshes;
    for (const LightingSurface& surface : scene.surfaces) meshes.push_back(surface.mesh);
    const bake::RayScene rays(meshes);
    const double offset = 1e-4 * rays.sceneScale();  // as the shadow-mask reference: above round-off, below features

    const glm::dmat4 worldFromCamera = glm::inverse(view.cameraFromWorld);
    const glm::dvec3 eye = glm::dvec3(worldFromCamera[3]);
    const glm::dmat3 rotation(worldFromCamera);
    const size_t pixels = size_t{view.width} * view.height, lights = scene.lights.size();

    ReferenceLighting out;
    out.width = view.width;
    out.height = view.height;
    out.kind.assign(pixels, SurfaceKind::None);
    out.phantomLight.assign(pixels, glm::dvec3(0.0));
    out.objectColor.assign(pixels, glm::dvec3(0.0));
    out.anyShadow.assign(pixels, 0);
    std::vector<uint32_t> hitSurface(pixels, ~0u);
    std::vector<uint8_t> visible(pixels * lights, 1);
    for (uint32_t y = 0; y < view.height; ++y) {
        for (uint32_t x = 0; x < view.width; ++x) {
            const glm::dvec3 direction = glm::normalize(rotation * glm::dvec3((x - view.cx) / view.fx, (y - view.cy) / view.fy, 1.0));
            const auto hit = rays.intersect(glm::vec3(eye), glm::vec3(direction), 0.0f);
            if (!hit) continue;
            const size_t i = size_t{y} * view.width + x;
            hitSurface[i] = hit->mesh;
            const LightingSurface& surface = scene.surfaces[hit->mesh];
            const scene::Mesh& mesh = *surface.mesh;
            const uint32_t* corner = &mesh.indices[3 * size_t{hit->triangle}];
            const glm::dvec3 p0 = mesh.positions[corner[0]], p1 = mesh.positions[corner[1]], p2 = mesh.positions[corner[2]];
            const double u = hit->u, v = hit->v;
            const glm::dvec3 point = (1.0 - u - v) * p0 + u * p1 + v * p2;
            const glm::dvec3 interpolated = (1.0 - u - v) * glm::dvec3(mesh.normals[corner[0]]) +
                                            u * glm::dvec3(mesh.normals[corner[1]]) + v * glm::dvec3(mesh.normals[corner[2]]);
            const double length = glm::length(interpolated);
            const glm::dvec3 normal = length > 1e-10 ? interpolated / length : glm::dvec3(0.0);
            glm::dvec3 facing = glm::normalize(glm::cross(p1 - p0, p2 - p0));
            if (glm::dot(facing, direction) > 0) facing = -facing;

            glm::dvec3 sum(0.0);
            for (size_t l = 0; l < lights; ++l) {
                const lighting::GpuLight& light = scene.lights[l];
                const bool directional =
                    static_cast<lighting::LightType>(static_cast<uint32_t>(light.cone.z)) == lighting::LightType::Directional;
                const glm::dvec3 toLight = directional ? -glm::dvec3(light.direction) : glm::dvec3(light.position) - point;
                const bool castsShadow = scene.shadowed.empty() || scene.shadowed[l];
                bool lit = true;
                if (castsShadow) {
                    const double distance = directional ? std::numeric_limits<double>::infinity() : glm::length(toLight);
                    lit = glm::dot(facing, toLight) > 0 &&
                          !rays.occluded(glm::vec3(point + offset * facing), glm::vec3(glm::normalize(toLight)), 0.0f,
                                         static_cast<float>(distance));
                }
                visible[i * lights + l] = lit ? 1 : 0;
                out.anyShadow[i] |= lit ? 0 : 1;
                if (lit) sum += referenceIrradiance(light, point, normal);
            }
            if (surface.phantom) {
                out.kind[i] = SurfaceKind::Phantom;
                out.phantomLight[i] = sum;
            } else {
                out.kind[i] = SurfaceKind::Object;
                out.objectColor[i] = surface.baseColor * (scene.objectAmbient + sum);
            }
        }
    }
    out.edge.assign(pixels, 0);
    const auto w = static_cast<int>(view.width), h = static_cast<int>(view.height);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * view.width + size_t(x);
            for (int dy = -1; dy <= 1 && !out.edge[i]; ++dy) {
                for (int dx = -1; dx <= 1 && !out.edge[i]; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                    const size_t n = size_t(ny) * view.width + size_t(nx);
                    bool differs = hitSurface[n] != hitSurface[i];
                    for (size_t l = 0; l < lights && !differs; ++l) differs = visible[n * lights + l] != visible[i * lights + l];
                    out.edge[i] = differs ? 1 : 0;
                }
            }
        }
    }
    return out;
}

std::vector<glm::dvec3> referenceComposite(const ReferenceLighting& lighting, const std::vector<glm::dvec3>& camera,
                                           CompositeKind kind, double ambientF) {
    if (camera.size() != lighting.kind.size()) {
        throw std::invalid_argument("lighting reference: the camera image is not the view's size");
    }
    std::vector<glm::dvec3> out(camera.size());
    for (size_t i = 0; i < camera.size(); ++i) {
        const glm::dvec3 d = camera[i];
        const glm::dvec3 s = glm::clamp(lighting.phantomLight[i], 0.0, 1.0);
        switch (lighting.kind[i]) {
            case SurfaceKind::Object: out[i] = lighting.objectColor[i]; break;
            case SurfaceKind::Phantom:
                out[i] = kind == CompositeKind::Brighten ? d + d * s : d * (ambientF + (1.0 - ambientF) * s);
                break;
            case SurfaceKind::None: out[i] = kind == CompositeKind::Brighten ? d : ambientF * d; break;
        }
    }
    return out;
}

}  // namespace phantom::reference
