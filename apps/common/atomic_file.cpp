#include "apps/common/atomic_file.h"

#include <stb/stb_image_write.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>
#include <unistd.h>

namespace phantom::apps {

void writeFileAtomically(const std::filesystem::path& path, std::span<const char> bytes) {
    std::filesystem::path temporary = path;
    temporary += ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write '" + path.string() + "': cannot create " + temporary.string());
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.flush();
        if (!out) {
            std::filesystem::remove(temporary);
            throw std::runtime_error("cannot write '" + path.string() + "': the disk refused the data");
        }
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::filesystem::remove(temporary);
        throw std::runtime_error("cannot write '" + path.string() + "': " + error.message());
    }
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
    writeFileAtomically(path, std::span<const char>(text.data(), text.size()));
}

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
    writeFileAtomically(path, encoded);
}

}  // namespace phantom::apps
