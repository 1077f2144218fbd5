// Virtual fire (issue 4, point 8): bad input is refused with a clear error naming the value, before
// anything is recorded: K = 0, N = 0, K > N, a NaN emitter position, a negative frame time.
#include "apps/phantom-conformance/cases.h"
#include "apps/phantom-conformance/fire_scene.h"
#include "passes/fire_groups.h"
#include "passes/fire_particles.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace phantom::conformance {

namespace {

// True when `attempt` throws std::invalid_argument whose message contains `expected`.
template <typename Attempt>
bool refuses(Attempt&& attempt, const std::string& expected, std::string& messages) {
    try {
        attempt();
    } catch (const std::invalid_argument& e) {
        messages += std::string(e.what()) + "; ";
        return std::string(e.what()).find(expected) != std::string::npos;
    }
    messages += "(accepted: " + expected + "); ";
    return false;
}

}  // namespace

CaseResult runFireBadInput(vk::Context& context) {
    passes::FireParticlesPass particlesPass(context);
    passes::FireGroupsPass groupsPass(context);
    const auto groupsOf = [&](const passes::FireParams& fire, uint32_t groups) {
        graph::GraphBuilder graph;
        const graph::BufferRef particles = graph.createBuffer("particles", 32);
        groupsPass.add(graph, particles, graph.createBuffer("lights", 64), fire, groups);
    };
    const auto particlesOf = [&](const passes::FireParams& fire) {
        graph::GraphBuilder graph;
        particlesPass.add(graph, graph.createBuffer("particles", 32), fire);
    };
    passes::FireParams noParticles = smallFire(1024, 1);
    noParticles.particleCount = 0;
    passes::FireParams nanEmitter = smallFire(1024, 1);
    nanEmitter.emitterPosition.y = std::numeric_limits<float>::quiet_NaN();

    std::string messages;
    int refused = 0;
    refused += refuses([&] { groupsOf(smallFire(1024, 1), 0); }, "K = 0", messages);
    refused += refuses([&] { particlesOf(noParticles); }, "N = 0", messages);
    refused += refuses([&] { groupsOf(smallFire(1024, 1), 2048); }, "K = 2048 exceeds the particle count N = 1024", messages);
    refused += refuses([&] { particlesOf(nanEmitter); }, "emitter position component 1 is nan", messages);
    refused += refuses([&] { reference::fireParticles(nanEmitter, 1.0); }, "emitter position component 1 is nan", messages);
    refused += refuses([&] { particlesPass.setTime(-1.0); }, "time -1.0", messages);
    CaseResult result;
    result.error = 6 - refused;
    result.tolerance = 0;
    result.passed = refused == 6;
    result.detail = std::to_string(refused) + " of 6 bad inputs refused: " + messages;
    return result;
}

}  // namespace phantom::conformance
