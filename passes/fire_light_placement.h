// Virtual fire, step 3: the fire's point lights (simulated in the fire's own frame) written into the
// scene's light buffer, where the lighting passes of the same frame read them, moved into the world.
//   reads:  the fire's group lights (K GpuLight records, fire_groups.h)
//   writes: the scene's light buffer, records first .. first + K - 1 (the others the host wrote)
//   records: one dispatch of K threads
// On the async-compute lane, after the grouping.
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"

#include <glm/mat4x4.hpp>

#include <string>

namespace phantom::passes {

class FireLightPlacementPass {
public:
    explicit FireLightPlacementPass(const vk::Context& context);
    graph::BufferRef add(graph::GraphBuilder& graph, const std::string& name, graph::BufferRef fireLights,
                           graph::BufferRef sceneLights, uint32_t count, uint32_t first, const glm::mat4& worldFromFire);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
