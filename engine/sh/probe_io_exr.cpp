#include "engine/sh/probe_io_exr.h"

#include "engine/sh/probe_io.h"

#include <algorithm>
#include <cstring>
#include <map>

namespace phantom::sh {
namespace {

constexpr unsigned char kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
constexpr uint32_t kMultipartFlag = 0x1000;

int32_t readInt32(std::span<const unsigned char> bytes, size_t offset) {
    uint32_t value = 0;
    for (int b = 3; b >= 0; --b) value = (value << 8) | bytes[offset + static_cast<size_t>(b)];
    return static_cast<int32_t>(value);
}

// The null-terminated string at `offset`: its length, or nothing when the file ends first.
bool nullTerminated(std::span<const unsigned char> bytes, size_t offset, size_t& length) {
    const void* end = std::memchr(bytes.data() + offset, 0, bytes.size() - offset);
    if (!end) return false;
    length = static_cast<size_t>(static_cast<const unsigned char*>(end) - (bytes.data() + offset));
    return true;
}

// The value sizes of the attribute types OpenEXR reads at their own size, whatever size the file
// states: a wrong stated size leaves OpenEXR reading the next attribute from another place.
const std::map<std::string, int32_t>& fixedSizes() {
    static const std::map<std::string, int32_t> sizes{
        {"box2i", 16},    {"box2f", 16},  {"chromaticities", 32}, {"compression", 1}, {"double", 8},
        {"envmap", 1},    {"float", 4},   {"int", 4},             {"keycode", 28},    {"lineOrder", 1},
        {"m33f", 36},     {"m33d", 72},   {"m44f", 64},           {"m44d", 128},      {"rational", 8},
        {"tiledesc", 9},  {"timecode", 8}, {"v2i", 8},            {"v2f", 8},         {"v2d", 16},
        {"v3i", 12},      {"v3f", 12},    {"v3d", 24},            {"deepImageState", 1}};
    return sizes;
}

// A channel list, which OpenEXR reads up to its terminating empty name: that must be its last byte.
bool channelListFills(std::span<const unsigned char> value) {
    size_t offset = 0;
    for (;;) {
        size_t length = 0;
        if (!nullTerminated(value, offset, length)) return false;
        offset += length + 1;
        if (length == 0) return offset == value.size();
        offset += 16;  // pixel type, linear flag, reserved, x and y sampling
        if (offset > value.size()) return false;
    }
}

// A preview image, which OpenEXR reads as width x height RGBA bytes after its size.
bool previewFills(std::span<const unsigned char> value) {
    if (value.size() < 8) return false;
    const auto width = static_cast<uint32_t>(readInt32(value, 0)), height = static_cast<uint32_t>(readInt32(value, 4));
    return uint64_t{width} * height * 4 + 8 == value.size();
}

void checkDataWindow(std::span<const unsigned char> value, size_t fileBytes, const std::string& name) {
    const int64_t xMin = readInt32(value, 0), yMin = readInt32(value, 4), xMax = readInt32(value, 8), yMax = readInt32(value, 12);
    if (xMax < xMin || yMax < yMin) throw ProbeError("probe '" + name + "': its data window is empty");
    const auto pixels = static_cast<uint64_t>(xMax - xMin + 1) * static_cast<uint64_t>(yMax - yMin + 1);
    const uint64_t limit = std::min(kMaxProbePixels, kMaxExrPixelsPerByte * fileBytes);
    if (pixels > limit) {
        throw ProbeError("probe '" + name + "': its data window is " + std::to_string(xMax - xMin + 1) + "x" +
                         std::to_string(yMax - yMin + 1) + " pixels, more than " +
                         (limit == kMaxProbePixels ? "the 16384x8192 a probe may have"
                                                   : "a file of " + std::to_string(fileBytes) + " bytes can hold"));
    }
}

}  // namespace

void checkExrHeaders(std::span<const unsigned char> bytes, const std::string& name) {
    if (bytes.size() < 8 || std::memcmp(bytes.data(), kMagic, 4) != 0) return;
    const auto flags = static_cast<uint32_t>(readInt32(bytes, 4));
    const auto cutShort = [&] { return ProbeError("probe '" + name + "': its EXR header is cut short"); };
    // Each header is a list of attributes (name, type, size, value) ended by an empty name; a
    // multi-part file's list of headers is ended by an empty header.
    size_t offset = 8;
    for (;;) {
        size_t length = 0;
        if (!nullTerminated(bytes, offset, length)) throw cutShort();
        const bool emptyHeader = length == 0;
        while (length != 0) {
            const std::string attribute(reinterpret_cast<const char*>(bytes.data() + offset), length);
            offset += length + 1;
            size_t typeLength = 0;
            if (!nullTerminated(bytes, offset, typeLength)) throw cutShort();
            const std::string type(reinterpret_cast<const char*>(bytes.data() + offset), typeLength);
            offset += typeLength + 1;
            if (bytes.size() - offset < 4) throw cutShort();
            const int32_t size = readInt32(bytes, offset);
            offset += 4;
            if (size < 0 || static_cast<size_t>(size) > bytes.size() - offset) {
                throw ProbeError("probe '" + name + "': EXR attribute '" + attribute + "' states " + std::to_string(size) +
                                 " bytes, but " + std::to_string(bytes.size() - offset) + " follow it");
            }
            const std::span<const unsigned char> value = bytes.subspan(offset, static_cast<size_t>(size));
            const auto fixed = fixedSizes().find(type);
            const bool fits = fixed != fixedSizes().end() ? size == fixed->second
                              : type == "chlist"          ? channelListFills(value)
                              : type == "preview"         ? previewFills(value)
                                                          : true;
            if (!fits) {
                throw ProbeError("probe '" + name + "': EXR attribute '" + attribute + "' of type " + type + " states " +
                                 std::to_string(size) + " bytes, which its value does not fill exactly");
            }
            if (attribute == "dataWindow" && type == "box2i") checkDataWindow(value, bytes.size(), name);
            offset += static_cast<size_t>(size);
            if (!nullTerminated(bytes, offset, length)) throw cutShort();
        }
        ++offset;  // the null that ends this header
        if (!(flags & kMultipartFlag) || emptyHeader) break;
    }
}

}  // namespace phantom::sh
