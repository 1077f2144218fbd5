#include "apps/phantom-hmd/scene_frame.h"

#include "engine/track/camera_projection.h"
#include "engine/track/undistort_map.h"
#include "passes/multiview.h"
#include "passes/readback.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace phantom::apps {

using namespace phantom::graph;

namespace {

constexpr VkFormat kLinearFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr VkFormat kDepthStencilFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;

template <typename T>
vk::Buffer hostBuffer(const vk::Context& context, const std::vector<T>& data, VkBufferUsageFlags usage,
                      const std::string& name) {
    vk::Buffer buffer(context, {std::max<VkDeviceSize>(data.size() * sizeof(T), 16), usage, vk::HostAccess::Upload, {}},
                      name);
    std::memcpy(buffer.mapped(), data.data(), data.size() * sizeof(T));
    return buffer;
}

// In stereo each eye by its own calibration's table, the left's first.
std::unique_ptr<passes::CameraUndistortPass> undistortFor(const vk::Context& context, const SceneAssets& assets,
                                                          const std::optional<track::StereoCalibration>& stereo) {
    if (!assets.undistort) return nullptr;
    const track::UndistortMap map = track::computeUndistortMap(assets.calibration);
    std::vector<float> tables = map.sourcePositions;
    if (stereo) {
        const track::UndistortMap right = track::computeUndistortMap(stereo->right);
        tables.insert(tables.end(), right.sourcePositions.begin(), right.sourcePositions.end());
    }
    const VkFormat targets[] = {kLinearFormat, kOutputFormat};
    return std::make_unique<passes::CameraUndistortPass>(context, static_cast<uint32_t>(map.width),
                                                         static_cast<uint32_t>(map.height), tables, targets,
                                                         stereo ? 2u : 1u);
}

glm::dmat4 projectionOf(const track::Calibration& calibration, double nearPlane) {
    return track::projectionFromIntrinsics(calibration.cameraMatrix, calibration.width, calibration.height, nearPlane);
}

passes::ShadowView shadowViewOf(const track::Calibration& calibration, double nearPlane, const glm::dmat4& viewFromWorld) {
    const cv::Matx33d& k = calibration.cameraMatrix;
    return {k(0, 0), k(1, 1), k(0, 2), k(1, 2), static_cast<uint32_t>(calibration.width),
            static_cast<uint32_t>(calibration.height), nearPlane, viewFromWorld};
}

passes::WorldBounds worldBounds(const scene::Mesh& mesh, const glm::dmat4& worldFromModel) {
    passes::WorldBounds bounds{glm::dvec3(std::numeric_limits<double>::max()), glm::dvec3(-std::numeric_limits<double>::max())};
    for (const glm::vec3& p : mesh.positions) {
        const glm::dvec3 w(worldFromModel * glm::dvec4(glm::dvec3(p), 1.0));
        bounds.lo = glm::min(bounds.lo, w);
        bounds.hi = glm::max(bounds.hi, w);
    }
    return bounds;
}

uint32_t lightRecords(const SceneAssets& assets) {
    size_t count = assets.lights.size();
    for (const SceneFire& fire : assets.fires) count += fire.groups;
    return static_cast<uint32_t>(count);
}

}  // namespace

