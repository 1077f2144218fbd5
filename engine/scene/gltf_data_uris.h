// The base64 data URIs a glTF file embeds its buffers in, checked before the importer decodes
// them: assimp's glTF importer refuses an invalid character but leaks the buffer it was filling
// (found by tests/fuzz).
#pragma once

#include <filesystem>

namespace phantom::scene {

// Throws MeshError naming the file, the byte offset and the character when a `data:...;base64,`
// string of a .gltf file holds anything but the base64 alphabet and its padding. Other files are
// left to the importer.
void checkGltfDataUris(const std::filesystem::path& path);

}  // namespace phantom::scene
