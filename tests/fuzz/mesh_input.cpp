#include "tests/fuzz/fuzz_input.h"

#include "engine/scene/mesh.h"

namespace phantom::fuzz {

Refusal readMeshInput(Bytes bytes, const std::string& extension) {
    try {
        scene::loadMesh(writeInput(bytes, extension));
    } catch (const scene::MeshError& error) {
        return error.what();
    }
    return std::nullopt;
}

}  // namespace phantom::fuzz
