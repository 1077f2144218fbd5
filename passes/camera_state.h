// The camera state of a frame (issue 9, point 1): per view (up to kMaxCameraViews) the view and
// projection matrices, their product and the camera's position, and the frame's clock and
// visibility. Every scene pass reads its pose-dependent matrices from it (shaders/include/
// camera_state.glsl) and picks its view by gl_ViewIndex; what a draw keeps of its own are scene
// constants (a mesh's world-from-model). Hidden virtual content (tracking lost) is a flag here that
// the shaders honour, so the graph is the same whether tracking holds or not.
//
// Two ways into a graph: CameraStateSlots, one host-visible buffer per frame slot imported and
// written just before submit from the newest pose (the runtime's late latch); or
// addCameraStateUpload, a constant camera written by the frame's own transfer (tests, benches).
#pragma once

#include "engine/graph/builder.h"
#include "engine/graph/execute.h"
#include "engine/vk/resources.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace phantom::passes {

constexpr uint32_t kMaxCameraViews = 2;

enum class CameraVisibility : uint32_t { Tracked = 0, Held = 1, Lost = 2 };

struct ViewCamera {
    glm::dmat4 viewFromWorld{1.0};
    glm::dmat4 clipFromView{1.0};  // the projection
};

struct CameraState {
    std::array<ViewCamera, kMaxCameraViews> views{};
    uint32_t viewCount = 1;
    double seconds = 0;
    CameraVisibility visibility = CameraVisibility::Tracked;  // Lost: virtual content hidden
    uint32_t poseSequence = 0;  // the captured frame whose tracking gave the pose (for read-back checks)
};

// The GPU layout (std430, shaders/include/camera_state.glsl).
struct GpuViewState {
    glm::mat4 viewFromWorld;
    glm::mat4 clipFromView;
    glm::mat4 clipFromWorld;  // computed in double, then rounded
    glm::vec4 position;       // the camera's world position, w 1
};
struct GpuCameraState {
    GpuViewState views[kMaxCameraViews];
    glm::vec4 clock;   // x: seconds
    glm::uvec4 flags;  // x: 1 virtual content visible; y: CameraVisibility; z: view count; w: pose sequence
};
static_assert(sizeof(GpuCameraState) == 448, "camera_state.glsl's block");

GpuCameraState gpuCameraState(const CameraState& state);

// A constant camera: one view (or the same projection for every view of `views`).
CameraState fixedCamera(const glm::dmat4& viewFromWorld, const glm::dmat4& clipFromView);

// Declares the frame's camera state as a buffer written by a transfer pass at the frame's start.
graph::BufferRef addCameraStateUpload(graph::GraphBuilder& graph, const CameraState& state);

// One host-visible camera-state buffer per frame slot. A slot's buffer is written only between
// the host seeing that slot's previous frame complete and submitting its next one.
class CameraStateSlots {
public:
    CameraStateSlots(const vk::Context& context, uint32_t slots);

    graph::BufferRef import(graph::GraphBuilder& graph);  // "camera_state", read by the scene passes
    void bind(graph::Executor& executor, uint32_t slot) const;
    void write(uint32_t slot, const CameraState& state);
    // What the GPU read (or will read) for the slot's frame: the buffer itself, read back.
    GpuCameraState read(uint32_t slot) const;
    uint64_t allocations() const { return allocations_; }

private:
    std::vector<vk::Buffer> buffers_;
    uint32_t id_ = ~0u;
    uint64_t allocations_ = 0;
};

}  // namespace phantom::passes
