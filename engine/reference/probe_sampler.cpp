#include "engine/reference/probe_sampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phantom::reference {

namespace {
constexpr double kPi = std::numbers::pi;
}

ProbeSampler::Cell ProbeSampler::cell(uint32_t x, uint32_t y) const {
    const uint32_t w = probe_.width, h = probe_.height;
    // Longitude falls as x grows and latitude as y grows (conventions.h).
    double west, east, top, bottom;
    if (probe_.latLongPixels == sh::LatLongPixels::Centred) {
        west = kPi - 2 * kPi * x / w;
        east = kPi - 2 * kPi * (x + 1.0) / w;
        top = kPi / 2 - kPi * y / h;
        bottom = kPi / 2 - kPi * (y + 1.0) / h;
    } else {
        west = std::min(kPi, kPi - 2 * kPi * (x - 0.5) / (w - 1));
        east = std::max(-kPi, kPi - 2 * kPi * (x + 0.5) / (w - 1));
        top = std::min(kPi / 2, kPi / 2 - kPi * (y - 0.5) / (h - 1));
        bottom = std::max(-kPi / 2, kPi / 2 - kPi * (y + 0.5) / (h - 1));
    }
    return {east, west, std::sin(bottom), std::sin(top)};
}

ProbeSampler::ProbeSampler(const sh::Probe& probe) : probe_(probe) {
    const size_t pixels = size_t{probe.width} * probe.height;
    cumulative_.resize(pixels);
    density_.resize(pixels);
    std::vector<double> weight(pixels);
    for (uint32_t y = 0; y < probe.height; ++y) {
        for (uint32_t x = 0; x < probe.width; ++x) {
            const Cell c = cell(x, y);
            const double solidAngle = (c.lonHigh - c.lonLow) * (c.sinHigh - c.sinLow);
            const glm::vec3 value = probe.pixel(x, y);
            const size_t i = size_t{y} * probe.width + x;
            weight[i] = std::max(0.0, (double(value.x) + value.y + value.z) / 3.0) * solidAngle;
            total_ += weight[i];
            cumulative_[i] = total_;
            density_[i] = solidAngle > 0 ? weight[i] / solidAngle : 0.0;
        }
    }
    if (total_ > 0) {
        for (double& d : density_) d /= total_;
    }
}

ProbeSample ProbeSampler::sample(double u1, double u2, double u3) const {
    const auto found = std::upper_bound(cumulative_.begin(), cumulative_.end(), u1 * total_);
    const size_t i = std::min<size_t>(size_t(found - cumulative_.begin()), cumulative_.size() - 1);
    const auto x = static_cast<uint32_t>(i % probe_.width), y = static_cast<uint32_t>(i / probe_.width);
    const Cell c = cell(x, y);
    const double longitude = c.lonLow + u2 * (c.lonHigh - c.lonLow);
    const double sinLatitude = c.sinLow + u3 * (c.sinHigh - c.sinLow);
    const double cosLatitude = std::sqrt(std::max(0.0, 1.0 - sinLatitude * sinLatitude));
    const glm::dvec3 direction(std::sin(longitude) * cosLatitude, sinLatitude, std::cos(longitude) * cosLatitude);
    return {direction, glm::dvec3(probe_.pixel(x, y)), density_[i]};
}

size_t nearestLatLongPixel(const sh::Probe& probe, const glm::dvec3& d) {
    const double longitude = std::atan2(d.x, d.z), latitude = std::asin(std::clamp(d.y, -1.0, 1.0));
    const uint32_t w = probe.width, h = probe.height;
    long x = 0, y = 0;
    if (probe.latLongPixels == sh::LatLongPixels::Centred) {
        x = std::lround((kPi - longitude) * w / (2 * kPi) - 0.5);
        y = std::lround((kPi / 2 - latitude) * h / kPi - 0.5);
        x = (x % long(w) + long(w)) % long(w);
    } else {
        x = std::lround((kPi - longitude) * (w - 1) / (2 * kPi));
        y = std::lround((kPi / 2 - latitude) * (h - 1) / kPi);
    }
    x = std::clamp(x, 0L, long(w) - 1);
    y = std::clamp(y, 0L, long(h) - 1);
    return size_t(y) * w + size_t(x);
}

double ProbeSampler::pdf(const glm::dvec3& direction) const { return total_ > 0 ? density_[nearestLatLongPixel(probe_, direction)] : 0.0; }

}  // namespace phantom::reference
