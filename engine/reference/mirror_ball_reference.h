// CPU reference for the live probe (issue 13, point 3): the camera image of a mirror ball in a
// known environment, by Embree ray casts against its analytic sphere (Embree's sphere primitive,
// not a tessellation), so the GPU unwrap (passes/mirror_ball_unwrap.h) is checked against rays
// that never used its inverse mapping.
#pragma once

#include "engine/reference/shadow_reference.h"
#include "engine/sh/probe.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <vector>

namespace phantom::reference {

struct ReferenceMirrorBall {
    glm::dvec3 centre{0.0};
    double radius = 0.0;
    glm::dmat3 worldFromProbe{1.0};  // the environment's lat-long frame in the world
};

// The probe's radiance seen in world direction `direction` (towards the light), bilinear between
// its texels (lat-long layout only, either LatLongPixels).
glm::dvec3 sampleLatLong(const sh::Probe& probe, const glm::dvec3& direction);

// Linear RGB, row-major, 3 floats a pixel: each pixel the mean of `samplesPerAxis`^2 rays spread
// over its area, each the probe seen by mirror reflection where it hits the ball, 0 elsewhere.
// Throws std::invalid_argument for an empty image, non-positive focal lengths or radius, or a probe
// that is not lat-long.
std::vector<float> renderMirrorBall(const PinholeView& view, const ReferenceMirrorBall& ball, const sh::Probe& probe,
                                    int samplesPerAxis = 3);

}  // namespace phantom::reference
