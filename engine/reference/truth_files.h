// The truth's linear images on disk: OpenEXR, 32-bit float R, G, B, rows top to bottom, written
// through a temporary name renamed when whole (engine/io/atomic_file.h).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace phantom::reference {

struct LinearImage {
    uint32_t width = 0, height = 0;
    std::vector<glm::vec3> rgb;  // row-major
};

// Throws std::runtime_error naming the file.
void writeLinearExr(const std::filesystem::path& path, const LinearImage& image);
LinearImage readLinearExr(const std::filesystem::path& path);

}  // namespace phantom::reference
