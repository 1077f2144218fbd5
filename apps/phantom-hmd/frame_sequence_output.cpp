#include "apps/phantom-hmd/frame_sequence_output.h"

#include "apps/common/png.h"
#include "engine/io/atomic_file.h"

#include <OpenEXR/IexBaseExc.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfRgbaFile.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace phantom::apps {

namespace {

const std::array<float, 256>& linearTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> values{};
        for (int level = 0; level < 256; ++level) {
            const double encoded = level / 255.0;
            values[level] = static_cast<float>(encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4));
        }
        return values;
    }();
    return table;
}

void writeExr(const std::filesystem::path& path, const HostFrame& frame) {
    const std::array<float, 256>& linear = linearTable();
    std::vector<Imf::Rgba> pixels(size_t{frame.width} * frame.height);
    for (size_t i = 0; i < pixels.size(); ++i) {
        const uint8_t* p = frame.rgba.data() + 4 * i;
        // Alpha is coverage, not light: it is stored as it is.
        pixels[i] = Imf::Rgba(linear[p[0]], linear[p[1]], linear[p[2]], p[3] / 255.0f);
    }
    io::writeThroughTemporary(path, [&](const std::filesystem::path& temporary) {
        Imf::RgbaOutputFile file(temporary.c_str(), Imf::Header(static_cast<int>(frame.width), static_cast<int>(frame.height)),
                                 Imf::WRITE_RGBA);
        file.setFrameBuffer(pixels.data(), 1, frame.width);
        file.writePixels(static_cast<int>(frame.height));
    });
}

}  // namespace

FrameFileFormat parseFrameFileFormat(const std::string& name) {
    return name == "exr" ? FrameFileFormat::Exr : FrameFileFormat::Png;
}

std::filesystem::path frameFilePath(const std::filesystem::path& directory, uint64_t number, FrameFileFormat format) {
    char name[40];
    std::snprintf(name, sizeof name, "frame_%06llu.%s", static_cast<unsigned long long>(number),
                  format == FrameFileFormat::Exr ? "exr" : "png");
    return directory / name;
}

float linearFromSrgb(uint8_t level) { return linearTable()[level]; }

FrameSequenceOutput::FrameSequenceOutput(const std::filesystem::path& directory, FrameFileFormat format)
    : directory_(directory), format_(format) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error || !std::filesystem::is_directory(directory)) {
        throw std::runtime_error("--frames-out '" + directory.string() + "': cannot create the directory" +
                                 (error ? ": " + error.message() : std::string()));
    }
}

void FrameSequenceOutput::write(const HostFrame& frame) {
    const std::filesystem::path path = frameFilePath(directory_, frame.number, format_);
    try {
        if (format_ == FrameFileFormat::Exr) {
            writeExr(path, frame);
        } else {
            writePng(path, frame.width, frame.height, frame.rgba.data());
        }
    } catch (const Iex::BaseExc& error) {
        throw std::runtime_error("cannot write '" + path.string() + "': " + error.what());
    }
    ++frames_;
}

nlohmann::json FrameSequenceOutput::stats() const {
    return {{"frames_out", directory_.string()}, {"format", format_ == FrameFileFormat::Exr ? "exr" : "png"}, {"frames", frames_}};
}

}  // namespace phantom::apps
