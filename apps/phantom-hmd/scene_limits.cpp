#include "apps/phantom-hmd/scene_limits.h"

#include "passes/lit_mesh.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace phantom::apps {
namespace {

// Bytes a (light, occluder) shadow volume may take: every triangle capped and every face of every
// edge extruded, 6 homogeneous vertices each (passes/shadow_silhouette.h's worst case).
uint64_t volumeBytes(const scene::ShadowCaster& caster) {
    return (6 * uint64_t{caster.indices.size() / 3} + 6 * uint64_t{caster.edgeFaces.size()}) * sizeof(glm::vec4);
}

// Vulkan 1.1's largest single allocation; 0 where the device does not say.
uint64_t maxMemoryAllocationSize(const vk::Context& context) {
    VkPhysicalDeviceMaintenance3Properties maintenance{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &maintenance, {}};
    vkGetPhysicalDeviceProperties2(context.physicalDevice(), &properties);
    return maintenance.maxMemoryAllocationSize;
}

std::string mib(uint64_t bytes) {
    const double value = static_cast<double>(bytes) / (1 << 20);
    char text[32];
    std::snprintf(text, sizeof(text), "%.1f MiB", value);
    return text;
}

class Budget {
public:
    explicit Budget(const vk::Context& context)
        : context_(context), limits_(context.properties().limits), maxAllocation_(maxMemoryAllocationSize(context)) {}

    // One buffer: bound as storage (`storage`) it must fit one binding's range.
    void add(const std::string& what, uint64_t bytes, bool storage) {
        if (storage && bytes > limits_.maxStorageBufferRange) {
            refuse(what + " is " + std::to_string(bytes) + " bytes (" + mib(bytes) + "), past " + context_.deviceName() +
                   "'s maxStorageBufferRange of " + std::to_string(limits_.maxStorageBufferRange) + " bytes (" +
                   mib(limits_.maxStorageBufferRange) + ")");
        }
        if (maxAllocation_ > 0 && bytes > maxAllocation_) {
            refuse(what + " is " + std::to_string(bytes) + " bytes (" + mib(bytes) + "), past " + context_.deviceName() +
                   "'s maxMemoryAllocationSize of " + std::to_string(maxAllocation_) + " bytes (" + mib(maxAllocation_) + ")");
        }
        total_ += bytes;
        if (bytes > largest_) {
            largest_ = bytes;
            largestWhat_ = what;
        }
    }

    void checkHeaps() const {
        const VkPhysicalDeviceMemoryProperties& memory = context_.memoryProperties();
        uint64_t heaps = 0;
        for (uint32_t i = 0; i < memory.memoryHeapCount; ++i) heaps += memory.memoryHeaps[i].size;
        if (heaps > 0 && total_ > heaps) {
            refuse("its buffers take " + std::to_string(total_) + " bytes (" + mib(total_) + "; the largest, " + largestWhat_ +
                   ", " + mib(largest_) + "), past the " + mib(heaps) + " of all " + context_.deviceName() + "'s memory heaps");
        }
    }

private:
    [[noreturn]] static void refuse(const std::string& problem) {
        throw std::invalid_argument("the scene is too large for the device: " + problem);
    }

    const vk::Context& context_;
    const VkPhysicalDeviceLimits& limits_;
    uint64_t maxAllocation_;
    uint64_t total_ = 0, largest_ = 0;
    std::string largestWhat_;
};

void addMesh(Budget& budget, const std::string& what, const scene::Mesh& mesh, const std::optional<scene::ShadowCaster>& caster,
             bool lit, uint32_t shadowVolumes) {
    budget.add("the positions of " + what, mesh.positions.size() * sizeof(glm::vec4), false);
    budget.add("the indices of " + what, mesh.indices.size() * sizeof(uint32_t), false);
    if (lit) budget.add("the lit vertices of " + what, mesh.positions.size() * sizeof(passes::LitVertex), false);
    if (!caster) return;
    budget.add("the occluder positions of " + what, caster->positions.size() * sizeof(glm::vec4), true);
    budget.add("the occluder triangles of " + what, caster->indices.size() * sizeof(uint32_t), true);
    budget.add("the occluder edges of " + what, caster->edges.size() * sizeof(glm::uvec4), true);
    budget.add("the occluder edge faces of " + what, caster->edgeFaces.size() * sizeof(uint32_t), true);
    for (uint32_t v = 0; v < shadowVolumes; ++v) {
        budget.add("the shadow volume of " + what + " (worst case: every triangle capped, every edge extruded)", volumeBytes(*caster), true);
    }
}

}  // namespace

void checkSceneFitsDevice(const vk::Context& context, const SceneAssets& assets, uint32_t framesInFlight) {
    Budget budget(context);
    const auto shadowed = static_cast<uint32_t>(std::count_if(assets.lights.begin(), assets.lights.end(),
                                                              [](const SceneLight& l) { return l.castsShadows; }));
    // Each shadowed light has a volume per occluder in every frame slot (aliasing may share some).
    const uint32_t volumes = static_cast<uint32_t>(std::min<size_t>(shadowed, assets.shadowBudget.value_or(shadowed))) * framesInFlight;
    for (const ScenePhantom& p : assets.phantoms) addMesh(budget, "phantom '" + p.name + "'", p.mesh, p.caster, assets.lit(), volumes);
    for (const SceneObject& o : assets.objects) {
        const std::string what = "object '" + o.name + "'";
        addMesh(budget, what, o.mesh, o.caster, assets.lit(), volumes);
        if (o.bake) budget.add("the baked transfer of " + what, o.bake->payload.size() * sizeof(float), true);
    }
    for (const SceneReceiver& r : assets.receivers) {
        budget.add("the baked ratios of receiver '" + assets.phantoms[r.phantom].name + "'", r.bake.payload.size() * sizeof(float), true);
    }
    budget.checkHeaps();
}

}  // namespace phantom::apps
