// The light record lives in engine/lighting/light_types.h, below the passes and the CPU reference;
// the passes name it as their own.
#pragma once

#include "engine/lighting/light_types.h"

namespace phantom::passes {

using lighting::GpuLight;
using lighting::LightType;

}  // namespace phantom::passes
