#include "engine/io/atomic_file.h"

#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace phantom::io {

void writeThroughTemporary(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path& temporary)>& write) {
    // The extension stays last: some writers pick their format by it.
    std::filesystem::path temporary = path;
    temporary.replace_extension(".tmp" + std::to_string(::getpid()) + path.extension().string());
    try {
        write(temporary);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw;
    }
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::filesystem::remove(temporary, error);
        throw std::runtime_error("cannot write '" + path.string() + "': " + error.message());
    }
}

void writeFileAtomically(const std::filesystem::path& path, std::span<const char> bytes) {
    writeThroughTemporary(path, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write '" + path.string() + "': cannot create " + temporary.string());
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (!out.flush()) throw std::runtime_error("cannot write '" + path.string() + "': the disk refused the data");
    });
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
    writeFileAtomically(path, std::span<const char>(text.data(), text.size()));
}

}  // namespace phantom::io
