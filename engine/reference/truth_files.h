// The truth's files: linear images as OpenEXR (32-bit float R, G, B, rows top to bottom) and the
// regions of a frame as 8-bit grey PNG (0: real and untouched by the virtual content, 128: real
// and changed by it, 255: the virtual content itself), written through a temporary name renamed
// when whole (engine/io/atomic_file.h).
#pragma once

#include "engine/reference/frame_error.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace phantom::reference {

// Throws std::runtime_error naming the file.
void writeLinearExr(const std::filesystem::path& path, const LinearImage& image);
LinearImage readLinearExr(const std::filesystem::path& path);
void writeRegionMask(const std::filesystem::path& path, uint32_t width, uint32_t height, const std::vector<PixelRegion>& regions);
// Throws std::runtime_error naming the file, also for a grey level that is none of the three.
std::vector<PixelRegion> readRegionMask(const std::filesystem::path& path, uint32_t width, uint32_t height);

}  // namespace phantom::reference
