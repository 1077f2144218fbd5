#include "engine/sh/probe_io.h"

#include "engine/sh/probe_io_pfm.h"
#include "engine/sh/probe_io_exr.h"
#include "engine/sh/probe_io_radiance.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfEnvmapAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <vector>

namespace phantom::sh {
namespace {

constexpr float kHalfMax = 65504.0f;

ProbeLayout layoutFromShape(const std::filesystem::path& path, uint32_t width, uint32_t height) {
    if (width == 2 * height) return ProbeLayout::LatLong;
    if (width == height) return ProbeLayout::AngularMap;
    if (height == 6 * width) return ProbeLayout::CubeStrip;
    if (width % 4 == 0 && 3 * width == 4 * height) return ProbeLayout::CubeCross;
    throw ProbeError("probe '" + path.string() + "' is " + std::to_string(width) + "x" + std::to_string(height) +
                     ": not 2:1 (lat-long), 1:1 (angular map), 1:6 (cube strip) or 4:3 (cube cross)");
}

// Read as 32-bit float whatever the file stores, so a 32-bit probe's bright sun keeps its value.
Probe readExr(const std::filesystem::path& path) {
    {
        std::ifstream in(path, std::ios::binary);
        const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        checkExrHeaders(bytes, path.string());
    }
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
        for (const char* channel : {"R", "G", "B"}) {
            if (!file.header().channels().findChannel(channel)) {
                throw ProbeError("probe '" + path.string() + "' has no " + channel + " channel");
            }
        }
        Probe probe;
        probe.source = path.string();
        probe.width = static_cast<uint32_t>(width);
        probe.height = static_cast<uint32_t>(height);
        probe.rgb.resize(3 * static_cast<size_t>(width) * height);
        // Slice::Make places the data window's origin at the buffer's start (a pointer computed
        // here by hand, before the buffer, overflowed for a window far from 0; found by tests/fuzz).
        Imf::FrameBuffer frame;
        const size_t xStride = 3 * sizeof(float), yStride = xStride * static_cast<size_t>(width);
        frame.insert("R", Imf::Slice::Make(Imf::FLOAT, probe.rgb.data(), window, xStride, yStride));
        frame.insert("G", Imf::Slice::Make(Imf::FLOAT, probe.rgb.data() + 1, window, xStride, yStride));
        frame.insert("B", Imf::Slice::Make(Imf::FLOAT, probe.rgb.data() + 2, window, xStride, yStride));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        if (Imf::hasEnvmap(file.header())) {
            probe.layout = Imf::envmap(file.header()) == Imf::ENVMAP_CUBE ? ProbeLayout::CubeStrip : ProbeLayout::LatLong;
            probe.latLongPixels = LatLongPixels::OpenExr;
        } else {
            probe.layout = layoutFromShape(path, probe.width, probe.height);
            probe.latLongPixels = LatLongPixels::Centred;
        }
        return probe;
    } catch (const ProbeError&) {
        throw;
    } catch (const std::exception& error) {
        throw ProbeError("cannot read probe '" + path.string() + "': " + error.what());
    }
}

Probe readRadiance(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
        throw ProbeError("probe '" + path.string() + "' is larger than the 2 GiB a Radiance file may be here");
    }
    checkRadianceData(bytes, path.string());
    int width = 0, height = 0, channels = 0;
    std::unique_ptr<float, void (*)(void*)> data(
        stbi_loadf_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels, 3), stbi_image_free);
    if (!data) {
        throw ProbeError("cannot read probe '" + path.string() + "': " + (stbi_failure_reason() ? stbi_failure_reason() : "unknown error"));
    }
    Probe probe;
    probe.source = path.string();
    probe.width = static_cast<uint32_t>(width);
    probe.height = static_cast<uint32_t>(height);
    probe.layout = layoutFromShape(path, probe.width, probe.height);
    probe.latLongPixels = LatLongPixels::Centred;
    probe.rgb.assign(data.get(), data.get() + 3 * static_cast<size_t>(width) * height);
    return probe;
}

