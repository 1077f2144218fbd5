// How the real pixels are composited under virtual light (docs/lights.md; written by the shading
// pass, passes/light_shading.h):
//   brighten:        C = D + D clamp(S, 0, 1) on phantoms, D elsewhere
//   darken/restore:  C = D (F + (1 - F) clamp(S, 0, 1)) on phantoms, F D elsewhere
#pragma once

namespace phantom::passes {

struct RealCompositeMode {
    enum class Kind { Brighten, DarkenRestore } kind = Kind::Brighten;
    float ambient = 1.0f;  // F, darken/restore only: the pre-darkening the real image is given

    // Throws std::invalid_argument when F is not in [0, 1].
    void validate() const;
};

}  // namespace phantom::passes
