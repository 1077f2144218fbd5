// The draw of every full-screen pass (shaders/fullscreen.vert): two triangles whose corners are the
// viewport's, not one larger triangle clipped to it. Clipping is what a multiview pass cannot rely
// on: lavapipe (Mesa 22.3) drops a primitive it has to clip in every view but the first, so a
// stereo frame's right eye lost every full-screen pass.
#pragma once

#include <vulkan/vulkan.h>

namespace phantom::passes {

constexpr uint32_t kFullscreenVertices = 6;

inline void drawFullscreen(VkCommandBuffer cmd) { vkCmdDraw(cmd, kFullscreenVertices, 1, 0, 0); }

}  // namespace phantom::passes
