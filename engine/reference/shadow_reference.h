// CPU reference for the stencil shadow volumes (issue 4, point 9): the exact shadow mask of one
// camera view under one light, by Embree ray casts, independent of any rasteriser.
//
// For each pixel centre the primary ray finds the visible surface point. A point whose surface faces
// away from the light (the geometric normal turned towards the camera has no positive component
// towards the light) is shadowed by its own surface; otherwise a shadow ray, started a little off
// the surface along that normal to avoid self-hits, says whether any triangle lies before the light.
// Every triangle occludes, whichever way it is wound.
#pragma once

#include "engine/scene/mesh.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phantom::reference {

// OpenCV's pinhole model: pixel centres at integer coordinates, camera frame x right, y down,
// z forward. Pixel (x, y) of a width x height image is the ray through (x, y).
struct PinholeView {
    double fx = 0, fy = 0, cx = 0, cy = 0;
    uint32_t width = 0, height = 0;
    glm::dmat4 cameraFromWorld{1.0};
};

struct ReferenceLight {
    glm::dvec3 vector{0.0};    // point light: its position; directional: the direction light travels
    bool directional = false;
};

enum class PixelState : uint8_t { NoSurface, Lit, Shadowed };

struct ReferenceShadowMask {
    uint32_t width = 0, height = 0;
    std::vector<PixelState> state;    // row-major
    std::vector<uint32_t> hitMesh;    // index of the primary hit's mesh, ~0u where no surface
    std::vector<uint32_t> hitTriangle;
};

// Throws std::invalid_argument naming the problem: an empty image, non-positive focal lengths, a
// non-finite or zero light vector, no meshes.
ReferenceShadowMask referenceShadowMask(const std::vector<const scene::Mesh*>& meshes, const PinholeView& view,
                                        const ReferenceLight& light);

// 1 where the pixel's 8-neighbourhood holds more than one state, or more than one visible mesh:
// where a rasteriser sampling the same centres may legitimately disagree with the ray cast.
std::vector<uint8_t> shadowEdgePixels(const ReferenceShadowMask& mask);

}  // namespace phantom::reference
