#include "apps/phantom-hmd/scene_frame.h"

#include "engine/track/camera_projection.h"
#include "engine/track/undistort_map.h"
#include "passes/camera_upload.h"
#include "passes/readback.h"

#include <cstring>

namespace phantom::apps {

using namespace phantom::graph;

namespace {

constexpr VkFormat kLinearFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

template <typename T>
vk::Buffer hostBuffer(const vk::Context& context, const std::vector<T>& data, VkBufferUsageFlags usage,
                      const std::string& name) {
    vk::Buffer buffer(context, {std::max<VkDeviceSize>(data.size() * sizeof(T), 16), usage, vk::HostAccess::Upload, {}},
                      name);
    std::memcpy(buffer.mapped(), data.data(), data.size() * sizeof(T));
    return buffer;
}

std::unique_ptr<passes::CameraUndistortPass> undistortFor(const vk::Context& context, const SceneAssets& assets) {
    if (!assets.undistort) return nullptr;
    const track::UndistortMap map = track::computeUndistortMap(assets.calibration);
    return std::make_unique<passes::CameraUndistortPass>(context, static_cast<uint32_t>(map.width),
                                                         static_cast<uint32_t>(map.height), map.sourcePositions);
}

}  // namespace

SceneFrame::SceneFrame(vk::Context& context, const SceneAssets& assets, uint32_t framesInFlight)
    : context_(context),
      width_(static_cast<uint32_t>(assets.calibration.width)),
      height_(static_cast<uint32_t>(assets.calibration.height)),
      bands_(assets.bands),
      projection_(glm::mat4(track::projectionFromIntrinsics(assets.calibration.cameraMatrix, assets.calibration.width,
                                                            assets.calibration.height, assets.nearPlane))),
      ring_(context, width_, height_, framesInFlight),
      linearize_(context),
      undistort_(undistortFor(context, assets)),
      background_(context, kLinearFormat, 0, "camera_background"),
      encode_(context, kOutputFormat, 0, "output_encode"),
      phantomDepth_(context, kDepthFormat),
      receiverShadow_(context, kLinearFormat, kDepthFormat),
      shLighting_(context, kLinearFormat, kDepthFormat),
      outputs_(context, width_, height_, 1, framesInFlight) {
    for (const ScenePhantom& phantom : assets.phantoms) {
        phantoms_.push_back(upload(phantom.mesh, phantom.worldFromModel, "phantom." + phantom.name));
    }
    for (const SceneObject& object : assets.objects) {
        GpuObject gpu;
        gpu.mesh = upload(object.mesh, object.worldFromModel, "object." + object.name);
        gpu.transfer = hostBuffer(context, object.bake.payload, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                  "object." + object.name + ".transfer");
        gpu.lighting = hostBuffer(context, lightingForGpu(object.lighting), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                  "object." + object.name + ".lighting");
        gpu.stride = object.bake.header.floatsPerVertex;
        gpu.bakedBands = object.bake.header.order;
        gpu.albedo = glm::vec3(object.albedo);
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
}

SceneFrame::GpuMesh SceneFrame::upload(const scene::Mesh& mesh, const glm::dmat4& worldFromModel,
                                       const std::string& name) const {
    std::vector<glm::vec4> positions;
    positions.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) positions.emplace_back(p, 1.0f);
    GpuMesh gpu;
    gpu.positions = hostBuffer(context_, positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, name + ".positions");
    gpu.indices = hostBuffer(context_, mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, name + ".indices");
    gpu.vertexCount = static_cast<uint32_t>(mesh.positions.size());
    gpu.indexCount = static_cast<uint32_t>(mesh.indices.size());
    gpu.worldFromModel = glm::mat4(worldFromModel);
    return gpu;
}

passes::LiveTransform SceneFrame::transformOf(const glm::mat4& worldFromModel) const {
    return [this, worldFromModel]() -> std::optional<glm::mat4> {
        if (!viewFromWorld_) return std::nullopt;
        return projection_ * *viewFromWorld_ * worldFromModel;
    };
}

ResourceRef SceneFrame::importStatic(GraphBuilder& graph, const std::string& name, const vk::Buffer& buffer,
                                     VkBufferUsageFlags usage) {
    ImportDesc desc;
    desc.bufferUsage = usage;
    const ResourceRef ref = graph.importBuffer(name, buffer.size(), desc);
    staticImports_.push_back({ref.id, buffer.handle()});
    return ref;
}

GraphDecl SceneFrame::buildGraph() {
    GraphBuilder graph;
    staticImports_.clear();
    const ResourceRef outputRef = outputs_.importOutput(graph);
    const ResourceRef readbackRef = outputs_.importReadback(graph);

    const ResourceRef encoded = passes::addCameraUpload(graph, ring_.import(graph), width_, height_);
    const ResourceRef linear = undistort_ ? undistort_->add(graph, encoded) : linearize_.add(graph, encoded, width_, height_);
    ResourceRef frame =
        background_.add(graph, linear, graph.createImage("frame_linear", {kLinearFormat, width_, height_, 1, false}));

    if (!receivers_.empty() || !objects_.empty()) {
        std::vector<passes::PhantomMesh> phantoms;
        for (size_t i = 0; i < phantoms_.size(); ++i) {
            const GpuMesh& mesh = phantoms_[i];
            const std::string name = "phantom" + std::to_string(i);
            phantoms.push_back({importStatic(graph, name + ".positions", mesh.positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT),
                                importStatic(graph, name + ".indices", mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT),
                                mesh.vertexCount, mesh.indexCount, transformOf(mesh.worldFromModel)});
        }
        passes::ColorDepth target{
            frame, phantomDepth_.add(graph, graph.createImage("scene_depth", {kDepthFormat, width_, height_, 1, false}),
                                     phantoms)};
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
            const ResourceRef lighting = importStatic(graph, "receiver" + std::to_string(i) + ".lighting", r.lighting,
                                                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
            target = receiverShadow_.addLive(graph, target, receiver, lighting, mesh.transform, static_cast<uint32_t>(bands_),
                                             "receiver_shadow." + std::to_string(i));
        }
        for (size_t i = 0; i < objects_.size(); ++i) {
            const GpuObject& o = objects_[i];
            const std::string name = "object" + std::to_string(i);
            passes::ShObject object;
            object.positions = importStatic(graph, name + ".positions", o.mesh.positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
            object.indices = importStatic(graph, name + ".indices", o.mesh.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
            object.transfer = importStatic(graph, name + ".transfer", o.transfer, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
            object.vertexCount = o.mesh.vertexCount;
            object.indexCount = o.mesh.indexCount;
            object.transferStride = o.stride;
            object.bakedBands = o.bakedBands;
            const ResourceRef lighting = importStatic(graph, name + ".lighting", o.lighting, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
            const passes::ShDraw draw{glm::mat4(1.0f), o.albedo, static_cast<uint32_t>(bands_)};
            target = shLighting_.addLive(graph, target, object, lighting, draw, transformOf(o.mesh.worldFromModel),
                                         "sh_vertex_lighting." + std::to_string(i));
        }
        frame = target.color;
    }

    const ResourceRef out = encode_.add(graph, frame, outputRef);
    graph.markOutput(passes::addReadback(graph, "readback", out, readbackRef));
    return graph.take();
}

void SceneFrame::prepare(Executor& executor, uint32_t slot, const cv::Mat& bgr, const std::optional<glm::dmat4>& viewFromWorld) {
    ring_.write(slot, bgr.data, bgr.step, passes::PixelLayout::BGR8);
    ring_.bind(executor, slot);
    viewFromWorld_ = viewFromWorld ? std::optional<glm::mat4>(glm::mat4(*viewFromWorld)) : std::nullopt;
    for (const StaticImport& import : staticImports_) executor.bindBuffer(import.id, import.buffer);
    outputs_.bind(executor, slot);
}

const uint8_t* SceneFrame::readback(uint32_t slot) const {
    return outputs_.readback(slot);
}

}  // namespace phantom::apps
