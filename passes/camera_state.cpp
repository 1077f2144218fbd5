#include "passes/camera_state.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace phantom::passes {

using namespace phantom::graph;

GpuCameraState gpuCameraState(const CameraState& state) {
    if (state.viewCount < 1 || state.viewCount > kMaxCameraViews) {
        throw std::invalid_argument("camera state: " + std::to_string(state.viewCount) + " views (1.." +
                                    std::to_string(kMaxCameraViews) + ")");
    }
    GpuCameraState gpu{};
    for (uint32_t v = 0; v < kMaxCameraViews; ++v) {
        // A view beyond the count repeats the last one, so a shader never reads an unset matrix.
        const ViewCamera& view = state.views[std::min(v, state.viewCount - 1)];
        GpuViewState& out = gpu.views[v];
        out.viewFromWorld = glm::mat4(view.viewFromWorld);
        out.clipFromView = glm::mat4(view.clipFromView);
        out.clipFromWorld = glm::mat4(view.clipFromView * view.viewFromWorld);
        out.position = glm::vec4(glm::dvec3(glm::inverse(view.viewFromWorld)[3]), 1.0f);
    }
    gpu.clock = glm::vec4(static_cast<float>(state.seconds), 0.0f, 0.0f, 0.0f);
    gpu.flags = glm::uvec4(state.visibility == CameraVisibility::Lost ? 0u : 1u, static_cast<uint32_t>(state.visibility),
                           state.viewCount, state.poseSequence);
    return gpu;
}

CameraState fixedCamera(const glm::dmat4& viewFromWorld, const glm::dmat4& clipFromView) {
    CameraState state;
    for (ViewCamera& view : state.views) view = {viewFromWorld, clipFromView};
    return state;
}

BufferRef addCameraStateUpload(GraphBuilder& graph, const CameraState& state) {
    const GpuCameraState gpu = gpuCameraState(state);
    BufferRef buffer = graph.createBuffer("camera_state", sizeof(GpuCameraState));
    graph.addPass("camera_state", QueueClass::Graphics, false, [&](PassBuilder& pass) {
        buffer = pass.write(buffer, Access::TransferDst);
        return [gpu, buffer](PassContext& ctx) {
            vkCmdUpdateBuffer(ctx.cmd, ctx.buffer(buffer), 0, sizeof(gpu), &gpu);
        };
    });
    return buffer;
}

CameraStateSlots::CameraStateSlots(const vk::Context& context, uint32_t slots) {
    for (uint32_t i = 0; i < slots; ++i) {
        buffers_.emplace_back(context,
                              vk::BufferInfo{sizeof(GpuCameraState), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::HostAccess::Upload, {}},
                              "camera_state#" + std::to_string(i));
        ++allocations_;
        write(i, CameraState{});
    }
}

BufferRef CameraStateSlots::import(GraphBuilder& graph) {
    ImportDesc desc;
    desc.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    // Written by the host before the submit that reads it (a submit makes host writes visible).
    desc.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT};
    const BufferRef ref = graph.importBuffer("camera_state", sizeof(GpuCameraState), desc);
    id_ = ref.id;
    return ref;
}

void CameraStateSlots::bind(Executor& executor, uint32_t slot) const {
    executor.bindBuffer(id_, buffers_.at(slot).handle());
}

void CameraStateSlots::write(uint32_t slot, const CameraState& state) {
    const GpuCameraState gpu = gpuCameraState(state);
    std::memcpy(buffers_.at(slot).mapped(), &gpu, sizeof(gpu));
}

GpuCameraState CameraStateSlots::read(uint32_t slot) const {
    GpuCameraState gpu;
    std::memcpy(&gpu, buffers_.at(slot).mapped(), sizeof(gpu));
    return gpu;
}

}  // namespace phantom::passes
