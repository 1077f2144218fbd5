// Per light and frame, the CPU decisions of the stencil shadow volumes (issue 4, points 4 and 5):
// z-pass or z-fail, and the scissor rectangle the light's range allows. Pure functions, no Vulkan.
//
// z-pass counts volume faces in front of the visible surface and is exact only while no volume
// reaches the part of the near plane the camera sees; z-fail counts the faces behind it and is always
// exact but needs capped volumes and more fill. A near-plane point is in a volume exactly when its
// segment to the light crosses an occluder, and those segments fill the occlusion pyramid (the near
// rectangle joined to the light; for a directional light, the rectangle swept towards it). So: z-fail
// when the pyramid may touch an occluder's bounds, z-pass when a separating plane proves it cannot.
#pragma once

#include "passes/shadow_light.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <vector>

namespace phantom::passes {

enum class StencilMode { ZPass, ZFail };

// The camera as OpenCV calibrates it: pixel centres at integer coordinates, camera frame x right,
// y down, z forward; `nearPlane` as given to the projection.
struct ShadowView {
    double fx = 0, fy = 0, cx = 0, cy = 0;
    uint32_t width = 0, height = 0;
    double nearPlane = 0.01;
    glm::dmat4 cameraFromWorld{1.0};
};

struct WorldBounds {
    glm::dvec3 lo{0.0}, hi{0.0};
};

// The world positions of the near rectangle's corners, in order around it.
inline std::array<glm::dvec3, 4> nearRectangle(const ShadowView& view) {
    const glm::dmat4 worldFromCamera = glm::inverse(view.cameraFromWorld);
    const double u[2] = {-0.5, view.width - 0.5}, v[2] = {-0.5, view.height - 0.5};
    const int order[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    std::array<glm::dvec3, 4> corners;
    for (int k = 0; k < 4; ++k) {
        const glm::dvec3 camera{(u[order[k][0]] - view.cx) / view.fx * view.nearPlane,
                                (v[order[k][1]] - view.cy) / view.fy * view.nearPlane, view.nearPlane};
        corners[size_t(k)] = glm::dvec3(worldFromCamera * glm::dvec4(camera, 1.0));
    }
    return corners;
}

// False only when a plane separates the occlusion pyramid from the box (faces of either: the
// separating-axis test without the edge-edge axes, so it errs towards "may intersect").
inline bool occlusionPyramidMayTouch(const ShadowView& view, const ShadowLight& light, const WorldBounds& box) {
    const std::array<glm::dvec3, 4> rect = nearRectangle(view);
    const bool directional = light.kind == ShadowLight::Kind::Directional;
    const glm::dvec3 towardsLight = directional ? -glm::normalize(glm::dvec3(light.vector)) : glm::dvec3(0.0);
    const glm::dvec3 apex = glm::dvec3(light.vector);
    const double size = glm::length(rect[2] - rect[0]);
    const glm::dvec3 rectCentre = (rect[0] + rect[1] + rect[2] + rect[3]) / 4.0;
    const glm::dvec3 inside = directional ? rectCentre + size * towardsLight : (4.0 * rectCentre + apex) / 5.0;

    std::vector<std::pair<glm::dvec3, glm::dvec3>> planes;  // (point, normal)
    planes.emplace_back(rect[0], glm::cross(rect[1] - rect[0], rect[3] - rect[0]));
    for (size_t k = 0; k < 4; ++k) {
        const glm::dvec3 a = rect[k], b = rect[(k + 1) % 4];
        planes.emplace_back(a, directional ? glm::cross(b - a, towardsLight) : glm::cross(b - a, apex - a));
    }
    for (auto& [point, normal] : planes) {
        const double length = glm::length(normal);
        if (!(length > 1e-12 * size * std::max(size, 1.0))) return true;  // the light lies in the rectangle's plane
        normal /= length;
        if (glm::dot(inside - point, normal) > 0) normal = -normal;
        double nearest = 0.0;  // the box corner furthest into the pyramid's side of the plane
        for (int axis = 0; axis < 3; ++axis) nearest += normal[axis] * (normal[axis] > 0 ? box.lo[axis] : box.hi[axis]);
        if (nearest - glm::dot(point, normal) > 0) return false;
    }
    for (int axis = 0; axis < 3; ++axis) {
        double lo = rect[0][axis], hi = rect[0][axis];
        for (const glm::dvec3& c : rect) lo = std::min(lo, c[axis]), hi = std::max(hi, c[axis]);
        if (directional) {
            if (towardsLight[axis] > 0) hi = INFINITY;
            if (towardsLight[axis] < 0) lo = -INFINITY;
        } else {
            lo = std::min(lo, apex[axis]);
            hi = std::max(hi, apex[axis]);
        }
        if (lo > box.hi[axis] || hi < box.lo[axis]) return false;
    }
    return true;
}

// Throws std::invalid_argument for a non-finite light.
inline StencilMode chooseStencilMode(const ShadowView& view, const ShadowLight& light,
                                     std::span<const WorldBounds> occluders,
                                     std::optional<StencilMode> forced = std::nullopt) {
    validateShadowLight(light, "shadow volume");
    if (forced) return *forced;
    for (const WorldBounds& box : occluders) {
        if (occlusionPyramidMayTouch(view, light, box)) return StencilMode::ZFail;
    }
    return StencilMode::ZPass;
}

struct PixelRect {
    int32_t x = 0, y = 0;
    uint32_t width = 0, height = 0;
    bool empty() const { return width == 0 || height == 0; }
};

// The framebuffer rectangle that holds every pixel the light's range sphere covers: the projected
// corners of the sphere's camera-space bounding box. The whole view when the light is unbounded or
// the sphere reaches the near plane; empty when it lies wholly behind the camera or off screen.
inline PixelRect lightScissor(const ShadowView& view, const ShadowLight& light) {
    const PixelRect full{0, 0, view.width, view.height};
    if (light.kind == ShadowLight::Kind::Directional || light.range <= 0.0f) return full;
    const glm::dvec3 centre = glm::dvec3(view.cameraFromWorld * glm::dvec4(glm::dvec3(light.vector), 1.0));
    const double r = light.range;
    if (centre.z + r <= view.nearPlane) return {};
    if (centre.z - r <= view.nearPlane) return full;
    double xLo = INFINITY, xHi = -INFINITY, yLo = INFINITY, yHi = -INFINITY;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p = centre + r * glm::dvec3(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
        const double u = view.fx * p.x / p.z + view.cx + 0.5, v = view.fy * p.y / p.z + view.cy + 0.5;
        xLo = std::min(xLo, u), xHi = std::max(xHi, u), yLo = std::min(yLo, v), yHi = std::max(yHi, v);
    }
    const double x0 = std::clamp(std::floor(xLo), 0.0, double(view.width));
    const double x1 = std::clamp(std::ceil(xHi), 0.0, double(view.width));
    const double y0 = std::clamp(std::floor(yLo), 0.0, double(view.height));
    const double y1 = std::clamp(std::ceil(yHi), 0.0, double(view.height));
    if (x1 <= x0 || y1 <= y0) return {};
    return {int32_t(x0), int32_t(y0), uint32_t(x1 - x0), uint32_t(y1 - y0)};
}

// Several views drawn by one multiview pass (stereo) share its stencil pipeline and its scissor: the
// light takes z-fail when any view needs it, and the union of the views' scissors.
inline StencilMode chooseStencilModeOverViews(std::span<const ShadowView> views, const ShadowLight& light,
                                              std::span<const WorldBounds> occluders,
                                              std::optional<StencilMode> forced = std::nullopt) {
    StencilMode mode = StencilMode::ZPass;
    for (const ShadowView& view : views) {
        if (chooseStencilMode(view, light, occluders, forced) == StencilMode::ZFail) mode = StencilMode::ZFail;
    }
    return mode;
}

// The smallest rectangle holding both (an empty one holds nothing).
inline PixelRect unionOf(const PixelRect& a, const PixelRect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    const int32_t x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
    const int64_t x1 = std::max(int64_t{a.x} + a.width, int64_t{b.x} + b.width);
    const int64_t y1 = std::max(int64_t{a.y} + a.height, int64_t{b.y} + b.height);
    return {x0, y0, uint32_t(x1 - x0), uint32_t(y1 - y0)};
}

inline PixelRect lightScissorOverViews(std::span<const ShadowView> views, const ShadowLight& light) {
    PixelRect rect;
    for (const ShadowView& view : views) rect = unionOf(rect, lightScissor(view, light));
    return rect;
}

}  // namespace phantom::passes
