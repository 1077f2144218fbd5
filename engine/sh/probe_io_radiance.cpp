#include "engine/sh/probe_io_radiance.h"

#include "engine/sh/probe_io.h"

#include <cstdlib>
#include <cstring>

namespace phantom::sh {
namespace {

// The layout stb_image decodes (stbi__hdr_load): new-style RLE scanlines for widths in [8, 32768),
// flat RGBE pixels otherwise or from the first scanline that does not start with 2, 2.
constexpr long kMinRleWidth = 8, kMaxRleWidth = 32768;

class Cursor {
public:
    Cursor(std::span<const unsigned char> bytes, size_t offset) : bytes_(bytes), offset_(offset) {}
    bool has(size_t n) const { return offset_ + n <= bytes_.size(); }
    unsigned char next() { return bytes_[offset_++]; }
    void skip(size_t n) { offset_ += n; }
    size_t left() const { return bytes_.size() - offset_; }

private:
    std::span<const unsigned char> bytes_;
    size_t offset_;
};

}  // namespace

void checkRadianceData(std::span<const unsigned char> bytes, const std::string& name) {
    // The header: lines up to an empty one, then "-Y height +X width".
    size_t offset = 0;
    auto line = [&](std::string& out) {
        const auto* end = static_cast<const unsigned char*>(std::memchr(bytes.data() + offset, '\n', bytes.size() - offset));
        if (!end) return false;
        out.assign(reinterpret_cast<const char*>(bytes.data() + offset), static_cast<size_t>(end - (bytes.data() + offset)));
        offset = static_cast<size_t>(end - bytes.data()) + 1;
        return true;
    };
    std::string text;
    if (offset >= bytes.size() || !line(text) || (text != "#?RADIANCE" && text != "#?RGBE")) return;
    do {
        if (!line(text)) return;
    } while (!text.empty());
    if (!line(text) || text.rfind("-Y ", 0) != 0) return;
    char* rest = nullptr;
    const long height = std::strtol(text.c_str() + 3, &rest, 10);
    while (*rest == ' ') ++rest;
    if (std::strncmp(rest, "+X ", 3) != 0) return;
    const long width = std::strtol(rest + 3, nullptr, 10);
    if (width <= 0 || height <= 0 || width > (1 << 24) || height > (1 << 24)) return;

    const auto w = static_cast<size_t>(width), h = static_cast<size_t>(height);
    auto truncated = [&](size_t scanline) {
        return ProbeError("probe '" + name + "' is truncated: its pixel data ends in scanline " + std::to_string(scanline) +
                          " of " + std::to_string(h) + " (" + std::to_string(width) + "x" + std::to_string(height) + ")");
    };
    Cursor at(bytes, offset);
    auto flatFrom = [&](size_t scanline, size_t pixelsRead) {
        if (at.left() < 4 * (w * h - pixelsRead)) throw truncated(scanline + at.left() / (4 * w));
    };
    if (width < kMinRleWidth || width >= kMaxRleWidth) return flatFrom(0, 0);
    for (size_t y = 0; y < h; ++y) {
        if (!at.has(4)) throw truncated(y);
        const unsigned char c1 = at.next(), c2 = at.next(), hi = at.next();
        if (c1 != 2 || c2 != 2 || (hi & 0x80)) {
            at.skip(1);
            return flatFrom(0, 1);  // stb restarts at pixel 1 of the image
        }
        const size_t length = (size_t{hi} << 8) | at.next();
        if (length != w) return;  // stb refuses it by name
        for (int channel = 0; channel < 4; ++channel) {
            size_t x = 0;
            while (x < w) {
                if (!at.has(1)) throw truncated(y);
                size_t count = at.next();
                if (count > 128) {
                    count -= 128;
                    if (!at.has(1)) throw truncated(y);
                    at.skip(1);
                } else {
                    if (!at.has(count)) throw truncated(y);
                    at.skip(count);
                }
                if (count == 0 || count > w - x) {
                    throw ProbeError("probe '" + name + "' is corrupt: a run of " + std::to_string(count) + " in scanline " +
                                     std::to_string(y) + " where " + std::to_string(w - x) + " pixels are left");
                }
                x += count;
            }
        }
    }
}

}  // namespace phantom::sh
