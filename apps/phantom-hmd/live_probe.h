// A scene's live probe through the graph (issue 13, points 3 to 5; docs/live-probe.md): the
// mirror ball unwrapped from the camera image every N frames while the pose is known, projected
// on the async lane, smoothed in time, and each SH-lit object's and receiver's lighting blended
// and turned into its frame on the GPU. The same passes are declared every frame, so the graph's
// structure never changes; a frame that does not measure records no unwrap and no projection.
// A lat-long sequence (probe.input) takes the unwrap's place: frame n's file is read on the CPU
// when the graph is declared and uploaded by the frame's transfer lane.
// With a sun threshold, each measured lat-long is also read back; once its frame slot comes round
// again its sun is extracted on the CPU and becomes the scene's sun light from the next graph on.
#pragma once

#include "apps/phantom-hmd/scene_assets.h"
#include "engine/graph/execute.h"
#include "engine/vk/resources.h"
#include "passes/mirror_ball_unwrap.h"
#include "passes/sh_placement.h"
#include "passes/sh_projection.h"
#include "passes/sh_smoothing.h"
#include "engine/sh/irradiance.h"

#include <optional>
#include <string>
#include <vector>

namespace phantom::apps {

struct LiveLighting {
    std::vector<std::optional<graph::BufferRef>> objects;  // per scene object; none: not SH-lit
    std::vector<graph::BufferRef> receivers;
};

class LiveProbe {
public:
    LiveProbe(vk::Context& context, const SceneAssets& assets, uint32_t framesInFlight);

    // Declares the frame's live-probe passes. `poseKnown`: tracking gave a pose for this frame (a
    // frame without one does not measure: the ball's place in the image is not known).
    LiveLighting add(graph::GraphBuilder& graph, graph::ImageRef camera, graph::BufferRef cameraState, bool poseKnown);
    // Takes the sun from the slot's last measurement (its frame has completed: call after
    // Executor::beginFrame returned `slot`), then binds the imports of the graph declared last.
    void prepare(graph::Executor& executor, uint32_t slot);
    // Writes the sun light as of the graph declared last into `lights` (scene lights placed for the
    // frame): its direction and irradiance, or no light while no sun was found.
    void placeSun(std::vector<passes::GpuLight>& lights) const;
    uint64_t measurements() const { return measurements_; }
    // "N measurements" and the sun's direction (world, towards it) and irradiance if found.
    std::string summary() const;

private:
    struct Import {
        uint32_t id = 0;
        VkBuffer buffer = VK_NULL_HANDLE;
    };

    const SceneAssets& assets_;
    passes::MirrorBallUnwrapPass unwrap_;
    passes::ShProjectionPass projection_;
    passes::ShSmoothingPass smoothing_;
    passes::ShPlacementPass placement_;
    vk::Buffer state_;
    std::vector<vk::Buffer> objectPlacements_;    // per scene object (empty buffers for unlit ones)
    std::vector<vk::Buffer> receiverPlacements_;
    std::vector<Import> imports_;
    // A lat-long sequence: the staging buffer per slot, the frame read for the graph declared last.
    std::vector<vk::Buffer> staging_;
    uint32_t stagingId_ = ~0u;
    std::vector<float> pendingTexels_;  // rgba; empty: no new frame
    uint64_t frame_ = 0;
    uint64_t measurements_ = 0;
    // The sun: a read-back lat-long per slot, whether the slot's last frame measured, what was found.
    std::vector<vk::Buffer> readbacks_;
    std::vector<bool> slotMeasured_;
    uint32_t readbackId_ = ~0u;
    bool measuredInBuild_ = false;
    std::optional<sh::DirectionalLight> sun_;      // the newest found (world frame)
    std::optional<sh::DirectionalLight> builtSun_; // as the graph declared last saw it
};

}  // namespace phantom::apps
