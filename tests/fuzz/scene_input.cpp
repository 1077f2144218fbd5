#include "tests/fuzz/fuzz_input.h"

#include "engine/scene/scene_file.h"

namespace phantom::fuzz {

Refusal readSceneInput(Bytes bytes) {
    const std::string text(bytes.begin(), bytes.end());
    try {
        scene::parseScene(text, std::filesystem::path(PHANTOM_SOURCE_DIR) / "apps/phantom-hmd/scenes/fuzz_input.json");
    } catch (const scene::SceneError& error) {
        return error.what();
    }
    return std::nullopt;
}

}  // namespace phantom::fuzz