SceneFrame::SceneFrame(vk::Context& context, const SceneAssets& assets, uint32_t framesInFlight,
                       const std::optional<track::StereoCalibration>& stereo)
    : context_(context),
      width_(static_cast<uint32_t>(assets.calibration.width)),
      height_(static_cast<uint32_t>(assets.calibration.height)),
      views_(stereo ? 2 : 1),
      stereo_(stereo),
      bands_(assets.bands),
      projection_(projectionOf(assets.calibration, assets.nearPlane)),
      cameraStates_(context, framesInFlight),
      camera_(context, width_, height_, framesInFlight, passes::PixelLayout::BGR8, views_),
      undistort_(undistortFor(context, assets, stereo)),
      background_(context, kLinearFormat, passes::viewMaskOf(views_), "camera_background"),
      cameraToOutput_(context, kOutputFormat, passes::viewMaskOf(views_), "camera_background"),
      encode_(context, kOutputFormat, passes::viewMaskOf(views_), "output_encode"),
      phantomDepth_(context, kDepthFormat, passes::viewMaskOf(views_)),
      receiverShadow_(context, kLinearFormat, kDepthFormat, passes::viewMaskOf(views_)),
      shLighting_(context, kLinearFormat, kDepthFormat, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, passes::viewMaskOf(views_)),
      assets_(assets),
      outputs_(context, width_, height_, views_, framesInFlight) {
    if (stereo) rightProjection_ = projectionOf(stereo->right, assets.nearPlane);
    for (const ScenePhantom& phantom : assets.phantoms) {
        phantoms_.push_back(upload(phantom.mesh, phantom.worldFromModel, "phantom." + phantom.name, phantom.caster));
    }
    for (const SceneObject& object : assets.objects) {
        GpuObject gpu;
        gpu.mesh = upload(object.mesh, object.worldFromModel, "object." + object.name, object.caster);
        gpu.albedo = glm::vec3(object.albedo);
        if (object.bake) {
            gpu.baked = true;
            gpu.transfer = hostBuffer(context, object.bake->payload, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                      "object." + object.name + ".transfer");
            gpu.lighting = hostBuffer(context, lightingForGpu(object.lighting), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                      "object." + object.name + ".lighting");
            gpu.stride = object.bake->header.floatsPerVertex;
            gpu.bakedBands = object.bake->header.order;
        }
        objects_.push_back(std::move(gpu));
    }
    for (const SceneReceiver& receiver : assets.receivers) {
        GpuReceiver gpu;
        gpu.phantom = receiver.phantom;
        const std::string name = "receiver." + assets.phantoms[receiver.phantom].name;
        gpu.bake = hostBuffer(context, receiver.bake.payload, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, name + ".bake");
        gpu.lighting = hostBuffer(context, lightingForGpu(receiver.lighting), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                  name + ".lighting");
        gpu.bakedBands = receiver.bake.header.order;
        receivers_.push_back(std::move(gpu));
    }
    if (assets.liveProbe) liveProbe_ = std::make_unique<LiveProbe>(context, assets, framesInFlight);
    if (assets.lit()) {
        lighting_ = std::make_unique<passes::MixedRealityLighting>(context, kDepthStencilFormat, kOutputFormat, views_);
        fireParticles_ = std::make_unique<passes::FireParticlesPass>(context);
        fireGroups_ = std::make_unique<passes::FireGroupsPass>(context);
        firePlacement_ = std::make_unique<passes::FireLightPlacementPass>(context);
        lightCount_ = lightRecords(assets);
        for (uint32_t i = 0; i < framesInFlight; ++i) {
            lightBuffers_.push_back(hostBuffer(context, std::vector<passes::GpuLight>(lightCount_),
                                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "lights#" + std::to_string(i)));
        }
    }
}

SceneFrame::GpuMesh SceneFrame::upload(const scene::Mesh& mesh, const glm::dmat4& worldFromModel, const std::string& name,
                                       const std::optional<scene::ShadowCaster>& caster) const {
    std::vector<glm::vec4> positions;
    positions.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) positions.emplace_back(p, 1.0f);
    GpuMesh gpu;
    gpu.positions = hostBuffer(context_, positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, name + ".positions");
    gpu.indices = hostBuffer(context_, mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, name + ".indices");
    gpu.vertexCount = static_cast<uint32_t>(mesh.positions.size());
    gpu.indexCount = static_cast<uint32_t>(mesh.indices.size());
    gpu.worldFromModel = glm::mat4(worldFromModel);
    if (assets_.lit()) {
        std::vector<passes::LitVertex> vertices;
        for (size_t v = 0; v < mesh.positions.size(); ++v) vertices.push_back({mesh.positions[v], mesh.normals[v]});
        gpu.litVertices = hostBuffer(context_, vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, name + ".lit_vertices");
        gpu.bounds = worldBounds(mesh, worldFromModel);
    }
    if (caster) {
        gpu.occluder = std::make_unique<passes::ShadowOccluder>(
            context_, passes::OccluderArrays{caster->positions, caster->indices, caster->edges, caster->edgeFaces}, name);
    }
    return gpu;
}