// A layout given in place of the file's must fit its shape (forEachTexel's mappings need it).
void overrideLayout(Probe& probe, const ProbeLoadOptions& options) {
    const uint32_t w = probe.width, h = probe.height;
    if (options.layout) {
        const ProbeLayout layout = *options.layout;
        const bool fits = layout == ProbeLayout::LatLong      ? w >= 2 && h >= 2
                          : layout == ProbeLayout::AngularMap ? w == h
                          : layout == ProbeLayout::CubeStrip  ? h == 6 * w
                                                              : w % 4 == 0 && 3 * w == 4 * h;
        if (!fits) {
            throw ProbeError("probe '" + probe.source + "' is " + std::to_string(w) + "x" + std::to_string(h) +
                             ", which cannot be layout " + probeLayoutName(layout));
        }
        probe.layout = layout;
    }
    if (options.latLongPixels) {
        if (probe.layout != ProbeLayout::LatLong) {
            throw ProbeError("probe '" + probe.source + "': a lat-long pixel convention was given for a " +
                             probeLayoutName(probe.layout) + " probe");
        }
        probe.latLongPixels = *options.latLongPixels;
    }
}

}  // namespace

ProbeLayout parseProbeLayout(const std::string& name) {
    for (ProbeLayout layout : {ProbeLayout::LatLong, ProbeLayout::AngularMap, ProbeLayout::CubeStrip, ProbeLayout::CubeCross}) {
        if (name == probeLayoutName(layout)) return layout;
    }
    throw ProbeError("'" + name + "' is not a probe layout (latlong, angular, cube-strip or cube-cross)");
}

LatLongPixels parseLatLongPixels(const std::string& name) {
    for (LatLongPixels pixels : {LatLongPixels::OpenExr, LatLongPixels::Centred}) {
        if (name == latLongPixelsName(pixels)) return pixels;
    }
    throw ProbeError("'" + name + "' is not a lat-long pixel convention (openexr or centred)");
}

Probe loadProbe(const std::filesystem::path& path, const ProbeLoadOptions& options, ProbeLoadReport* report) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw ProbeError("probe '" + path.string() + "' is a directory, not a probe file");
    if (!std::ifstream(path)) throw ProbeError("cannot open probe '" + path.string() + "'");
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    Probe probe;
    if (extension == ".exr") {
        probe = readExr(path);
    } else if (extension == ".hdr" || extension == ".pic") {
        probe = readRadiance(path);
    } else if (extension == ".pfm") {
        probe = readPfm(path);
        probe.layout = layoutFromShape(path, probe.width, probe.height);
        probe.latLongPixels = LatLongPixels::Centred;
    } else {
        throw ProbeError("probe '" + path.string() + "': unknown format (expected .exr, .hdr or .pfm)");
    }
    overrideLayout(probe, options);
    ProbeLoadReport local;
    static const char* kChannels[3] = {"r", "g", "b"};
    for (size_t i = 0; i < probe.rgb.size(); ++i) {
        float& v = probe.rgb[i];
        if (!std::isfinite(v)) {
            if (!options.clampNonFinite) {
                const size_t pixel = i / 3;
                throw ProbeError("probe '" + path.string() + "' has a non-finite value (" + (std::isnan(v) ? "NaN" : "infinity") +
                                 ") at pixel (" + std::to_string(pixel % probe.width) + ", " +
                                 std::to_string(pixel / probe.width) + ") channel " + kChannels[i % 3]);
            }
            v = 0.0f;
            ++local.nonFiniteClamped;
        } else if (v < 0.0f) {
            v = 0.0f;
            ++local.negativeClamped;
        } else if (v > kHalfMax) {
            ++local.aboveHalfMax;
        }
    }
    if (report) *report = local;
    return probe;
}

}  // namespace phantom::sh
