// (e) Two-sided stencil, the primitive of the shadow volumes: a closed box straddling a floor is
// drawn with depth test on and depth writes off, front faces incrementing and back faces
// decrementing (both wrapping). Per pixel the stencil must equal the analytic count from a ray
// cast on the CPU: entries into the box before the floor minus exits before the floor. Only
// pixels on an edge of the expected count may differ, and at most 0.5% of all pixels.
#include "apps/phantom-conformance/cases.h"
#include "engine/vk/pipelines.h"
#include "passes/readback.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/glm.hpp>

#include <algorithm>
#include <cstring>
#include <limits>

namespace phantom::conformance {

using namespace phantom::graph;

namespace {

const glm::vec3 kBoxMin{-0.6f, -0.4f, -0.5f};
const glm::vec3 kBoxMax{0.6f, 0.5f, 0.7f};
constexpr float kFloorExtent = 20.0f;

struct Push {
    glm::mat4 transform;
    glm::vec4 color;
};

VkFormat chooseDepthStencilFormat(const vk::Context& context) {
    for (VkFormat format : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
        const VkFormatFeatureFlags need = VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
        if ((props.optimalTilingFeatures & need) == need) return format;
    }
    throw std::runtime_error("no depth-stencil format with stencil read-back on this device");
}

// Triangles of the box with counter-clockwise winding seen from outside.
std::vector<glm::vec4> boxTriangles() {
    const glm::vec3 lo = kBoxMin, hi = kBoxMax;
    const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                            {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    const int quads[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
    std::vector<glm::vec4> out;
    for (const auto& q : quads) {
        for (int i : {q[0], q[1], q[2], q[0], q[2], q[3]}) out.emplace_back(c[i], 1.0f);
    }
    return out;
}

std::vector<glm::vec4> floorTriangles() {
    const float e = kFloorExtent;
    return {{-e, 0, -e, 1}, {-e, 0, e, 1}, {e, 0, e, 1}, {-e, 0, -e, 1}, {e, 0, e, 1}, {e, 0, -e, 1}};
}

// The stencil count the CPU expects at each pixel centre, from a ray cast in double.
std::vector<uint8_t> expectedCounts(const glm::mat4& viewProjection, uint32_t width, uint32_t height) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(viewProjection));
    std::vector<uint8_t> counts(size_t{width} * height);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const glm::dvec2 ndc{(x + 0.5) / width * 2.0 - 1.0, (y + 0.5) / height * 2.0 - 1.0};
            glm::dvec4 nearPoint = inverse * glm::dvec4(ndc, 0.0, 1.0);
            glm::dvec4 farPoint = inverse * glm::dvec4(ndc, 1.0, 1.0);
            const glm::dvec3 origin = glm::dvec3(nearPoint) / nearPoint.w;
            const glm::dvec3 direction = glm::dvec3(farPoint) / farPoint.w - origin;
            double floorT = std::numeric_limits<double>::infinity();
            if (direction.y < 0) {
                const double t = -origin.y / direction.y;
                const glm::dvec3 hit = origin + t * direction;
                if (std::abs(hit.x) <= kFloorExtent && std::abs(hit.z) <= kFloorExtent) floorT = t;
            }
            double enter = 0.0, exit = std::numeric_limits<double>::infinity();
            for (int axis = 0; axis < 3; ++axis) {
                const double t0 = (kBoxMin[axis] - origin[axis]) / direction[axis];
                const double t1 = (kBoxMax[axis] - origin[axis]) / direction[axis];
                enter = std::max(enter, std::min(t0, t1));
                exit = std::min(exit, std::max(t0, t1));
            }
            int count = 0;
            if (enter <= exit) count = (enter < floorT ? 1 : 0) - (exit < floorT ? 1 : 0);
            counts[size_t{y} * width + x] = static_cast<uint8_t>(count & 0xff);
        }
    }
    return counts;
}

bool onEdge(const std::vector<uint8_t>& counts, uint32_t width, uint32_t height, uint32_t x, uint32_t y) {
    const uint8_t centre = counts[size_t{y} * width + x];
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = static_cast<int>(x) + dx, ny = static_cast<int>(y) + dy;
            if (nx < 0 || ny < 0 || nx >= static_cast<int>(width) || ny >= static_cast<int>(height)) continue;
            if (counts[size_t(ny) * width + size_t(nx)] != centre) return true;
        }
    }
    return false;
}

vk::Buffer uploadVertices(const vk::Context& context, const std::vector<glm::vec4>& vertices, const std::string& name) {
    vk::Buffer buffer(context, {vertices.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                vk::HostAccess::Upload, {}},
                      name);
    std::memcpy(buffer.mapped(), vertices.data(), vertices.size() * sizeof(glm::vec4));
    return buffer;
}

}  // namespace

