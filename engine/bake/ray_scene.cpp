#include "engine/bake/ray_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace phantom::bake {

RayScene::RayScene(const std::vector<const scene::Mesh*>& meshes) {
    device_ = rtcNewDevice("threads=1");  // callers parallelise over vertices themselves
    if (!device_) throw std::runtime_error("Embree could not create a device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (uint32_t id = 0; id < meshes.size(); ++id) {
        const scene::Mesh& mesh = *meshes[id];
        RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                      3 * sizeof(float), mesh.positions.size()));
        for (size_t v = 0; v < mesh.positions.size(); ++v) {
            vertices[3 * v] = mesh.positions[v].x;
            vertices[3 * v + 1] = mesh.positions[v].y;
            vertices[3 * v + 2] = mesh.positions[v].z;
            lo = glm::min(lo, mesh.positions[v]);
            hi = glm::max(hi, mesh.positions[v]);
        }
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                        3 * sizeof(unsigned), mesh.triangleCount()));
        std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(scene_, geometry, id);
        rtcReleaseGeometry(geometry);
    }
    rtcCommitScene(scene_);
    for (auto [width, property] : {std::pair{4u, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED},
                                   std::pair{8u, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED},
                                   std::pair{16u, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED}}) {
        if (rtcGetDeviceProperty(device_, property) != 0) packetWidths_.push_back(width);
    }
    const glm::vec3 d = hi - lo;
    scale_ = std::max(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::numeric_limits<float>::min());
}

RayScene::~RayScene() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
}

bool RayScene::occluded(const glm::vec3& origin, const glm::vec3& direction, float near, float far) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = origin.x;
    ray.org_y = origin.y;
    ray.org_z = origin.z;
    ray.dir_x = direction.x;
    ray.dir_y = direction.y;
    ray.dir_z = direction.z;
    ray.tnear = near;
    ray.tfar = far;
    ray.mask = 0xffffffffu;
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

namespace {

// Lane k of a packet of rays (RTCRay4/8/16, or the .ray of RTCRayHit4/8/16): one origin, its direction.
template <typename Rays>
void setLane(Rays& rays, size_t k, const glm::vec3& origin, const glm::vec3& direction, float near, float far) {
    rays.org_x[k] = origin.x;
    rays.org_y[k] = origin.y;
    rays.org_z[k] = origin.z;
    rays.dir_x[k] = direction.x;
    rays.dir_y[k] = direction.y;
    rays.dir_z[k] = direction.z;
    rays.tnear[k] = near;
    rays.tfar[k] = far;
    rays.time[k] = 0.0f;
    rays.mask[k] = 0xffffffffu;
    rays.id[k] = 0;
    rays.flags[k] = 0;
}

// One packet type and its trace call per width; Embree wants packets aligned to their width.
template <typename Packet, void (*trace)(const int*, RTCScene, RTCIntersectContext*, Packet*), int width>
void occludedPackets(RTCScene scene, const glm::vec3& origin, std::span<const glm::vec3> directions, float near,
                     float far, std::span<uint8_t> blocked) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) Packet packet;
    alignas(64) int valid[width];
    for (size_t begin = 0; begin < directions.size(); begin += width) {
        const size_t count = std::min<size_t>(width, directions.size() - begin);
        for (size_t k = 0; k < width; ++k) {
            // Lanes past the end repeat the last ray, masked off, so no lane holds garbage.
            const glm::vec3& d = directions[begin + std::min(k, count - 1)];
            valid[k] = k < count ? -1 : 0;
            setLane(packet, k, origin, d, near, far);
        }
        trace(valid, scene, &context, &packet);
        for (size_t k = 0; k < count; ++k) blocked[begin + k] = packet.tfar[k] < 0.0f ? 1 : 0;
    }
}

template <typename Packet, void (*trace)(const int*, RTCScene, RTCIntersectContext*, Packet*), int width>
void intersectPackets(RTCScene scene, const glm::vec3& origin, std::span<const glm::vec3> directions, float near,
                      std::span<std::optional<Hit>> hits) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) Packet packet;
    alignas(64) int valid[width];
    for (size_t begin = 0; begin < directions.size(); begin += width) {
        const size_t count = std::min<size_t>(width, directions.size() - begin);
        for (size_t k = 0; k < width; ++k) {
            const glm::vec3& d = directions[begin + std::min(k, count - 1)];
            valid[k] = k < count ? -1 : 0;
            setLane(packet.ray, k, origin, d, near, std::numeric_limits<float>::infinity());
            packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        }
        trace(valid, scene, &context, &packet);
        for (size_t k = 0; k < count; ++k) {
            if (packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
                hits[begin + k].reset();
            } else {
                hits[begin + k] = Hit{packet.hit.geomID[k], packet.hit.primID[k], packet.hit.u[k], packet.hit.v[k], packet.ray.tfar[k]};
            }
        }
    }
}

}  // namespace

