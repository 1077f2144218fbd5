// A scene's frame through the graph: the camera frame uploaded (transfer lane) into an sRGB image
// that decodes to linear as it is sampled, drawn (undistorted where asked) as the real world
// behind, or sampled directly by the output or the virtual lights' composite when nothing else
// draws on it; the phantoms into depth; the receivers' phantom shadows multiplied into the camera
// pixels they cover where no phantom is in front; the virtual objects, SH-lit per vertex and
// depth-tested against the phantoms; the linear frame encoded into the sRGB output and read back.
// Every scene pass reads the camera from the frame slot's camera state (passes/camera_state.h),
// written by latch() after the frame is recorded and just before it is submitted, from the newest
// pose: the graph is the same whether tracking holds, is held or is lost.
// Stereo (a stereo calibration given): one graph of two views. Both eyes' camera images are layers
// 0 and 1 of one camera image, each undistorted by its own table, and every scene pass draws both
// eyes with multiview; view 0 is the tracked left camera, view 1 the right one through the
// calibrated extrinsics, each with the projection of its own intrinsics.
#pragma once

#include "apps/phantom-hmd/live_probe.h"
#include "apps/phantom-hmd/output_slots.h"
#include "apps/phantom-hmd/scene_assets.h"
#include "engine/graph/execute.h"
#include "engine/track/capture.h"
#include "engine/track/stereo_calibration.h"
#include "engine/vk/resources.h"
#include "passes/camera_upload.h"
#include "passes/camera_state.h"
#include "passes/camera_undistort.h"
#include "passes/fire_groups.h"
#include "passes/fire_light_placement.h"
#include "passes/fire_particles.h"
#include "passes/fullscreen_image.h"
#include "passes/mixed_reality_lighting.h"
#include "passes/phantom_depth.h"
#include "passes/receiver_shadow.h"
#include "passes/sh_vertex_lighting.h"

#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace phantom::apps {

// What changes from frame to frame and is known when the graph is built.
struct SceneFrameState {
    // The newest pose when the graph is built, for the CPU's choices (lights culled, their scissors,
    // z-pass or z-fail); no value: none yet or lost (the last one known is used). The passes draw
    // with the pose latched later.
    std::optional<glm::dmat4> viewFromWorld;
    std::vector<passes::GpuLight> lights;     // the scene's lights placed for this frame (assets order)
    double seconds = 0;                       // the fires' clock
};

// The pose latched into a frame slot's camera state just before submit.
struct LatchedPose {
    std::optional<glm::dmat4> viewFromWorld;  // no value: virtual content hidden
    passes::CameraVisibility visibility = passes::CameraVisibility::Lost;
    uint64_t poseSequence = 0;
    double seconds = 0;
};

class SceneFrame {
public:
    // `stereo`: the eyes of a stereo input (its left camera is the assets' calibration); none: mono.
    SceneFrame(vk::Context& context, const SceneAssets& assets, uint32_t framesInFlight,
               const std::optional<track::StereoCalibration>& stereo = std::nullopt);

    // The frame's graph for `state`: rebuilt every frame (Executor::updateGraph recompiles only
    // when its structure changed: a light switching z-pass and z-fail; never tracking lost or found).
    graph::GraphDecl buildGraph(const SceneFrameState& state);
    // Writes the camera frame (8-bit BGR; in stereo both eyes) into this slot's staging buffer and the
    // state's lights into its light buffer, and binds the slot's imports of the graph built last.
    void prepare(graph::Executor& executor, uint32_t slot, const track::CapturedFrame& camera, const SceneFrameState& state);
    // Writes the slot's camera state: call from Executor::submitFrame's beforeSubmit.
    void latch(uint32_t slot, const LatchedPose& pose);
    // The slot's camera state as the GPU read it (valid once the slot's frame completed).
    passes::GpuCameraState cameraState(uint32_t slot) const { return cameraStates_.read(slot); }
    uint64_t cameraStateAllocations() const { return cameraStates_.allocations(); }
    // The live probe's measurements and sun, for the run's report (empty without one).
    std::string liveProbeSummary() const { return liveProbe_ ? liveProbe_->summary() : std::string(); }
    // sRGB RGBA8, view after view; valid once the slot's frame completed.
    const uint8_t* readback(uint32_t slot) const;
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    uint32_t views() const { return views_; }

private:
    struct GpuMesh {
        vk::Buffer positions;
        vk::Buffer indices;
        vk::Buffer litVertices;  // positions and normals, for the virtual lights (lit scenes only)
        std::unique_ptr<passes::ShadowOccluder> occluder;
        passes::WorldBounds bounds;
        uint32_t vertexCount = 0;
        uint32_t indexCount = 0;
        glm::mat4 worldFromModel{1.0f};
    };
    struct GpuObject {
        GpuMesh mesh;
        bool baked = false;
        vk::Buffer transfer;
        vk::Buffer lighting;
        uint32_t stride = 0;
        uint32_t bakedBands = 0;
        glm::vec3 albedo{0.8f};
    };
    struct GpuReceiver {
        size_t phantom = 0;
        vk::Buffer bake;
        vk::Buffer lighting;
        uint32_t bakedBands = 0;
    };
    // Each resource the graph imports, with the buffer bound to it every frame.
    struct StaticImport {
        uint32_t id = 0;
        VkBuffer buffer = VK_NULL_HANDLE;
    };

