#include "engine/reference/mirror_ball_reference.h"

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace phantom::reference {

namespace {

constexpr double kPi = 3.14159265358979323846;

// One Embree sphere (RTC_GEOMETRY_TYPE_SPHERE_POINT) in a scene of its own.
class SphereScene {
public:
    SphereScene(const glm::dvec3& centre, double radius) {
        device_ = rtcNewDevice("threads=1");
        if (!device_) throw std::runtime_error("Embree could not create a device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
        scene_ = rtcNewScene(device_);
        RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* point = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                                  4 * sizeof(float), 1));
        point[0] = static_cast<float>(centre.x);
        point[1] = static_cast<float>(centre.y);
        point[2] = static_cast<float>(centre.z);
        point[3] = static_cast<float>(radius);
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene_, geometry);
        rtcReleaseGeometry(geometry);
        rtcCommitScene(scene_);
    }
    ~SphereScene() {
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
    }
    SphereScene(const SphereScene&) = delete;
    SphereScene& operator=(const SphereScene&) = delete;

    // The distance to the first hit and the unit surface normal there, if any.
    bool intersect(const glm::dvec3& origin, const glm::dvec3& direction, double& distance, glm::dvec3& normal) const {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit query{};
        query.ray.org_x = static_cast<float>(origin.x);
        query.ray.org_y = static_cast<float>(origin.y);
        query.ray.org_z = static_cast<float>(origin.z);
        query.ray.dir_x = static_cast<float>(direction.x);
        query.ray.dir_y = static_cast<float>(direction.y);
        query.ray.dir_z = static_cast<float>(direction.z);
        query.ray.tnear = 0.0f;
        query.ray.tfar = std::numeric_limits<float>::infinity();
        query.ray.mask = ~0u;
        query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &context, &query);
        if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
        distance = query.ray.tfar;
        normal = glm::normalize(glm::dvec3(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z));
        return true;
    }

private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
};

}  // namespace

glm::dvec3 sampleLatLong(const sh::Probe& probe, const glm::dvec3& direction) {
    if (probe.layout != sh::ProbeLayout::LatLong) throw std::invalid_argument("mirror ball reference: the probe is not lat-long");
    const glm::dvec3 d = glm::normalize(direction);
    const double longitude = std::atan2(d.x, d.z);
    const double latitude = std::asin(std::clamp(d.y, -1.0, 1.0));
    const bool centred = probe.latLongPixels == sh::LatLongPixels::Centred;
    const double w = probe.width, h = probe.height;
    // The inverse of sh::latLongDirection; columns wrap with the period of the map's meridians.
    const double x = centred ? (kPi - longitude) * w / (2 * kPi) - 0.5 : (kPi - longitude) * (w - 1) / (2 * kPi);
    const double y = centred ? (kPi / 2 - latitude) * h / kPi - 0.5 : (kPi / 2 - latitude) * (h - 1) / kPi;
    const int period = centred ? static_cast<int>(probe.width) : static_cast<int>(probe.width) - 1;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    glm::dvec3 sum(0.0);
    for (int j = 0; j < 2; ++j) {
        const int row = std::clamp(static_cast<int>(y0) + j, 0, static_cast<int>(probe.height) - 1);
        for (int i = 0; i < 2; ++i) {
            const int column = ((static_cast<int>(x0) + i) % period + period) % period;
            const double weight = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
            sum += weight * glm::dvec3(probe.pixel(static_cast<uint32_t>(column), static_cast<uint32_t>(row)));
        }
    }
    return sum;
}

std::vector<float> renderMirrorBall(const PinholeView& view, const ReferenceMirrorBall& ball, const sh::Probe& probe,
                                    int samplesPerAxis) {
    if (view.width == 0 || view.height == 0) throw std::invalid_argument("mirror ball reference: the image is empty");
    if (!(view.fx > 0) || !(view.fy > 0)) throw std::invalid_argument("mirror ball reference: focal lengths must be positive");
    if (!(ball.radius > 0)) throw std::invalid_argument("mirror ball reference: the radius must be positive");
    if (samplesPerAxis < 1) throw std::invalid_argument("mirror ball reference: at least one sample per pixel");
    if (probe.layout != sh::ProbeLayout::LatLong) throw std::invalid_argument("mirror ball reference: the probe is not lat-long");
    const SphereScene scene(ball.centre, ball.radius);
    const glm::dmat4 worldFromCamera = glm::inverse(view.cameraFromWorld);
    const glm::dvec3 eye(worldFromCamera[3]);
    const glm::dmat3 rotation(worldFromCamera);
    const glm::dmat3 probeFromWorld = glm::transpose(ball.worldFromProbe);
    std::vector<float> image(size_t{view.width} * view.height * 3, 0.0f);
    const double n = samplesPerAxis;
    for (uint32_t y = 0; y < view.height; ++y) {
        for (uint32_t x = 0; x < view.width; ++x) {
            glm::dvec3 sum(0.0);
            for (int sy = 0; sy < samplesPerAxis; ++sy) {
                for (int sx = 0; sx < samplesPerAxis; ++sx) {
                    // OpenCV pixel centres at integers: the pixel spans [x - 0.5, x + 0.5].
                    const double px = x - 0.5 + (sx + 0.5) / n, py = y - 0.5 + (sy + 0.5) / n;
                    const glm::dvec3 ray = glm::normalize(rotation * glm::dvec3((px - view.cx) / view.fx, (py - view.cy) / view.fy, 1.0));
                    double distance = 0;
                    glm::dvec3 normal(0.0);
                    if (!scene.intersect(eye, ray, distance, normal)) continue;
                    const glm::dvec3 reflected = ray - 2.0 * glm::dot(ray, normal) * normal;
                    sum += sampleLatLong(probe, probeFromWorld * reflected);
                }
            }
            sum /= n * n;
            const size_t i = 3 * (size_t{y} * view.width + x);
            for (int c = 0; c < 3; ++c) image[i + c] = static_cast<float>(sum[c]);
        }
    }
    return image;
}

}  // namespace phantom::reference
