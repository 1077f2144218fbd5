// A structural check of a Radiance .hdr file's pixel data, run before stb_image decodes it: stb
// reads zeros past the end of a truncated file, and a zero-length run then never advances, so a
// truncated or damaged file would hang the decoder instead of failing.
#pragma once

#include <span>
#include <string>

namespace phantom::sh {

// Throws ProbeError naming the file and the scanline when the run-length encoded data is cut short
// or holds a run of length 0 or past the scanline's end. A header it does not follow is left to
// stb_image to refuse.
void checkRadianceData(std::span<const unsigned char> bytes, const std::string& name);

}  // namespace phantom::sh
