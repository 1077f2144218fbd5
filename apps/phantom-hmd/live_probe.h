// A scene's live probe through the graph (issue 13, points 3 and 4; docs/live-probe.md): the
// mirror ball unwrapped from the camera image every N frames while the pose is known, projected
// on the async lane, smoothed in time, and each SH-lit object's and receiver's lighting blended
// and turned into its frame on the GPU. The same passes are declared every frame, so the graph's
// structure never changes; a frame that does not measure records no unwrap and no projection.
#pragma once

#include "apps/phantom-hmd/scene_assets.h"
#include "engine/graph/execute.h"
#include "engine/vk/resources.h"
#include "passes/mirror_ball_unwrap.h"
#include "passes/sh_placement.h"
#include "passes/sh_projection.h"
#include "passes/sh_smoothing.h"

#include <optional>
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
    // Binds the imports of the graph declared last.
    void bind(graph::Executor& executor) const;
    uint64_t measurements() const { return measurements_; }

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
    uint64_t frame_ = 0;
    uint64_t measurements_ = 0;
};

}  // namespace phantom::apps
