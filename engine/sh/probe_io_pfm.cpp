#include "engine/sh/probe_io_pfm.h"

#include "engine/sh/probe_io.h"

#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace phantom::sh {
namespace {

constexpr long kMaxSide = 1 << 16;

// The header's tokens are separated by any whitespace; the data starts after the single whitespace
// character that ends the scale.
class Header {
public:
    Header(const std::vector<char>& bytes, const std::string& name) : bytes_(bytes), name_(name) {}
    std::string token() {
        while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) ++at_;
        const size_t begin = at_;
        while (at_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[at_])) && at_ - begin < 64) ++at_;
        if (begin == at_) throw ProbeError("probe '" + name_ + "' is a PFM whose header ends early");
        return std::string(bytes_.data() + begin, at_ - begin);
    }
    size_t dataOffset() const { return at_ + 1; }

private:
    const std::vector<char>& bytes_;
    std::string name_;
    size_t at_ = 0;
};

long side(const std::string& text, const std::string& name, const char* what) {
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (*end != '\0' || value < 2 || value > kMaxSide) {
        throw ProbeError("probe '" + name + "' is a PFM with " + what + " '" + text + "' (expected 2.." +
                         std::to_string(kMaxSide) + ")");
    }
    return value;
}

}  // namespace

Probe readPfm(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Header header(bytes, name);
    const std::string magic = header.token();
    if (magic != "PF" && magic != "Pf") throw ProbeError("probe '" + name + "' is not a PFM (no PF or Pf at its start)");
    const size_t channels = magic == "PF" ? 3 : 1;
    const long width = side(header.token(), name, "width");
    const long height = side(header.token(), name, "height");
    const std::string scaleText = header.token();
    char* end = nullptr;
    const double scale = std::strtod(scaleText.c_str(), &end);
    if (*end != '\0' || !std::isfinite(scale) || scale == 0.0) {
        throw ProbeError("probe '" + name + "' is a PFM with scale '" + scaleText + "' (expected a non-zero number)");
    }
    const bool littleEndian = scale < 0;
    const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
    const size_t need = pixels * channels * sizeof(float);
    if (header.dataOffset() > bytes.size() || bytes.size() - header.dataOffset() < need) {
        throw ProbeError("probe '" + name + "' is truncated: a " + std::to_string(width) + "x" + std::to_string(height) +
                         " PFM needs " + std::to_string(need) + " bytes of pixels");
    }
    Probe probe;
    probe.source = name;
    probe.width = static_cast<uint32_t>(width);
    probe.height = static_cast<uint32_t>(height);
    probe.rgb.resize(3 * pixels);
    const bool swap = littleEndian != (std::endian::native == std::endian::little);
    const char* data = bytes.data() + header.dataOffset();
    for (size_t i = 0; i < pixels; ++i) {
        const size_t x = i % probe.width, fileRow = i / probe.width;
        const size_t target = 3 * ((probe.height - 1 - fileRow) * probe.width + x);
        for (size_t c = 0; c < 3; ++c) {
            uint32_t word = 0;
            std::memcpy(&word, data + (i * channels + (channels == 3 ? c : 0)) * sizeof(float), sizeof(word));
            if (swap) word = __builtin_bswap32(word);
            probe.rgb[target + c] = std::bit_cast<float>(word);
        }
    }
    return probe;
}

}  // namespace phantom::sh
