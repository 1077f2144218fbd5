#include "engine/sh/irradiance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phantom::sh {
namespace {

double luminance(const glm::vec3& rgb) { return 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b; }

}  // namespace

double clampedCosineBand(int l) {
    const double pi = std::numbers::pi;
    if (l == 0) return pi;
    if (l == 1) return 2.0 * pi / 3.0;
    if (l % 2 == 1) return 0.0;
    // 2 pi (-1)^(l/2 - 1) / ((l + 2)(l - 1)) * C(l, l/2) / 2^l, the binomial term by its ratio
    // (k - 1) / k over even k, which never overflows.
    double binomial = 1.0;
    for (int k = 2; k <= l; k += 2) binomial *= (k - 1.0) / k;
    const double sign = (l / 2 - 1) % 2 == 0 ? 1.0 : -1.0;
    return 2.0 * pi * sign / ((l + 2.0) * (l - 1.0)) * binomial;
}

ShRgb convolveClampedCosine(const ShRgb& radiance) {
    ShRgb out = radiance;
    for (int l = 0; l < radiance.bands; ++l) {
        for (int m = -l; m <= l; ++m) out.coefficients[coefficientIndex(l, m)] *= clampedCosineBand(l);
    }
    return out;
}

Window parseWindow(const std::string& name) {
    if (name == "none") return Window::None;
    if (name == "hann") return Window::Hann;
    if (name == "lanczos") return Window::Lanczos;
    throw std::invalid_argument("unknown window '" + name + "' (none, hann, lanczos)");
}

const char* windowName(Window window) {
    switch (window) {
        case Window::None: return "none";
        case Window::Hann: return "hann";
        case Window::Lanczos: return "lanczos";
    }
    return "?";
}

ShRgb applyWindow(const ShRgb& sh, Window window) {
    ShRgb out = sh;
    for (int l = 0; l < sh.bands; ++l) {
        const double t = static_cast<double>(l) / sh.bands;
        double w = 1.0;
        if (window == Window::Hann) w = 0.5 * (1.0 + std::cos(std::numbers::pi * t));
        if (window == Window::Lanczos && l > 0) w = std::sin(std::numbers::pi * t) / (std::numbers::pi * t);
        for (int m = -l; m <= l; ++m) out.coefficients[coefficientIndex(l, m)] *= w;
    }
    return out;
}

std::optional<DirectionalLight> extractSun(Probe& probe, double threshold) {
    if (!(threshold > 1.0)) return std::nullopt;
    std::vector<double> lums;
    lums.reserve(static_cast<size_t>(probe.width) * probe.height);
    for (uint32_t y = 0; y < probe.height; ++y) {
        for (uint32_t x = 0; x < probe.width; ++x) lums.push_back(luminance(probe.pixel(x, y)));
    }
    std::vector<double> sorted = lums;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double cut = threshold * std::max(median, 1e-12);
    glm::dvec3 medianColor(0.0);
    size_t medianCount = 0;
    for (uint32_t y = 0; y < probe.height; ++y) {
        for (uint32_t x = 0; x < probe.width; ++x) {
            const double l = lums[static_cast<size_t>(y) * probe.width + x];
            if (l <= median * 1.05 && l >= median * 0.95) {
                medianColor += glm::dvec3(probe.pixel(x, y));
                ++medianCount;
            }
        }
    }
    medianColor = medianCount ? medianColor / static_cast<double>(medianCount) : glm::dvec3(median);

    DirectionalLight sun;
    glm::dvec3 weighted(0.0);
    forEachTexel(probe, [&](uint32_t x, uint32_t y, const glm::dvec3& direction, double solidAngle) {
        const double l = lums[static_cast<size_t>(y) * probe.width + x];
        if (l <= cut) return;
        const glm::dvec3 excess = glm::dvec3(probe.pixel(x, y)) - medianColor;
        sun.irradiance += excess * solidAngle;
        weighted += direction * (luminance(glm::vec3(excess)) * solidAngle);
        ++sun.pixels;
    });
    if (sun.pixels == 0) return std::nullopt;
    for (uint32_t y = 0; y < probe.height; ++y) {
        for (uint32_t x = 0; x < probe.width; ++x) {
            if (lums[static_cast<size_t>(y) * probe.width + x] <= cut) continue;
            const size_t i = 3 * (static_cast<size_t>(y) * probe.width + x);
            probe.rgb[i] = static_cast<float>(medianColor.r);
            probe.rgb[i + 1] = static_cast<float>(medianColor.g);
            probe.rgb[i + 2] = static_cast<float>(medianColor.b);
        }
    }
    const double length = std::sqrt(weighted.x * weighted.x + weighted.y * weighted.y + weighted.z * weighted.z);
    sun.direction = length > 0 ? weighted / length : glm::dvec3(0.0, 1.0, 0.0);
    return sun;
}

glm::dvec3 irradiance(const ShRgb& irradianceSh, const std::optional<DirectionalLight>& sun, const glm::dvec3& normal) {
    glm::dvec3 e = evaluate(irradianceSh, normal);
    if (sun) {
        const double c = normal.x * sun->direction.x + normal.y * sun->direction.y + normal.z * sun->direction.z;
        e += sun->irradiance * std::max(0.0, c);
    }
    return e;
}

}  // namespace phantom::sh
