// PNG output, written through a temporary name (engine/io/atomic_file.h).
#pragma once

#include <cstdint>
#include <filesystem>

namespace phantom::apps {

// RGBA8 pixels, rows top to bottom.
void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height, const uint8_t* rgba);

}  // namespace phantom::apps
