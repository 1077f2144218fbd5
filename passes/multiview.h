// Stereo as multiview: a pass built with a view mask draws every view of its per-view attachments in
// one rendering pass, each view reading its own matrices from the camera state by gl_ViewIndex.
// A shader that samples per-view images has a multiview build (shaders/include/view_images.glsl)
// that reads its view's layer; a pass picks it with shaderForViews.
#pragma once

#include <cstdint>
#include <string>

namespace phantom::passes {

// The view mask of `views` views (0, no multiview, for one).
inline uint32_t viewMaskOf(uint32_t views) { return views > 1 ? (1u << views) - 1 : 0u; }

// "NAME.EXT" or, with a view mask, its multiview build "NAME.multiview.EXT".
inline std::string shaderForViews(const std::string& name, uint32_t viewMask) {
    if (viewMask == 0) return name;
    const size_t dot = name.rfind('.');
    return name.substr(0, dot) + ".multiview" + name.substr(dot);
}

}  // namespace phantom::passes
