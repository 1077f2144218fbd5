// Outputs are written to a temporary name beside the target and renamed when whole, so a crash or
// an error never leaves a half-written file under the real name.
#pragma once

#include <filesystem>
#include <span>
#include <string>

namespace phantom::apps {

// Throws std::runtime_error naming the path on any failure; the target is untouched then.
void writeFileAtomically(const std::filesystem::path& path, std::span<const char> bytes);
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

// RGBA8 pixels, rows top to bottom, as PNG.
void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height, const uint8_t* rgba);

}  // namespace phantom::apps
