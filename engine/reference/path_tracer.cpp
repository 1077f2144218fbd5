#include "engine/reference/path_tracer.h"

#include "engine/bake/hemisphere_samples.h"
#include "engine/bake/ray_scene.h"
#include "engine/reference/light_reference.h"
#include "engine/reference/probe_sampler.h"

#include <glm/glm.hpp>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace phantom::reference {

namespace {

constexpr double kPi = std::numbers::pi;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void validate(const TraceScene& scene, const TraceCamera& camera, const TraceSettings& settings) {
    if (scene.surfaces.empty()) throw std::invalid_argument("path tracer: no surfaces");
    for (size_t i = 0; i < scene.surfaces.size(); ++i) {
        const TraceSurface& s = scene.surfaces[i];
        const std::string name = "path tracer: surface " + std::to_string(i);
        if (!s.mesh) throw std::invalid_argument(name + " has no mesh");
        if (!finite(s.albedo) || !finite(s.emission)) throw std::invalid_argument(name + " has a non-finite albedo or emission");
        for (const PlanarTexture& t : s.textures) {
            if (!t.texture || t.texture->width == 0 || t.texture->height == 0 ||
                t.texture->texels.size() != size_t{t.texture->width} * t.texture->height) {
                throw std::invalid_argument(name + " has a texture without texels");
            }
        }
    }
    const track::Calibration& c = camera.calibration;
    if (c.width <= 0 || c.height <= 0) throw std::invalid_argument("path tracer: the camera's image has no size");
    if (!(c.fx() > 0) || !(c.fy() > 0)) throw std::invalid_argument("path tracer: focal lengths must be positive");
    if (settings.samples == 0) throw std::invalid_argument("path tracer: zero samples per pixel");
    const sh::Probe* probe = scene.environment.probe;
    if (probe && (probe->layout != sh::ProbeLayout::LatLong || probe->width < 2 || probe->height < 2)) {
        throw std::invalid_argument("path tracer: probe '" + probe->source + "' is not a lat-long map");
    }
}

glm::dvec3 texel(const TraceTexture& t, int x, int y) {
    x = std::clamp(x, 0, int(t.width) - 1);
    y = std::clamp(y, 0, int(t.height) - 1);
    return glm::dvec3(t.texels[size_t(y) * t.width + size_t(x)]);
}

// Texture coordinates put v = 0 on the first row, as images are stored.
std::optional<glm::dvec3> sampleTexture(const PlanarTexture& planar, const glm::dvec3& point) {
    const glm::dvec3 uvw = glm::dvec3(planar.textureFromWorld * glm::dvec4(point, 1.0));
    double u = uvw.x, v = uvw.y;
    if (planar.thickness > 0 && !(std::abs(uvw.z) <= planar.thickness)) return std::nullopt;
    if (planar.repeat) {
        u -= std::floor(u);
        v -= std::floor(v);
    } else if (u < 0 || u > 1 || v < 0 || v > 1) {
        return std::nullopt;
    }
    const TraceTexture& t = *planar.texture;
    const double x = u * t.width - 0.5, y = v * t.height - 0.5;
    if (t.nearest) return texel(t, int(std::lround(x)), int(std::lround(y)));
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    const auto wrap = [&](int i, uint32_t n) { return planar.repeat ? int((i % int(n) + int(n)) % int(n)) : i; };
    const int xa = wrap(x0, t.width), xb = wrap(x0 + 1, t.width), ya = wrap(y0, t.height), yb = wrap(y0 + 1, t.height);
    return (1 - fy) * ((1 - fx) * texel(t, xa, ya) + fx * texel(t, xb, ya)) + fy * ((1 - fx) * texel(t, xa, yb) + fx * texel(t, xb, yb));
}

glm::dvec3 albedoAt(const TraceSurface& surface, const glm::dvec3& point) {
    glm::dvec3 albedo = surface.albedo;
    for (const PlanarTexture& t : surface.textures) {
        if (const auto a = sampleTexture(t, point)) albedo = *a;
    }
    return albedo;
}

// A cosine-distributed direction about the unit normal n (Malley's method: a uniform point on the
// disc, lifted to the hemisphere); its pdf cos / pi cancels the diffuse BRDF's cos / pi exactly.
glm::dvec3 cosineDirection(const glm::dvec3& n, bake::Generator& rng) {
    const double r = std::sqrt(rng.uniform()), phi = 2.0 * kPi * rng.uniform();
    const double x = r * std::cos(phi), y = r * std::sin(phi), z = std::sqrt(std::max(0.0, 1.0 - r * r));
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(helper, n)), b = glm::cross(n, t);
    return glm::normalize(x * t + y * b + z * n);
}

class Tracer {
public:
    Tracer(const TraceScene& scene, const TraceSettings& settings) : scene_(scene), settings_(settings), rays_(meshes(scene)) {
        offset_ = 1e-4 * rays_.sceneScale();
        if (scene.environment.probe && settings.importanceSampleProbe) {
            sampler_.emplace(*scene.environment.probe);
            if (sampler_->empty()) sampler_.reset();
        }
    }

