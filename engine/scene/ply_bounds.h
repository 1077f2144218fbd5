// The element counts a PLY header declares, checked against the bytes that follow it, before the
// importer reserves memory for them: a header that promises a billion faces in a file of a few
// bytes would otherwise have assimp allocate and loop for each one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace phantom::scene {

// The largest count one PLY element may declare (assimp counts in 32-bit unsigned integers).
constexpr uint64_t kMaxPlyElementCount = (uint64_t{1} << 31) - 1;

// Throws MeshError naming the file, the element and its count when the header declares more
// elements than the rest of the file can hold (every ASCII value takes at least a digit and a
// separator; every binary value its type's size), or more than kMaxPlyElementCount. Files that do
// not start with "ply" are left to the importer.
void checkPlyCounts(const std::filesystem::path& path);

}  // namespace phantom::scene
