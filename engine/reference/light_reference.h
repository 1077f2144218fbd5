// CPU reference for the virtual lights and the paper's compositing (issue 4; docs/lights.md): per
// pixel of a pinhole view, by Embree ray casts, the visible surface (phantom or virtual object), S
// on phantoms and the lit colour on virtual objects, with exact shadow rays; and the brighten and
// darken/restore composite of a camera image. Independent of any rasteriser and of the shaders:
// the light formulas are evaluated here in double from their definition.
//
// Visibility of a light at a surface point, as the stencil volumes define it: 0 when the surface
// faces away from the light (its geometric normal turned towards the camera has no positive
// component towards it), else 0 when any triangle of any surface lies on the segment to the light
// (started a little off the surface), else 1. Lights not given shadows have visibility 1.
#pragma once

#include "engine/reference/shadow_reference.h"
#include "engine/scene/mesh.h"
#include "engine/lighting/light_types.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phantom::reference {

// A world-space mesh with vertex normals; every surface is also an occluder.
struct LightingSurface {
    const scene::Mesh* mesh = nullptr;
    bool phantom = false;            // a real object's stand-in: lit into S, not drawn
    glm::dvec3 baseColor{1.0};       // virtual objects only
};

struct LightingScene {
    std::vector<LightingSurface> surfaces;
    std::vector<lighting::GpuLight> lights;
    std::vector<bool> shadowed;      // per light; empty: every light casts shadows
    glm::dvec3 objectAmbient{0.0};   // ambient irradiance / pi at the virtual objects
};

enum class SurfaceKind : uint8_t { None, Phantom, Object };

struct ReferenceLighting {
    uint32_t width = 0, height = 0;
    std::vector<SurfaceKind> kind;          // row-major
    std::vector<glm::dvec3> phantomLight;   // S before the clamp; zero off phantoms
    std::vector<glm::dvec3> objectColor;    // lit colour of virtual objects; zero elsewhere
    std::vector<uint8_t> edge;              // 1 where a rasteriser may disagree: the 8-neighbourhood
                                            // holds another surface or another visibility of a light
    std::vector<uint8_t> anyShadow;         // 1 where some light with shadows is invisible
};

// The irradiance one light gives a point with unit normal n (lights.glsl's formulas, in double).
glm::dvec3 referenceIrradiance(const lighting::GpuLight& light, const glm::dvec3& point, const glm::dvec3& normal);

// Throws std::invalid_argument naming the problem: an empty image, non-positive focal lengths, no
// surfaces, a surface without one normal per vertex, a `shadowed` list of the wrong length.
ReferenceLighting referenceLighting(const LightingScene& scene, const PinholeView& view);

enum class CompositeKind { Brighten, DarkenRestore };

// The composite of a linear camera image (row-major, the view's size): brighten C = D + D S,
// darken/restore C = D (F + (1 - F) S) on phantoms and F D off them, S clamped to [0, 1]; the lit
// colour on virtual objects.
std::vector<glm::dvec3> referenceComposite(const ReferenceLighting& lighting, const std::vector<glm::dvec3>& camera,
                                           CompositeKind kind, double ambientF);

}  // namespace phantom::reference