    uint32_t firstSurface(const glm::dvec3& origin, const glm::dvec3& direction) const {
        const auto hit = rays_.intersect(glm::vec3(origin), glm::vec3(direction), 0.0f);
        return hit ? hit->mesh : ~0u;
    }

    // One path's radiance along a primary ray. The path has at most maxBounces + 1 surface
    // vertices; the last one's continuation only looks for the environment.
    glm::dvec3 radiance(glm::dvec3 origin, glm::dvec3 direction, bake::Generator& rng) const {
        glm::dvec3 sum(0.0), throughput(1.0);
        double continuationPdf = 0;  // of the cosine-sampled direction; 0 for the camera ray
        for (uint32_t vertex = 0;; ++vertex) {
            const auto hit = rays_.intersect(glm::vec3(origin), glm::vec3(direction), 0.0f);
            if (!hit) {
                sum += throughput * environmentRadiance(scene_.environment, direction) * continuationWeight(continuationPdf, direction);
                break;
            }
            if (vertex > settings_.maxBounces) break;
            const TraceSurface& surface = scene_.surfaces[hit->mesh];
            const uint32_t* corner = &surface.mesh->indices[3 * size_t{hit->triangle}];
            const glm::dvec3 p0 = surface.mesh->positions[corner[0]], p1 = surface.mesh->positions[corner[1]],
                             p2 = surface.mesh->positions[corner[2]];
            const glm::dvec3 point = (1.0 - hit->u - hit->v) * p0 + double(hit->u) * p1 + double(hit->v) * p2;
            // The geometric normal on the side the ray came from: the mesh as it is, facets and all,
            // lit on both sides like a sheet of paper.
            glm::dvec3 normal = glm::cross(p1 - p0, p2 - p0);
            const double area = glm::length(normal);
            if (!(area > 0)) break;
            normal /= area;
            if (glm::dot(normal, direction) > 0) normal = -normal;
            const glm::dvec3 albedo = albedoAt(surface, point);
            const glm::dvec3 start = point + offset_ * normal;
            sum += throughput * (surface.emission + albedo / kPi * directLight(start, point, normal) +
                                 albedo * sampledEnvironment(start, normal, rng));
            throughput *= albedo;
            if (throughput.x <= 0 && throughput.y <= 0 && throughput.z <= 0) break;
            origin = start;
            direction = cosineDirection(normal, rng);
            continuationPdf = std::max(0.0, glm::dot(normal, direction)) / kPi;
        }
        return sum;
    }

private:
    static std::vector<const scene::Mesh*> meshes(const TraceScene& scene) {
        std::vector<const scene::Mesh*> out;
        for (const TraceSurface& s : scene.surfaces) out.push_back(s.mesh);
        return out;
    }

    glm::dvec3 directLight(const glm::dvec3& start, const glm::dvec3& point, const glm::dvec3& normal) const {
        glm::dvec3 irradiance(0.0);
        for (const lighting::GpuLight& light : scene_.lights) {
            const glm::dvec3 e = referenceIrradiance(light, point, normal);
            if (e.x <= 0 && e.y <= 0 && e.z <= 0) continue;
            const bool directional = static_cast<lighting::LightType>(static_cast<uint32_t>(light.cone.z)) == lighting::LightType::Directional;
            const glm::dvec3 toLight = directional ? -glm::dvec3(light.direction) : glm::dvec3(light.position) - start;
            const double distance = directional ? std::numeric_limits<double>::infinity() : glm::length(toLight);
            if (!rays_.occluded(glm::vec3(start), glm::vec3(glm::normalize(toLight)), 0.0f, static_cast<float>(distance))) irradiance += e;
        }
        return irradiance;
    }

    // Multiple importance sampling of the probe (Veach's balance heuristic): each of the two ways a
    // direction can be drawn (the cosine continuation, the probe's own sampler) is weighted by its
    // share of the summed densities, so that together they count every direction once.
    double continuationWeight(double cosinePdf, const glm::dvec3& direction) const {
        if (cosinePdf <= 0 || !sampler_) return 1.0;
        const double probePdf = sampler_->pdf(glm::normalize(scene_.environment.probeFromWorld * direction));
        return cosinePdf / (cosinePdf + probePdf);
    }

    // The probe's radiance reflected at a point by one direction drawn from the probe's sampler,
    // over pi (the caller multiplies by the albedo).
    glm::dvec3 sampledEnvironment(const glm::dvec3& start, const glm::dvec3& normal, bake::Generator& rng) const {
        if (!sampler_) return glm::dvec3(0.0);
        const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
        const ProbeSample s = sampler_->sample(u1, u2, u3);
        const glm::dvec3 direction = glm::normalize(glm::transpose(scene_.environment.probeFromWorld) * s.direction);
        const double cosine = glm::dot(normal, direction);
        if (cosine <= 0 || !(s.pdf > 0)) return glm::dvec3(0.0);
        if (rays_.occluded(glm::vec3(start), glm::vec3(direction), 0.0f, std::numeric_limits<float>::infinity())) return glm::dvec3(0.0);
        const double cosinePdf = cosine / kPi;
        return scene_.environment.intensity * s.radiance * cosinePdf / (s.pdf + cosinePdf);
    }

