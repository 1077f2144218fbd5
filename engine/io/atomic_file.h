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

// For an output written over a whole run (a video): the temporary beside `path` to fill, named
// NAME.tmpPID.EXT (the extension stays last: some writers pick their format by it), and the rename
// onto `path` once it is whole. commitTemporary throws std::runtime_error naming `path` and removes
// the temporary when the rename fails.
std::filesystem::path temporaryPathFor(const std::filesystem::path& path);
void commitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& path);

void writeFileAtomically(const std::filesystem::path& path, std::span<const char> bytes);
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace phantom::io
