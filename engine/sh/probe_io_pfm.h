// Portable float maps (PFM): "PF" (RGB) or "Pf" (grey), the width and height, a scale whose sign
// gives the byte order (negative: little-endian) and whose magnitude is ignored, as most readers
// do; then 32-bit floats, rows from the bottom of the image to the top.
#pragma once

#include "engine/sh/probe.h"

#include <filesystem>

namespace phantom::sh {

// The probe's pixels, rows top to bottom (layout left to the caller). Throws ProbeError naming the
// file and the problem: not a PFM, a bad size or scale, data cut short.
Probe readPfm(const std::filesystem::path& path);

}  // namespace phantom::sh