CaseResult runTwoSidedStencil(vk::Context& context) {
    const uint32_t width = 240, height = 180;
    const VkFormat format = chooseDepthStencilFormat(context);
    glm::mat4 projection = glm::perspectiveRH_ZO(glm::radians(50.0f), float(width) / float(height), 0.1f, 100.0f);
    projection[1][1] *= -1.0f;  // Vulkan's framebuffer y points down
    const glm::mat4 view = glm::lookAtRH(glm::vec3(0.9f, 1.6f, 3.2f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    const glm::mat4 viewProjection = projection * view;

    const std::vector<glm::vec4> floor = floorTriangles(), box = boxTriangles();
    vk::Buffer floorBuffer = uploadVertices(context, floor, "floor");
    vk::Buffer boxBuffer = uploadVertices(context, box, "box");
    vk::Buffer readback(context, {VkDeviceSize{width} * height, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  vk::HostAccess::Readback, {}},
                        "stencil_readback");

    vk::PipelineLayout layout(context, {}, sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT, "stencil.layout");
    vk::GraphicsPipelineDesc depthDesc;
    depthDesc.vertexShader = "positions.vert";
    depthDesc.vertexInput = {sizeof(glm::vec4), {VK_FORMAT_R32G32B32A32_SFLOAT}};
    depthDesc.depthTest = depthDesc.depthWrite = true;
    depthDesc.depthFormat = depthDesc.stencilFormat = format;
    vk::Pipeline floorPipeline(context, layout, depthDesc, "floor_depth");
    vk::GraphicsPipelineDesc volumeDesc = depthDesc;
    volumeDesc.depthWrite = false;
    volumeDesc.stencilTest = true;
    volumeDesc.stencilFront = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_WRAP, VK_STENCIL_OP_KEEP,
                               VK_COMPARE_OP_ALWAYS, 0xff, 0xff, 0};
    volumeDesc.stencilBack = volumeDesc.stencilFront;
    volumeDesc.stencilBack.passOp = VK_STENCIL_OP_DECREMENT_AND_WRAP;
    vk::Pipeline volumePipeline(context, layout, volumeDesc, "box_stencil");

    auto draw = [&](const vk::Pipeline& pipeline, BufferRef vertexBuffer, uint32_t count) {
        return [&pipeline, &layout, viewProjection, vertexBuffer, count](PassContext& ctx) {
            Push push{viewProjection, glm::vec4(1.0f)};
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.handle());
            vkCmdPushConstants(ctx.cmd, layout.handle(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
            VkBuffer buffer = ctx.buffer(vertexBuffer);
            VkDeviceSize offset = 0;
            vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &buffer, &offset);
            vkCmdDraw(ctx.cmd, count, 1, 0, 0);
        };
    };

    GraphBuilder graph;
    ImportDesc vertexImport;
    vertexImport.bufferUsage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    BufferRef floorRef = graph.importBuffer("floor", floorBuffer.size(), vertexImport);
    BufferRef boxRef = graph.importBuffer("box", boxBuffer.size(), vertexImport);
    BufferRef readbackRef = graph.importBuffer("stencil_readback", readback.size(), readbackImport());
    ImageRef depth = graph.createImage("depth_stencil", {format, width, height, 1, false});
    ClearValue clear{};
    clear.depthStencil = {1.0f, 0};
    graph.addPass("floor_depth", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(floorRef, Access::VertexBuffer);
        depth = pass.write(depth, Access::DepthStencilAttachment, LoadOp::Clear, clear);
        return draw(floorPipeline, floorRef, static_cast<uint32_t>(floor.size()));
    });
    graph.addPass("box_stencil", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        pass.read(boxRef, Access::VertexBuffer);
        depth = pass.write(depth, Access::DepthReadStencilWrite);
        return draw(volumePipeline, boxRef, static_cast<uint32_t>(box.size()));
    });
    graph.markOutput(passes::addReadback(graph, "copy_stencil", depth, readbackRef, VK_IMAGE_ASPECT_STENCIL_BIT));
    runOneFrame(context, graph.take(), [&](Executor& executor) {
        executor.bindBuffer(floorRef.id, floorBuffer.handle());
        executor.bindBuffer(boxRef.id, boxBuffer.handle());
        executor.bindBuffer(readbackRef.id, readback.handle());
    });

    const std::vector<uint8_t> expected = expectedCounts(viewProjection, width, height);
    const auto* stencil = static_cast<const uint8_t*>(readback.mapped());
    size_t mismatched = 0, offEdge = 0, inside = 0;
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const size_t i = size_t{y} * width + x;
            inside += expected[i] == 1 ? 1 : 0;
            if (stencil[i] == expected[i]) continue;
            ++mismatched;
            if (!onEdge(expected, width, height, x, y)) ++offEdge;
        }
    }
    CaseResult result;
    result.error = static_cast<double>(mismatched) / (width * height);
    result.tolerance = 0.005;
    result.passed = offEdge == 0 && result.error <= result.tolerance && inside > 0;
    result.detail = std::to_string(inside) + " px inside the volume, " + std::to_string(mismatched) +
                    " px differ (" + std::to_string(offEdge) + " off an edge), format " + std::to_string(format);
    return result;
}

}  // namespace phantom::conformance
