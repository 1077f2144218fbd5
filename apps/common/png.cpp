#include "apps/common/png.h"

#include "engine/io/atomic_file.h"

#include <stb/stb_image_write.h>

#include <stdexcept>
#include <vector>

namespace phantom::apps {

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height, const uint8_t* rgba) {
    std::vector<char> encoded;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<char>*>(context);
        out->insert(out->end(), static_cast<char*>(data), static_cast<char*>(data) + size);
    };
    const int stride = static_cast<int>(width * 4);
    if (!stbi_write_png_to_func(append, &encoded, static_cast<int>(width), static_cast<int>(height), 4, rgba, stride)) {
        throw std::runtime_error("cannot encode '" + path.string() + "' as PNG");
    }
    io::writeFileAtomically(path, encoded);
}

}  // namespace phantom::apps