void RayScene::intersectFrom(const glm::vec3& origin, std::span<const glm::vec3> directions, float near,
                             std::span<std::optional<Hit>> hits) const {
    if (hits.size() < directions.size()) throw std::invalid_argument("intersectFrom: fewer results than rays");
    switch (packetWidths_.back()) {
        case 4: return intersectPackets<RTCRayHit4, rtcIntersect4, 4>(scene_, origin, directions, near, hits);
        case 8: return intersectPackets<RTCRayHit8, rtcIntersect8, 8>(scene_, origin, directions, near, hits);
        case 16: return intersectPackets<RTCRayHit16, rtcIntersect16, 16>(scene_, origin, directions, near, hits);
        default:
            for (size_t i = 0; i < directions.size(); ++i) hits[i] = intersect(origin, directions[i], near);
    }
}

void RayScene::occludedFrom(const glm::vec3& origin, std::span<const glm::vec3> directions, float near, float far,
                            std::span<uint8_t> blocked, unsigned width) const {
    if (blocked.size() < directions.size()) throw std::invalid_argument("occludedFrom: fewer results than rays");
    if (width == 0) width = packetWidths_.back();
    if (std::find(packetWidths_.begin(), packetWidths_.end(), width) == packetWidths_.end()) {
        throw std::invalid_argument("Embree does not trace packets of " + std::to_string(width) + " rays on this CPU");
    }
    switch (width) {
        case 4: return occludedPackets<RTCRay4, rtcOccluded4, 4>(scene_, origin, directions, near, far, blocked);
        case 8: return occludedPackets<RTCRay8, rtcOccluded8, 8>(scene_, origin, directions, near, far, blocked);
        case 16: return occludedPackets<RTCRay16, rtcOccluded16, 16>(scene_, origin, directions, near, far, blocked);
        default:
            for (size_t i = 0; i < directions.size(); ++i) blocked[i] = occluded(origin, directions[i], near, far) ? 1 : 0;
    }
}

void RayScene::occludedStream(const glm::vec3& origin, std::span<const glm::vec3> directions, float near, float far,
                              std::span<uint8_t> blocked) const {
    if (blocked.size() < directions.size()) throw std::invalid_argument("occludedStream: fewer results than rays");
    thread_local std::vector<RTCRay> rays;
    rays.resize(directions.size());
    for (size_t i = 0; i < directions.size(); ++i) {
        RTCRay& ray = rays[i];
        ray.org_x = origin.x;
        ray.org_y = origin.y;
        ray.org_z = origin.z;
        ray.tnear = near;
        ray.dir_x = directions[i].x;
        ray.dir_y = directions[i].y;
        ray.dir_z = directions[i].z;
        ray.time = 0.0f;
        ray.tfar = far;
        ray.mask = 0xffffffffu;
        ray.id = 0;
        ray.flags = 0;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    rtcOccluded1M(scene_, &context, rays.data(), static_cast<unsigned>(rays.size()), sizeof(RTCRay));
    for (size_t i = 0; i < directions.size(); ++i) blocked[i] = rays[i].tfar < 0.0f ? 1 : 0;
}

std::optional<Hit> RayScene::intersect(const glm::vec3& origin, const glm::vec3& direction, float near) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query{};
    query.ray.org_x = origin.x;
    query.ray.org_y = origin.y;
    query.ray.org_z = origin.z;
    query.ray.dir_x = direction.x;
    query.ray.dir_y = direction.y;
    query.ray.dir_z = direction.z;
    query.ray.tnear = near;
    query.ray.tfar = std::numeric_limits<float>::infinity();
    query.ray.mask = 0xffffffffu;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    return Hit{query.hit.geomID, query.hit.primID, query.hit.u, query.hit.v, query.ray.tfar};
}

}  // namespace phantom::bake