    const TraceScene& scene_;
    const TraceSettings& settings_;
    bake::RayScene rays_;
    double offset_ = 0;
    std::optional<ProbeSampler> sampler_;
};

// The camera rays of one pixel's sample points (pixel coordinates), world space.
void cameraRays(const TraceCamera& camera, const std::vector<cv::Point2d>& pixels, std::vector<glm::dvec3>& directions) {
    std::vector<cv::Point2d> normalised;
    const track::Calibration& c = camera.calibration;
    const bool distorted = std::any_of(c.distortion.begin(), c.distortion.end(), [](double k) { return k != 0.0; });
    if (distorted) {
        cv::undistortPoints(pixels, normalised, cv::Mat(c.cameraMatrix), c.distortion, cv::noArray(), cv::noArray(),
                            cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
    } else {
        normalised.resize(pixels.size());
        for (size_t i = 0; i < pixels.size(); ++i) {
            normalised[i] = {(pixels[i].x - c.cx()) / c.fx(), (pixels[i].y - c.cy()) / c.fy()};
        }
    }
    const glm::dmat3 worldFromCamera = glm::inverse(glm::dmat3(camera.cameraFromWorld));
    directions.resize(pixels.size());
    for (size_t i = 0; i < pixels.size(); ++i) {
        directions[i] = glm::normalize(worldFromCamera * glm::dvec3(normalised[i].x, normalised[i].y, 1.0));
    }
}

}  // namespace

glm::dvec3 environmentRadiance(const TraceEnvironment& environment, const glm::dvec3& direction) {
    const sh::Probe* probe = environment.probe;
    if (!probe) return environment.constant;
    const size_t pixel = nearestLatLongPixel(*probe, glm::normalize(environment.probeFromWorld * direction));
    return environment.intensity * glm::dvec3(probe->rgb[3 * pixel], probe->rgb[3 * pixel + 1], probe->rgb[3 * pixel + 2]);
}

glm::dmat4 cameraLookingAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
    const glm::dvec3 view = target - eye;
    if (!(glm::length(view) > 0)) throw std::invalid_argument("camera: the eye and the target coincide");
    const glm::dvec3 forward = glm::normalize(view);
    const glm::dvec3 side = glm::cross(forward, up);
    if (!(glm::length(side) > 1e-9 * glm::length(up))) throw std::invalid_argument("camera: the up vector is along the view");
    const glm::dvec3 right = glm::normalize(side), down = glm::cross(forward, right);
    glm::dmat4 cameraFromWorld(1.0);
    for (int c = 0; c < 3; ++c) {
        cameraFromWorld[c][0] = right[c];
        cameraFromWorld[c][1] = down[c];
        cameraFromWorld[c][2] = forward[c];
    }
    cameraFromWorld[3] = glm::dvec4(-glm::dot(right, eye), -glm::dot(down, eye), -glm::dot(forward, eye), 1.0);
    return cameraFromWorld;
}

TraceImage tracePaths(const TraceScene& scene, const TraceCamera& camera, const TraceSettings& settings) {
    validate(scene, camera, settings);
    const Tracer tracer(scene, settings);
    const auto width = static_cast<uint32_t>(camera.calibration.width), height = static_cast<uint32_t>(camera.calibration.height);
    TraceImage image;
    image.width = width;
    image.height = height;
    image.radiance.assign(size_t{width} * height, glm::vec3(0.0f));
    image.centreSurface.assign(size_t{width} * height, ~0u);
    const glm::dvec3 eye = glm::dvec3(glm::inverse(camera.cameraFromWorld)[3]);

    std::atomic<uint32_t> nextRow{0};
    const auto work = [&] {
        std::vector<cv::Point2d> points(settings.samples + 1);
        std::vector<glm::dvec3> directions;
        for (uint32_t y; (y = nextRow++) < height;) {
            for (uint32_t x = 0; x < width; ++x) {
                const size_t i = size_t{y} * width + x;
                bake::Generator rng{bake::vertexSeed(settings.seed, i, 0)};
                points[0] = {double(x), double(y)};
                for (uint32_t s = 1; s <= settings.samples; ++s) points[s] = {x + rng.uniform() - 0.5, y + rng.uniform() - 0.5};
                cameraRays(camera, points, directions);
                image.centreSurface[i] = tracer.firstSurface(eye, directions[0]);
                glm::dvec3 sum(0.0);
                for (uint32_t s = 1; s <= settings.samples; ++s) sum += tracer.radiance(eye, directions[s], rng);
                image.radiance[i] = glm::vec3(sum / double(settings.samples));
            }
        }
    };
    const unsigned threads = std::max(1u, settings.threads ? settings.threads : std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return image;
}

}  // namespace phantom::reference
