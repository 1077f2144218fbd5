#include "apps/phantom-bake/probe_command.h"

#include "apps/common/cli_options.h"

#include "engine/sh/irradiance.h"
#include "engine/sh/probe_io.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace phantom::apps {

namespace {

// `latlong_pixels` says where the lat-long pixels sat (docs/sh-conventions.md); null for other layouts.
nlohmann::json conventions(const sh::Probe& probe) {
    const nlohmann::json pixels =
        probe.layout == sh::ProbeLayout::LatLong ? nlohmann::json(sh::latLongPixelsName(probe.latLongPixels)) : nlohmann::json();
    return {{"latlong_pixels", pixels},
            {"basis", "real spherical harmonics, orthonormal on the unit sphere"},
            {"condon_shortley_phase", false},
            {"polar_axis", "+z"},
            {"azimuth", "atan2(y, x), from +x towards +y; m<0 uses sin(|m| phi), m>0 cos(m phi)"},
            {"order", "index = l*l + l + m; order N = N bands = N*N coefficients"},
            {"frame", "OpenEXR envmap: +y up, (lat 0, lon 0) = +z, (lat 0, lon pi/2) = +x"},
            {"quantity", "radiance coefficients (multiply band l by A_l for irradiance)"}};
}

}  // namespace

void addProbeCommand(CLI::App& app, ProbeCommandOptions& options) {
    CLI::App* probe = app.add_subcommand("probe", "project a light probe (.exr lat-long or cube, .hdr) onto SH");
    probe->add_option("ENVMAP", options.envmap, "the probe file")->required();
    probe->add_option("--order", options.order, "bands (1..16)")->check(CLI::Range(1, 16));
    probe->add_option("--window", options.window, "ringing window: none, hann, lanczos")
        ->check(CLI::IsMember({"none", "hann", "lanczos"}));
    probe->add_option("--sun-threshold", options.sunThreshold,
                      "extract pixels brighter than this many times the median as a directional light (0: off)")
        ->check(numberIn(0.0, 1e6));
    probe->add_option("--layout", options.layout, "instead of the file's: latlong, angular, cube-strip, cube-cross")
        ->check(CLI::IsMember({"latlong", "angular", "cube-strip", "cube-cross"}));
    probe->add_option("--convention", options.convention,
                      "lat-long pixels instead of the file's: openexr (centres on poles and seam), centred")
        ->check(CLI::IsMember({"openexr", "centred"}));
    probe->add_flag("--clamp-nonfinite", options.clampNonFinite, "replace NaN and infinity by 0 instead of failing");
    probe->add_flag("--json", options.json, "print JSON");
}

int runProbeCommand(const ProbeCommandOptions& options) {
    sh::ProbeLoadReport report;
    sh::ProbeLoadOptions load;
    load.clampNonFinite = options.clampNonFinite;
    if (!options.layout.empty()) load.layout = sh::parseProbeLayout(options.layout);
    if (!options.convention.empty()) load.latLongPixels = sh::parseLatLongPixels(options.convention);
    sh::Probe probe = sh::loadProbe(options.envmap, load, &report);
    const std::optional<sh::DirectionalLight> sun = sh::extractSun(probe, options.sunThreshold);
    const sh::ShRgb coefficients = sh::applyWindow(sh::project(probe, options.order), sh::parseWindow(options.window));

    if (options.json) {
        nlohmann::json json;
        json["source"] = options.envmap;
        json["layout"] = sh::probeLayoutName(probe.layout);
        json["width"] = probe.width;
        json["height"] = probe.height;
        json["order"] = options.order;
        json["window"] = options.window;
        json["conventions"] = conventions(probe);
        nlohmann::json list = nlohmann::json::array();
        for (const glm::dvec3& c : coefficients.coefficients) list.push_back({c.x, c.y, c.z});
        json["coefficients"] = list;
        json["clamped"] = {{"negative", report.negativeClamped}, {"non_finite", report.nonFiniteClamped},
                           {"above_half_max", report.aboveHalfMax}};
        if (sun) {
            json["sun"] = {{"direction", {sun->direction.x, sun->direction.y, sun->direction.z}},
                           {"irradiance", {sun->irradiance.x, sun->irradiance.y, sun->irradiance.z}},
                           {"pixels", sun->pixels}};
        }
        std::printf("%s\n", json.dump(2).c_str());
        return 0;
    }
    std::printf("%s: %s%s%s %ux%u, order %d, window %s (real SH, no Condon-Shortley phase, +z polar axis, "
                "OpenEXR envmap frame)\n",
                options.envmap.c_str(), sh::probeLayoutName(probe.layout),
                probe.layout == sh::ProbeLayout::LatLong ? " pixels " : "",
                probe.layout == sh::ProbeLayout::LatLong ? sh::latLongPixelsName(probe.latLongPixels) : "", probe.width,
                probe.height, options.order, options.window.c_str());
    for (int l = 0; l < options.order; ++l) {
        for (int m = -l; m <= l; ++m) {
            const glm::dvec3& c = coefficients.coefficients[sh::coefficientIndex(l, m)];
            std::printf("l=%d m=%+d  %.6g %.6g %.6g\n", l, m, c.x, c.y, c.z);
        }
    }
    if (sun) {
        std::printf("sun: direction (%.4f, %.4f, %.4f) irradiance (%.6g, %.6g, %.6g) from %zu px\n", sun->direction.x,
                    sun->direction.y, sun->direction.z, sun->irradiance.x, sun->irradiance.y, sun->irradiance.z,
                    sun->pixels);
    }
    return 0;
}

}  // namespace phantom::apps