passes::LitMesh SceneFrame::litMesh(GraphBuilder& graph, const std::string& name, const GpuMesh& mesh, const glm::vec3& color) {
    passes::LitMesh lit;
    lit.vertices = importStatic(graph, name + ".lit_vertices", mesh.litVertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    lit.indices = importStatic(graph, name + ".lit_indices", mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    lit.vertexCount = mesh.vertexCount;
    lit.indexCount = mesh.indexCount;
    lit.worldFromModel = mesh.worldFromModel;
    lit.baseColor = color;
    return lit;
}

BufferRef SceneFrame::importStatic(GraphBuilder& graph, const std::string& name, const vk::Buffer& buffer,
                                     VkBufferUsageFlags usage) {
    ImportDesc desc;
    desc.bufferUsage = usage;
    const BufferRef ref = graph.importBuffer(name, buffer.size(), desc);
    staticImports_.push_back({ref.id, buffer.handle()});
    return ref;
}

GraphDecl SceneFrame::buildGraph(const SceneFrameState& state) {
    GraphBuilder graph(views_);
    staticImports_.clear();
    if (state.viewFromWorld) choiceView_ = *state.viewFromWorld;
    const ImageRef outputRef = outputs_.importOutput(graph);
    const BufferRef readbackRef = outputs_.importReadback(graph);
    cameraStateRef_ = cameraStates_.import(graph);

    const ImageRef camera = camera_.add(graph);
    std::optional<LiveLighting> live;
    if (liveProbe_) live = liveProbe_->add(graph, camera, cameraStateRef_, state.viewFromWorld.has_value());
    ImageRef out;
    if (!lighting_ && !environmentDrawsOnCamera()) {
        out = addRealWorld(graph, camera, outputRef, true);
    } else {
        // The virtual lights' composite samples the camera image itself unless something drew on it
        // or it needs undistorting first.
        ImageRef real = camera;
        if (environmentDrawsOnCamera() || undistort_) {
            real = addRealWorld(graph, camera, graph.createImage("frame_linear", {kLinearFormat, width_, height_, 1, views_ > 1}),
                                false);
        }
        if (environmentDrawsOnCamera()) real = addEnvironment(graph, real, live);
        out = lighting_ ? addVirtualLights(graph, withLiveSun(state), real, outputRef) : encode_.add(graph, real, outputRef);
    }
    graph.markOutput(passes::addReadback(graph, "readback", out, readbackRef));
    return graph.take();
}

SceneFrameState SceneFrame::withLiveSun(const SceneFrameState& state) const {
    SceneFrameState placed = state;
    if (liveProbe_) liveProbe_->placeSun(placed.lights);
    return placed;
}

// With virtual lights too, a baked object's SH light is drawn on the camera image, and the shading
// pass adds the lights to it: the truth lights an object by the probe and the lamps alike.
bool SceneFrame::environmentDrawsOnCamera() const {
    const bool baked = std::any_of(objects_.begin(), objects_.end(), [](const GpuObject& o) { return o.baked; });
    return !receivers_.empty() || (!objects_.empty() && !lighting_) || baked;
}

// The camera image drawn over `target`: decoded by its view as it is sampled, undistorted where asked.
ImageRef SceneFrame::addRealWorld(GraphBuilder& graph, ImageRef camera, ImageRef target, bool intoOutput) {
    if (undistort_) return undistort_->add(graph, camera, target);
    return (intoOutput ? cameraToOutput_ : background_).add(graph, camera, target);
}

// Environment lighting: the receivers' phantom shadows on the camera pixels, and the SH-lit objects
// depth-tested against the phantoms (with virtual lights, the shading pass adds their light to these).
ImageRef SceneFrame::addEnvironment(GraphBuilder& graph, ImageRef frame, const std::optional<LiveLighting>& live) {
    if (!receivers_.empty() || !objects_.empty()) {
        std::vector<passes::PhantomMesh> phantoms;
        for (size_t i = 0; i < phantoms_.size(); ++i) {
            const GpuMesh& mesh = phantoms_[i];
            const std::string name = "phantom" + std::to_string(i);
            phantoms.push_back({importStatic(graph, name + ".positions", mesh.positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT),
                                importStatic(graph, name + ".indices", mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT),
                                mesh.vertexCount, mesh.indexCount, mesh.worldFromModel});
        }
        passes::ColorDepth target{
            frame, phantomDepth_.add(graph, graph.createImage("scene_depth", {kDepthFormat, width_, height_, 1, views_ > 1}),
                                     phantoms, cameraStateRef_)};
        for (size_t i = 0; i < receivers_.size(); ++i) {
            const GpuReceiver& r = receivers_[i];
            const passes::PhantomMesh& mesh = phantoms[r.phantom];
            passes::Receiver receiver;
            receiver.positions = mesh.positions;
            receiver.indices = mesh.indices;
            receiver.bake = importStatic(graph, "receiver" + std::to_string(i) + ".bake", r.bake, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
            receiver.vertexCount = mesh.vertexCount;
            receiver.indexCount = mesh.indexCount;
            receiver.bakedBands = r.bakedBands;
            const BufferRef lighting = live ? live->receivers[i]
                                            : importStatic(graph, "receiver" + std::to_string(i) + ".lighting", r.lighting,
                                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
            target = receiverShadow_.addDepthTested(graph, target, receiver, lighting, mesh.worldFromModel, cameraStateRef_,
                                                    static_cast<uint32_t>(bands_), "receiver_shadow." + std::to_string(i));
        }
        for (size_t i = 0; i < objects_.size(); ++i) {
            const GpuObject& o = objects_[i];
            if (!o.baked) continue;
            const std::string name = "object" + std::to_string(i);
            passes::ShObject object;
            object.positions = importStatic(graph, name + ".positions", o.mesh.positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
            object.indices = importStatic(graph, name + ".indices", o.mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
            object.transfer = importStatic(graph, name + ".transfer", o.transfer, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
            object.vertexCount = o.mesh.vertexCount;
            object.indexCount = o.mesh.indexCount;
            object.transferStride = o.stride;
            object.bakedBands = o.bakedBands;
            const BufferRef lighting = live ? *live->objects[i]
                                            : importStatic(graph, name + ".lighting", o.lighting, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
            const passes::ShDraw draw{o.mesh.worldFromModel, o.albedo, static_cast<uint32_t>(bands_)};
            target = shLighting_.addDepthTested(graph, target, object, lighting, draw, cameraStateRef_,
                                                "sh_vertex_lighting." + std::to_string(i));
        }
        frame = target.color;
    }

    return frame;
}

// The paper's virtual lights and shadows (passes/mixed_reality_lighting.h) over the camera image
// the receivers already darkened, with the fires' group lights placed into this frame's light buffer.
ImageRef SceneFrame::addVirtualLights(GraphBuilder& graph, const SceneFrameState& state, ImageRef camera,
                                         ImageRef output) {
    ImportDesc lightImport;
    lightImport.bufferUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    lightImport.initial = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT};
    BufferRef lights = graph.importBuffer("lights", lightBuffers_[0].size(), lightImport);
    lightBufferId_ = lights.id;

    passes::MixedRealityFrame mr;
    mr.lights = state.lights;
    for (const SceneLight& light : assets_.lights) mr.castsShadows.push_back(light.castsShadows);
    mr.gpuWritten.assign(mr.lights.size(), false);
    fireParticles_->setTime(state.seconds);
    for (size_t f = 0; f < assets_.fires.size(); ++f) {
        const SceneFire& fire = assets_.fires[f];
        const std::string name = "fire" + std::to_string(f);
        const BufferRef particles = fireParticles_->add(
            graph, graph.createBuffer(name + ".particles", {passes::FireParticlesPass::bufferBytes(fire.params.particleCount)}),
            fire.params);
        const BufferRef groups = fireGroups_->add(
            graph, particles, graph.createBuffer(name + ".lights", {passes::FireGroupsPass::bufferBytes(fire.groups)}),
            fire.params, fire.groups);
        lights = firePlacement_->add(graph, name + ".placement", groups, lights, fire.groups,
                                     static_cast<uint32_t>(mr.lights.size()), glm::mat4(fire.worldFromFire));
        mr.lights.resize(mr.lights.size() + fire.groups);  // their records are the GPU's: not for the budget
        mr.castsShadows.resize(mr.lights.size(), false);
        mr.gpuWritten.resize(mr.lights.size(), true);
    }
    mr.lightBuffer = lights;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (size_t i = 0; i < phantoms_.size(); ++i) {
        const GpuMesh& mesh = phantoms_[i];
        mr.phantoms.push_back(litMesh(graph, "phantom" + std::to_string(i), mesh, glm::vec3(1.0f)));
        lo = glm::min(lo, mesh.bounds.lo);
        hi = glm::max(hi, mesh.bounds.hi);
        if (mesh.occluder) {
            mr.occluders.push_back({importStatic(graph, "phantom" + std::to_string(i) + ".occluder", mesh.occluder->buffer(),
                                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT),
                                    mesh.occluder.get(), mesh.worldFromModel, mesh.bounds});
        }
    }
    for (size_t i = 0; i < objects_.size(); ++i) {
        const GpuObject& o = objects_[i];
        mr.objects.push_back(litMesh(graph, "object" + std::to_string(i), o.mesh, o.albedo));
        mr.objects.back().environmentInCamera = o.baked;
        if (o.mesh.occluder) {
            mr.occluders.push_back({importStatic(graph, "object" + std::to_string(i) + ".occluder", o.mesh.occluder->buffer(),
                                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT),
                                    o.mesh.occluder.get(), o.mesh.worldFromModel, o.mesh.bounds});
        }
    }
    mr.view = shadowViewOf(assets_.calibration, assets_.nearPlane, choiceView_);
    if (stereo_) mr.secondView = shadowViewOf(stereo_->right, assets_.nearPlane, track::rightViewFromLeftView(*stereo_, choiceView_));
    mr.cameraState = cameraStateRef_;
    if (assets_.shadowBudget) mr.shadowBudget = *assets_.shadowBudget;
    mr.forcedVolumes = assets_.forcedVolumes;
    mr.focus = phantoms_.empty() ? glm::vec3(0.0f) : glm::vec3((lo + hi) * 0.5);
    mr.objectAmbient = assets_.objectAmbient;
    mr.mode = assets_.compositing;
    mr.cameraLinear = camera;
    mr.frame = output;
    return lighting_->add(graph, mr).frame;
}

void SceneFrame::prepare(Executor& executor, uint32_t slot, const track::CapturedFrame& camera, const SceneFrameState& state) {
    camera_.write(slot, camera.image.data, camera.image.step);
    if (stereo_) camera_.write(slot, camera.right.data, camera.right.step, 1);
    camera_.bind(executor, slot);
    cameraStates_.bind(executor, slot);
    if (liveProbe_) liveProbe_->prepare(executor, slot);
    if (lighting_) {
        const SceneFrameState placed = withLiveSun(state);
        std::memcpy(lightBuffers_[slot].mapped(), placed.lights.data(), placed.lights.size() * sizeof(passes::GpuLight));
        executor.bindBuffer(lightBufferId_, lightBuffers_[slot].handle());
    }
    for (const StaticImport& import : staticImports_) executor.bindBuffer(import.id, import.buffer);
    outputs_.bind(executor, slot);
}

void SceneFrame::latch(uint32_t slot, const LatchedPose& pose) {
    passes::CameraState state;
    state.viewCount = views_;
    state.views[0] = {pose.viewFromWorld.value_or(choiceView_), projection_};
    state.views[1] = stereo_ ? passes::ViewCamera{track::rightViewFromLeftView(*stereo_, state.views[0].viewFromWorld), rightProjection_}
                             : state.views[0];
    state.seconds = pose.seconds;
    state.visibility = pose.viewFromWorld ? pose.visibility : passes::CameraVisibility::Lost;
    state.poseSequence = static_cast<uint32_t>(pose.poseSequence);
    cameraStates_.write(slot, state);
}

const uint8_t* SceneFrame::readback(uint32_t slot) const {
    return outputs_.readback(slot);
}

}  // namespace phantom::apps
