// Loading light probes: OpenEXR (scanline or tiled, mip-mapped files read at level 0; the envmap
// attribute says lat-long or cube), Radiance .hdr (RGBE) and PFM. The layout of a file without the
// attribute follows its shape: 2:1 lat-long, 1:1 angular map, 1:6 cube strip, 4:3 cube cross.
// Lat-long pixels: OpenEXR's convention where the file has the envmap attribute (ImfEnvmap is then
// what wrote it), centred otherwise; the options override both.
#pragma once

#include "engine/sh/probe.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

namespace phantom::sh {

class ProbeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ProbeLoadOptions {
    bool clampNonFinite = false;  // replace NaN and infinity by 0 instead of rejecting the file
    std::optional<ProbeLayout> layout;           // instead of the attribute or the shape
    std::optional<LatLongPixels> latLongPixels;  // lat-long only: instead of the file's convention
};

// The names of the scene file and of phantom-bake probe; throw ProbeError naming what is accepted.
ProbeLayout parseProbeLayout(const std::string& name);       // latlong, angular, cube-strip, cube-cross
LatLongPixels parseLatLongPixels(const std::string& name);   // openexr, centred

struct ProbeLoadReport {
    size_t negativeClamped = 0;     // negative values set to 0
    size_t nonFiniteClamped = 0;    // with clampNonFinite
    size_t aboveHalfMax = 0;        // values beyond 65504: fine here and on the GPU, where probes are 32-bit float
};

// Throws ProbeError naming the file and the problem (unreadable, unknown layout, a layout the
// shape cannot have, a convention for a layout other than lat-long, a non-finite value with the
// pixel and channel).
Probe loadProbe(const std::filesystem::path& path, const ProbeLoadOptions& options = {},
                ProbeLoadReport* report = nullptr);

}  // namespace phantom::sh
