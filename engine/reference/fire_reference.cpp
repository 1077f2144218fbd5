#include "engine/reference/fire_reference.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phantom::reference {

namespace {

uint32_t mix(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

constexpr uint32_t kPhaseChannel = 7;
const glm::dvec3 kEmberColor{1.0, 0.25, 0.04};
const glm::dvec3 kFlameColor{1.0, 0.7, 0.3};

double livesLived(const lighting::FireParams& fire, uint32_t particle, double seconds) {
    return seconds / fire.lifetime + fireUniform(fire.seed, particle, 0, kPhaseChannel);
}

}  // namespace

double fireUniform(uint32_t seed, uint32_t particle, uint32_t generation, uint32_t channel) {
    uint32_t h = mix(seed);
    h = mix(h ^ particle);
    h = mix(h ^ (generation * 8u + channel));
    return static_cast<double>(h >> 8) / 16777216.0;
}

std::vector<FireParticle> fireParticles(const lighting::FireParams& fire, double seconds) {
    lighting::checkFireParams(fire);
    lighting::checkFireTime(seconds);
    const double pi = std::numbers::pi;
    const glm::dvec3 emitter(fire.emitterPosition);
    std::vector<FireParticle> particles(fire.particleCount);
    for (uint32_t i = 0; i < fire.particleCount; ++i) {
        const double lives = livesLived(fire, i, seconds);
        const double generation = std::floor(lives);
        const uint32_t g = lighting::fireLivesElapsed(lives);
        const double lived = lives - generation;
        const double age = lived * fire.lifetime;
        const double radius = fire.emitterRadius * std::sqrt(fireUniform(fire.seed, i, g, 0));
        const double angle = 2 * pi * fireUniform(fire.seed, i, g, 1);
        const double rise = fire.riseSpeed * (0.75 + 0.5 * fireUniform(fire.seed, i, g, 2));
        const double swayX = 2 * pi * fireUniform(fire.seed, i, g, 3);
        const double swayZ = 2 * pi * fireUniform(fire.seed, i, g, 4);
        const double narrowing = 1 - 0.6 * lived;
        const double sway = fire.turbulence * lived;
        FireParticle& p = particles[i];
        p.position = emitter + glm::dvec3(radius * std::cos(angle) * narrowing + sway * std::sin(6 * pi * lived + swayX),
                                          rise * age + 0.5 * fire.buoyancy * age * age,
                                          radius * std::sin(angle) * narrowing + sway * std::sin(6 * pi * lived + swayZ));
        p.remaining = 1 - lived;
        const glm::dvec3 color = kEmberColor + (kFlameColor - kEmberColor) * p.remaining;
        p.intensity = static_cast<double>(fire.power) / fire.particleCount * p.remaining * color;
        p.generation = g;
    }
    return particles;
}

double fireGenerationMargin(const lighting::FireParams& fire, double seconds) {
    lighting::checkFireParams(fire);
    lighting::checkFireTime(seconds);
    double margin = 0.5;
    for (uint32_t i = 0; i < fire.particleCount; ++i) {
        const double lived = livesLived(fire, i, seconds) - std::floor(livesLived(fire, i, seconds));
        margin = std::min({margin, lived, 1 - lived});
    }
    return margin;
}

uint32_t fireGroupOf(double remaining, uint32_t groups) {
    const float scaled = static_cast<float>(remaining) * static_cast<float>(groups);
    return std::min(static_cast<uint32_t>(scaled), groups - 1);
}

std::vector<PointLight> fireGroupLights(const std::vector<FireParticle>& particles, uint32_t groups,
                                        const glm::dvec3& emitter, double range) {
    lighting::checkFireGroups(groups, static_cast<uint32_t>(particles.size()));
    std::vector<PointLight> lights(groups);
    if (groups == particles.size()) {
        for (size_t i = 0; i < particles.size(); ++i) lights[i] = {particles[i].position, particles[i].intensity, range};
        return lights;
    }
    std::vector<glm::dvec3> weightedSum(groups, glm::dvec3(0.0));
    std::vector<double> weight(groups, 0.0);
    for (const FireParticle& p : particles) {
        const uint32_t g = fireGroupOf(p.remaining, groups);
        const double w = p.intensity.r + p.intensity.g + p.intensity.b;
        weightedSum[g] += w * p.position;
        weight[g] += w;
        lights[g].intensity += p.intensity;
    }
    for (uint32_t g = 0; g < groups; ++g) {
        lights[g].position = weight[g] > 0 ? weightedSum[g] / weight[g] : emitter;
        if (!(weight[g] > 0)) lights[g].intensity = glm::dvec3(0.0);
        lights[g].range = range;
    }
    return lights;
}

std::vector<glm::dvec3> planePoints(const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v, uint32_t width,
                                    uint32_t height) {
    std::vector<glm::dvec3> points;
    points.reserve(size_t{width} * height);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            points.push_back(origin + (x + 0.5) / width * u + (y + 0.5) / height * v);
        }
    }
    return points;
}

std::vector<glm::dvec3> pointLightIrradiance(const std::vector<PointLight>& lights, const std::vector<glm::dvec3>& points,
                                             const glm::dvec3& normal) {
    std::vector<glm::dvec3> irradiance(points.size(), glm::dvec3(0.0));
    for (size_t i = 0; i < points.size(); ++i) {
        for (const PointLight& light : lights) {
            const glm::dvec3 toLight = light.position - points[i];
            const double distance2 = std::max(glm::dot(toLight, toLight), 1e-8);
            const double distance = std::sqrt(distance2);
            double window = 1.0;
            if (light.range > 0) {
                const double q = distance / light.range;
                const double w = std::clamp(1 - q * q * q * q, 0.0, 1.0);
                window = w * w;
            }
            irradiance[i] += light.intensity * (std::max(0.0, glm::dot(normal, toLight / distance)) / distance2 * window);
        }
    }
    return irradiance;
}

double relativeRmsError(const std::vector<glm::dvec3>& values, const std::vector<glm::dvec3>& reference) {
    if (values.size() != reference.size()) throw std::invalid_argument("relativeRmsError: sizes differ");
    double difference = 0, total = 0;
    for (size_t i = 0; i < values.size(); ++i) {
        const glm::dvec3 d = values[i] - reference[i];
        difference += glm::dot(d, d);
        total += glm::dot(reference[i], reference[i]);
    }
    return total > 0 ? std::sqrt(difference / total) : std::sqrt(difference);
}

}  // namespace phantom::reference
