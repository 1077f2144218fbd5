// The SPIR-V of the shaders in shaders/, compiled and embedded at build time.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace phantom::shaders {

// `name` is the source file's name, for example "composite.frag". Throws std::out_of_range for a
// name that is not embedded.
std::span<const uint32_t> spirv(std::string_view name);

}  // namespace phantom::shaders
