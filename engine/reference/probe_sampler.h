// Importance sampling of a lat-long probe for the path tracer: a pixel drawn with probability
// proportional to its mean radiance times its solid angle, then a direction uniform in solid angle
// within the pixel's cell, so that the density is constant over each cell and known exactly. The
// cells are those of the probe's convention (conventions.h): the centred map's whole cells, or
// OpenEXR's with half cells on the poles and the seam. A direction maps back to the cell whose
// centre is nearest, the pixel environmentRadiance returns.
#pragma once

#include "engine/sh/probe.h"

#include <glm/vec3.hpp>

#include <vector>

namespace phantom::reference {

struct ProbeSample {
    glm::dvec3 direction{0.0};  // the probe's frame, unit length
    glm::dvec3 radiance{0.0};   // the pixel's value (before any intensity scale)
    double pdf = 0;             // per steradian
};

// The index (row-major) of the lat-long pixel whose cell holds `direction` (probe frame, unit
// length): the inverse of latLongDirection (conventions.h), to the nearest pixel centre.
size_t nearestLatLongPixel(const sh::Probe& probe, const glm::dvec3& direction);

class ProbeSampler {
public:
    explicit ProbeSampler(const sh::Probe& probe);  // lat-long only (the caller checks)

    bool empty() const { return total_ <= 0; }
    // u1, u2, u3 uniform in [0, 1).
    ProbeSample sample(double u1, double u2, double u3) const;
    // The density sample() draws `direction` (probe frame, unit length) with, per steradian.
    double pdf(const glm::dvec3& direction) const;

private:
    struct Cell {
        double lonLow, lonHigh, sinLow, sinHigh;
    };
    Cell cell(uint32_t x, uint32_t y) const;

    const sh::Probe& probe_;
    std::vector<double> cumulative_;  // per pixel, row-major, ending at total_
    std::vector<double> density_;     // per pixel: its probability over its solid angle
    double total_ = 0;
};

}  // namespace phantom::reference
