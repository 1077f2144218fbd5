#include "engine/scene/gltf_data_uris.h"

#include "engine/scene/mesh.h"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

namespace phantom::scene {
namespace {

bool isBase64(unsigned char c) { return std::isalnum(c) || c == '+' || c == '/' || c == '='; }

std::string hexByte(unsigned char c) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%02x", c);
    return text;
}

}  // namespace

void checkGltfDataUris(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".gltf") return;
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    static const std::string kPrefix = "\"data:";
    static const std::string kBase64 = ";base64,";
    for (size_t uri = text.find(kPrefix); uri != std::string::npos; uri = text.find(kPrefix, uri + 1)) {
        const size_t close = text.find('"', uri + 1);
        const size_t marker = text.find(kBase64, uri);
        if (marker == std::string::npos || (close != std::string::npos && marker > close)) continue;
        const size_t end = close == std::string::npos ? text.size() : close;
        for (size_t i = marker + kBase64.size(); i < end; ++i) {
            const auto c = static_cast<unsigned char>(text[i]);
            if (!isBase64(c)) {
                throw MeshError("mesh '" + path.string() + "': the base64 data URI at byte " + std::to_string(uri + 1) +
                                " has an invalid base64 character " + hexByte(c) + " at byte " + std::to_string(i));
            }
        }
    }
}

}  // namespace phantom::scene
