// The fire's description and particle record live in engine/lighting/fire_params.h, below the
// passes and the CPU reference; the passes name them as their own.
#pragma once

#include "engine/lighting/fire_params.h"

namespace phantom::passes {

using lighting::checkFireGroups;
using lighting::checkFireParams;
using lighting::checkFireTime;
using lighting::FireParams;
using lighting::fireLivesElapsed;
using lighting::GpuParticle;

}  // namespace phantom::passes
