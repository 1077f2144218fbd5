// What the virtual-fire cases share: a small fire over a floor, the GPU frame that simulates it,
// groups it into K lights for each K asked and measures the floor's irradiance under each light
// set, read back to the host; and the CPU reference's view of the same fire.
#pragma once

#include "apps/phantom-conformance/conformance_case.h"
#include "engine/reference/fire_reference.h"
#include "passes/fire_params.h"
#include "passes/light_types.h"
#include "passes/plane_irradiance.h"

#include <vector>

namespace phantom::conformance {

// A fire of `particles` particles, 0.5 m above the floor (y = 0; a torch), FireParams' default shape.
passes::FireParams smallFire(uint32_t particles, uint32_t seed);
// The floor under it: 1.6 m square, 24 x 24 points, normal +Y.
passes::PlaneGrid floorUnderFire();
// The first frame time from `from` on (in 1/16 s steps) at which no particle is within 1e-4 of a
// life of its birth or death, so float and double agree on every particle's generation.
double safeFireTime(const passes::FireParams& fire, double from = 1.25);

struct FireFrame {
    std::vector<passes::GpuParticle> particles;
    std::vector<std::vector<passes::GpuLight>> lights;   // per entry of `groupCounts`
    std::vector<std::vector<glm::vec4>> irradiance;      // per entry of `groupCounts`, when measured
};

// One frame: particles at `seconds`, the lights for each K of `groupCounts`, and the floor's
// irradiance under each when `measureFloor`.
FireFrame runFireFrame(vk::Context& context, const passes::FireParams& fire, double seconds,
                       const std::vector<uint32_t>& groupCounts, bool measureFloor);

std::vector<reference::FireParticle> toReference(const std::vector<passes::GpuParticle>& particles);
std::vector<glm::dvec3> toDouble(const std::vector<glm::vec4>& irradiance);
std::vector<glm::dvec3> floorPoints(const passes::PlaneGrid& grid);

}  // namespace phantom::conformance
