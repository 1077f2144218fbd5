// Virtual fire (issue 4, point 8): same seed, same image. Two separate runs (own executors, own
// pipelines) of 1024 particles with seed 7 give bit-identical particles, K = 16 lights and floor
// irradiance; seed 8 gives different lights.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/fire_scene.h"

#include <cstring>

namespace phantom::conformance {

namespace {

template <typename T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

CaseResult runFireSameSeedSameImage(vk::Context& context) {
    const double seconds = 2.5;
    const FireFrame first = runFireFrame(context, smallFire(1024, 7), seconds, {16}, true);
    const FireFrame second = runFireFrame(context, smallFire(1024, 7), seconds, {16}, true);
    const FireFrame otherSeed = runFireFrame(context, smallFire(1024, 8), seconds, {16}, true);
    const bool same = sameBits(first.particles, second.particles) && sameBits(first.lights[0], second.lights[0]) &&
                      sameBits(first.irradiance[0], second.irradiance[0]);
    const bool differs = !sameBits(first.lights[0], otherSeed.lights[0]);
    CaseResult result;
    result.error = same ? 0.0 : 1.0;
    result.tolerance = 0.0;
    result.passed = same && differs;
    result.detail = std::string("seed 7 twice: ") + (same ? "bit-identical" : "DIFFERENT") +
                    " particles, lights and floor irradiance; seed 8: " + (differs ? "different lights" : "SAME lights");
    return result;
}

}  // namespace phantom::conformance
