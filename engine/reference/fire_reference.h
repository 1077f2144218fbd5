// CPU reference for the virtual fire (double precision): the particle rules' closed form and the
// hash written independently of fire_particles.comp, the grouping by remaining life, and the
// irradiance a list of point lights gives points on a plane by shaders/include/lights.glsl's formula
// (E = I max(0, n.l) / max(d^2, 1e-8) * window(d)). The accuracy half of the fire's tests and figures.
#pragma once

#include "engine/lighting/fire_params.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace phantom::reference {

struct FireParticle {
    glm::dvec3 position{0.0};
    double remaining = 1.0;  // (0, 1]
    glm::dvec3 intensity{0.0};
    uint32_t generation = 0;
};

struct PointLight {
    glm::dvec3 position{0.0};
    glm::dvec3 intensity{0.0};
    double range = 0.0;  // 0: unbounded
};

// The hash's uniform number for (seed, particle, generation, channel), in [0, 1) with 24 bits.
double fireUniform(uint32_t seed, uint32_t particle, uint32_t generation, uint32_t channel);

// Every particle of `fire` at `seconds`. Throws std::invalid_argument for bad parameters.
std::vector<FireParticle> fireParticles(const lighting::FireParams& fire, double seconds);

// How far the nearest particle is from a birth or death at `seconds`, in fractions of a life: at a
// margin below float precision, float and double may disagree on a particle's generation.
double fireGenerationMargin(const lighting::FireParams& fire, double seconds);

// The group of a particle: floor(remaining * K) in single precision (the GPU's rule), at most K - 1.
uint32_t fireGroupOf(double remaining, uint32_t groups);

// K lights from `particles`: intensity-weighted mean position and summed intensity per group; an
// empty group is a zero light at `emitter`. K = particles.size(): one light per particle.
std::vector<PointLight> fireGroupLights(const std::vector<FireParticle>& particles, uint32_t groups,
                                        const glm::dvec3& emitter, double range = 0.0);

// The grid points of a plane: origin + (x + 0.5) / width * u + (y + 0.5) / height * v, row-major.
std::vector<glm::dvec3> planePoints(const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v, uint32_t width,
                                    uint32_t height);

// RGB irradiance at each point (unit normal `normal`) from all `lights`.
std::vector<glm::dvec3> pointLightIrradiance(const std::vector<PointLight>& lights, const std::vector<glm::dvec3>& points,
                                             const glm::dvec3& normal);

// sqrt(sum |a - b|^2 / sum |reference|^2) over all points and channels.
double relativeRmsError(const std::vector<glm::dvec3>& values, const std::vector<glm::dvec3>& reference);

}  // namespace phantom::reference
