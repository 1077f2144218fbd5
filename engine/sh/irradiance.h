// From radiance to irradiance: the clamped-cosine convolution (Ramamoorthi & Hanrahan 2001), the
// windows that tame ringing, and the extraction of a dominant sun as a directional light (Sloan,
// "Stupid Spherical Harmonics Tricks", 2008) so that low orders stay non-negative under it.
#pragma once

#include "engine/sh/probe.h"

#include <optional>
#include <string>

namespace phantom::sh {

// A_l: pi, 2 pi / 3, pi / 4, 0, -pi / 24, ... (zero for odd l > 1).
double clampedCosineBand(int l);

// Irradiance coefficients E_lm = A_l L_lm; evaluate() of the result gives irradiance.
ShRgb convolveClampedCosine(const ShRgb& radiance);

enum class Window { None, Hann, Lanczos };
Window parseWindow(const std::string& name);  // "none", "hann", "lanczos"; throws otherwise
const char* windowName(Window window);

// Multiplies band l by w(l / bands) (Hann: (1 + cos(pi t)) / 2; Lanczos: sinc(t)).
ShRgb applyWindow(const ShRgb& sh, Window window);

struct DirectionalLight {
    glm::dvec3 direction{0.0, 1.0, 0.0};  // towards the light, unit length
    glm::dvec3 irradiance{0.0};           // at normal incidence: sum of radiance x solid angle
    size_t pixels = 0;
};

// Removes the pixels brighter than `threshold` times the probe's median luminance and returns
// them as one directional light; they are replaced by the median colour. No value: nothing that
// bright (or `threshold` <= 1).
std::optional<DirectionalLight> extractSun(Probe& probe, double threshold);

// Irradiance at a surface with normal `normal`: the SH irradiance plus, if given, the sun's
// clamped-cosine term.
glm::dvec3 irradiance(const ShRgb& irradianceSh, const std::optional<DirectionalLight>& sun, const glm::dvec3& normal);

}  // namespace phantom::sh
