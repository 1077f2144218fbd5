// A structural check of an OpenEXR file's headers, run before OpenEXR opens it: OpenEXR allocates
// an attribute of whatever size the file states (a damaged size of 1.6 GB in a 2 kB file took 20 s
// to allocate and free), reads channel lists, previews and fixed-size values at their own size
// whatever size the file states (and then the next attribute from the wrong place), and takes a
// data window of any size; all are refused here first (found by tests/fuzz).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace phantom::sh {

// The most pixels a probe may have: 16384 x 8192, 1.5 GiB as 32-bit float RGB.
constexpr uint64_t kMaxProbePixels = uint64_t{16384} * 8192;
// More pixels than this per byte of the file belong to a damaged header: zlib packs at most about
// 1000 bytes into one, 170 half RGB pixels (a window of 2.4 million pixels in an 804-byte file
// kept OpenEXR filling pixels past the 10 s limit; found by tests/fuzz).
constexpr uint64_t kMaxExrPixelsPerByte = 256;

// Throws ProbeError naming the file when a header is cut short, an attribute states a size past
// the end of the file, below 0, or other than its value's, or a data window is empty or has more
// pixels than
// kMaxProbePixels or kMaxExrPixelsPerByte x the file's bytes. A file without the EXR magic number
// is left to OpenEXR to refuse.
void checkExrHeaders(std::span<const unsigned char> bytes, const std::string& name);

}  // namespace phantom::sh