    GpuMesh upload(const scene::Mesh& mesh, const glm::dmat4& worldFromModel, const std::string& name,
                   const std::optional<scene::ShadowCaster>& caster) const;
    // `state` with the live probe's sun light as the graph declared last saw it.
    SceneFrameState withLiveSun(const SceneFrameState& state) const;
    // Whether receivers or SH-lit objects draw on the camera pixels, so they need a frame of their own.
    bool environmentDrawsOnCamera() const;
    graph::ImageRef addRealWorld(graph::GraphBuilder& graph, graph::ImageRef camera, graph::ImageRef target,
                                    bool intoOutput);
    graph::ImageRef addEnvironment(graph::GraphBuilder& graph, graph::ImageRef frame, const std::optional<LiveLighting>& live);
    graph::ImageRef addVirtualLights(graph::GraphBuilder& graph, const SceneFrameState& state, graph::ImageRef camera,
                                        graph::ImageRef output);
    passes::LitMesh litMesh(graph::GraphBuilder& graph, const std::string& name, const GpuMesh& mesh, const glm::vec3& color);
    graph::BufferRef importStatic(graph::GraphBuilder& graph, const std::string& name, const vk::Buffer& buffer,
                                    VkBufferUsageFlags usage);

    vk::Context& context_;
    uint32_t width_;
    uint32_t height_;
    uint32_t views_;
    std::optional<track::StereoCalibration> stereo_;
    int bands_;
    glm::dmat4 projection_;
    glm::dmat4 rightProjection_{1.0};  // stereo: the right eye's
    glm::dmat4 choiceView_{1.0};  // the pose the CPU's choices use: the newest known at build time
    passes::CameraStateSlots cameraStates_;
    graph::BufferRef cameraStateRef_;
    passes::CameraUpload camera_;
    std::unique_ptr<passes::CameraUndistortPass> undistort_;
    passes::FullscreenImagePass background_;        // the camera image into the linear frame
    passes::FullscreenImagePass cameraToOutput_;  // the camera image straight into the output
    passes::FullscreenImagePass encode_;
    passes::PhantomDepthPass phantomDepth_;
    passes::ReceiverShadowPass receiverShadow_;
    passes::ShVertexLightingPass shLighting_;
    // Virtual lights and fire, in lit scenes only.
    const SceneAssets& assets_;
    std::unique_ptr<LiveProbe> liveProbe_;  // scenes with a mirror-ball probe only
    std::unique_ptr<passes::MixedRealityLighting> lighting_;
    std::unique_ptr<passes::FireParticlesPass> fireParticles_;
    std::unique_ptr<passes::FireGroupsPass> fireGroups_;
    std::unique_ptr<passes::FireLightPlacementPass> firePlacement_;
    std::vector<vk::Buffer> lightBuffers_;  // one per frame slot
    uint32_t lightBufferId_ = ~0u;
    uint32_t lightCount_ = 0;  // scene lights, then every fire's groups
    std::vector<GpuMesh> phantoms_;
    std::vector<GpuObject> objects_;
    std::vector<GpuReceiver> receivers_;
    OutputSlots outputs_;
    std::vector<StaticImport> staticImports_;
};

}  // namespace phantom::apps
