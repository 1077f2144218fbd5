#include "engine/io/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace phantom::io {
namespace {

std::runtime_error writeError(const std::filesystem::path& path, const std::string& step, int error) {
    return std::runtime_error("cannot write '" + path.string() + "': " + step + ": " + std::strerror(error));
}

// Every byte, through short writes and interruptions (a stop signal lands in the middle of one).
void writeAll(int fd, std::span<const char> bytes, const std::filesystem::path& path) {
    size_t written = 0;
    while (written < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw writeError(path, "writing " + std::to_string(bytes.size()) + " bytes", errno);
        written += static_cast<size_t>(n);
    }
}

// The rename is durable only once the directory entry is on disk; a failure here is not the
// file's, which is whole under its name, so it is ignored.
void syncDirectory(const std::filesystem::path& path) {
    const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : ".";
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
    std::filesystem::path temporary = path;
    temporary.replace_extension(".tmp" + std::to_string(::getpid()) + path.extension().string());
    return temporary;
}

void commitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& path) {
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error("cannot write '" + path.string() + "': renaming its temporary: " + error.message());
    }
    syncDirectory(path);
}

void writeThroughTemporary(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path& temporary)>& write) {
    const std::filesystem::path temporary = temporaryPathFor(path);
    try {
        write(temporary);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw;
    }
    commitTemporary(temporary, path);
}

void writeFileAtomically(const std::filesystem::path& path, std::span<const char> bytes) {
    writeThroughTemporary(path, [&](const std::filesystem::path& temporary) {
        const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd < 0) throw writeError(path, "creating its temporary '" + temporary.string() + "'", errno);
        try {
            writeAll(fd, bytes, path);
            // A full disk may only show at fsync (delayed allocation) or close (network file systems).
            if (::fsync(fd) != 0) throw writeError(path, "fsync", errno);
        } catch (...) {
            ::close(fd);
            throw;
        }
        if (::close(fd) != 0) throw writeError(path, "close", errno);
    });
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
    writeFileAtomically(path, std::span<const char>(text.data(), text.size()));
}

}  // namespace phantom::io
