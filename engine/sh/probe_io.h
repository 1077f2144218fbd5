// Loading light probes: OpenEXR (scanline or tiled, mip-mapped files read at level 0; the envmap
// attribute says lat-long or cube) and Radiance .hdr (RGBE). The layout of a file without the
// attribute follows its shape: 2:1 lat-long, 1:1 angular map, 1:6 cube strip.
#pragma once

#include "engine/sh/probe.h"

#include <filesystem>
#include <stdexcept>

namespace phantom::sh {

class ProbeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ProbeLoadOptions {
    bool clampNonFinite = false;  // replace NaN and infinity by 0 instead of rejecting the file
};

struct ProbeLoadReport {
    size_t negativeClamped = 0;     // negative values set to 0
    size_t nonFiniteClamped = 0;    // with clampNonFinite
    size_t aboveHalfMax = 0;        // values beyond 65504: fine here and on the GPU, where probes are 32-bit float
};

// Throws ProbeError naming the file and the problem (unreadable, unknown layout, a non-finite value
// with the pixel and channel).
Probe loadProbe(const std::filesystem::path& path, const ProbeLoadOptions& options = {},
                ProbeLoadReport* report = nullptr);

}  // namespace phantom::sh
