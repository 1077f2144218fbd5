// A scene too large for the device, refused when it is loaded rather than failing (or, for a
// shadow volume, being cut short) mid-run: every buffer the scene puts on the device against
// maxStorageBufferRange where a shader binds it as storage and against maxMemoryAllocationSize,
// and all of them together against the device's memory heaps. The message names the object, the
// buffer, its size and the limit with its name.
#pragma once

#include "apps/phantom-hmd/scene_assets.h"
#include "engine/vk/context.h"

namespace phantom::apps {

// Throws std::invalid_argument (exit 1) naming what does not fit and the limit.
void checkSceneFitsDevice(const vk::Context& context, const SceneAssets& assets, uint32_t framesInFlight);

}  // namespace phantom::apps
