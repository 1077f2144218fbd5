// Outputs are written to a temporary name beside the target and renamed when whole, so a crash or
// an error never leaves a half-written file under the real name (nor a temporary behind).
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <string>

namespace phantom::io {

// `write` fills the temporary it is given (for writers that want a file name, like
// cv::FileStorage); it is renamed onto `path` when `write` returns. Throws std::runtime_error
// naming `path` on any failure; `path` is untouched then.
void writeThroughTemporary(const std::filesystem::path& path,
                           const std::function<void(const std::filesystem::path& temporary)>& write);

void writeFileAtomically(const std::filesystem::path& path, std::span<const char> bytes);
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace phantom::io
