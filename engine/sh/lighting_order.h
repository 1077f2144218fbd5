// The lighting order as a speed/accuracy knob: vertex radiance (albedo / pi x max(0, T . L)) with
// the first n bands against all baked bands, and the lowest n that meets an error target.
#pragma once

#include "engine/sh/probe.h"

#include <glm/common.hpp>

#include <span>
#include <vector>

namespace phantom::sh {

// Per vertex and channel, linear radiance from the first `bands` bands.
std::vector<glm::dvec3> vertexRadiance(std::span<const float> transfer, uint32_t stride, const ShRgb& lighting,
                                       const glm::dvec3& albedo, int bands);

struct OrderError {
    int bands = 0;
    double maxError = 0;  // largest |radiance(bands) - radiance(all)|, as a fraction of the largest radiance
};

// The error of every order 1..baked against the baked order.
std::vector<OrderError> errorByOrder(std::span<const float> transfer, uint32_t stride, int bakedBands,
                                     const ShRgb& lighting, const glm::dvec3& albedo);

// The lowest order whose error is at most `target` (a fraction of the largest radiance, e.g.
// 1/255 for "invisible in 8 bits"); the baked order when none lower meets it.
int lowestOrderMeeting(const std::vector<OrderError>& errors, double target);

}  // namespace phantom::sh
