// The ground truth of a whole mixed-reality frame (issue 11): a CPU path tracer, on Embree, of a
// world of diffuse triangle meshes lit by an HDR probe and by point, spot and directional lights,
// seen through a calibrated camera (OpenCV's model, lens distortion included) at a pose.
//
// The estimator, per pixel: S paths, each through a point drawn uniformly in the pixel's square
// (a box filter), undistorted into a camera ray. At every diffuse hit the lights are sampled
// directly (next-event estimation with an exact shadow ray; lighting::GpuLight's formulas, the
// same definitions as the passes and referenceIrradiance), the surface's own emission is added,
// and the path continues in a cosine-distributed direction, its throughput multiplied by the
// albedo, for at most `maxBounces` bounces; the last vertex's continuation only looks for the
// environment, so that every vertex gathers the lights and the probe alike. The probe is importance
// sampled (probe_sampler.h: a direction drawn in proportion to radiance times solid angle, with a
// shadow ray) and met by the cosine continuations, the two combined by multiple importance sampling
// (balance heuristic), which tames small bright suns; a constant environment is met by the
// continuations alone, which is exact for it. The truth's remaining noise is measured and reported
// (phantom-trace truth).
//
// Deterministic: pixel i's generator is seeded by (seed, i), so an image is a function of the
// scene, the camera and the seed alone, whatever the thread count.
#pragma once

#include "engine/lighting/light_types.h"
#include "engine/scene/mesh.h"
#include "engine/sh/probe.h"
#include "engine/track/calibration.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phantom::reference {

// A linear-albedo texture, rows top to bottom.
struct TraceTexture {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec3> texels;
    bool nearest = false;  // printed patterns (tags) keep their hard edges; photographs are bilinear
};

// A texture laid on a surface by a planar projection: texture coordinates (u, v) = the xy of
// textureFromWorld * point, repeated outside [0, 1] when `repeat`, else the surface's albedo there.
// A `thickness` above 0 lays it only on points within that distance of its plane (its z = 0): a
// printed marker on a table, not on what stands over it.
struct PlanarTexture {
    const TraceTexture* texture = nullptr;
    glm::dmat4 textureFromWorld{1.0};
    bool repeat = true;
    double thickness = 0.0;
};

struct TraceSurface {
    const scene::Mesh* mesh = nullptr;  // world space
    glm::dvec3 albedo{0.8};
    std::vector<PlanarTexture> textures;  // the last that covers a point gives its albedo
    glm::dvec3 emission{0.0};            // emitted radiance, the same in every direction
};

// Radiance from directions that leave the scene: `constant`, or the probe's (lat-long layout)
// pixel in probeFromWorld * direction, times `intensity`.
struct TraceEnvironment {
    const sh::Probe* probe = nullptr;
    glm::dmat3 probeFromWorld{1.0};
    double intensity = 1.0;
    glm::dvec3 constant{0.0};
};

struct TraceCamera {
    track::Calibration calibration;  // its width and height are the image's
    glm::dmat4 cameraFromWorld{1.0};  // OpenCV's camera frame: x right, y down, z forward
};

// The camera-from-world of a camera at `eye` looking at `target`, image up as close to `up` as the
// view allows. Throws std::invalid_argument when eye and target coincide or `up` is along the view.
glm::dmat4 cameraLookingAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up);

struct TraceScene {
    std::vector<TraceSurface> surfaces;
    std::vector<lighting::GpuLight> lights;  // every light casts shadows, as in the real world
    TraceEnvironment environment;
};

struct TraceSettings {
    uint32_t samples = 16;    // paths per pixel
    uint32_t maxBounces = 4;  // diffuse bounces after the first hit (0: direct light only)
    uint64_t seed = 1;
    unsigned threads = 0;     // 0: the hardware's
    bool importanceSampleProbe = true;  // false: the probe is met by cosine-sampled paths alone
};

struct TraceImage {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec3> radiance;      // linear, row-major
    std::vector<uint32_t> centreSurface;  // surface seen through the pixel's centre, ~0u for none
};

// The environment's radiance in a world direction (unit length).
glm::dvec3 environmentRadiance(const TraceEnvironment& environment, const glm::dvec3& direction);

// Throws std::invalid_argument naming the problem: no surfaces, a surface without a mesh, an
// image without size, non-positive focal lengths, zero samples, a probe that is not lat-long, a
// texture without texels, a non-finite emission or albedo.
TraceImage tracePaths(const TraceScene& scene, const TraceCamera& camera, const TraceSettings& settings);

}  // namespace phantom::reference
