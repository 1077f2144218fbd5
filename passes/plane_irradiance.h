// Irradiance on a plane: a grid of points lit by every light of a light buffer (lights.glsl's
// lightIrradiance, unshadowed). A measuring pass: tests and benchmarks compare what a surface
// receives from different light sets (the fire's K groups against all its particles).
//   plane_irradiance:IRRADIANCE (named after the buffer it writes)
//                      reads: lights (GpuLight records)   writes: irradiance (width x height vec4, rgb)
//   records: one dispatch of plane_irradiance.comp, one thread per point
#pragma once

#include "engine/graph/builder.h"
#include "engine/vk/pipelines.h"

#include <glm/vec3.hpp>

namespace phantom::passes {

struct PlaneGrid {
    glm::vec3 origin{0.0f};  // the corner; point (x, y) is origin + (x + 0.5) / width * axisU + (y + 0.5) / height * axisV
    glm::vec3 axisU{1.0f, 0.0f, 0.0f};
    glm::vec3 axisV{0.0f, 0.0f, 1.0f};
    glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit
    uint32_t width = 32;
    uint32_t height = 32;
};

class PlaneIrradiancePass {
public:
    explicit PlaneIrradiancePass(const vk::Context& context);

    static VkDeviceSize bufferBytes(const PlaneGrid& grid) { return VkDeviceSize{grid.width} * grid.height * 16; }

    graph::BufferRef add(graph::GraphBuilder& graph, graph::BufferRef lights, uint32_t lightCount,
                           graph::BufferRef irradiance, const PlaneGrid& grid);

private:
    vk::PipelineLayout layout_;
    vk::Pipeline pipeline_;
};

}  // namespace phantom::passes
