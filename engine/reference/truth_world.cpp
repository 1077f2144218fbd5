#include "engine/reference/truth_world.h"

#include "engine/sh/probe_io.h"
#include "engine/track/demo_camera.h"
#include "engine/track/synthetic_tag.h"

#include <glm/glm.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace phantom::reference {

namespace {

[[noreturn]] void refuse(const scene::SceneDesc& scene, const std::string& field, const std::string& problem) {
    throw std::runtime_error(scene.file.string() + ": " + field + ": " + problem);
}

scene::Mesh& placedMesh(TruthWorld& world, const std::filesystem::path& file, const glm::dmat4& worldFromLocal) {
    scene::Mesh& mesh = world.meshes.emplace_back(scene::loadMesh(file));
    for (glm::vec3& p : mesh.positions) p = glm::vec3(worldFromLocal * glm::dvec4(glm::dvec3(p), 1.0));
    scene::computeNormals(mesh);
    return mesh;
}

const TraceTexture& imageTexture(TruthWorld& world, const scene::SceneDesc& scene, const std::string& field,
                                 const std::filesystem::path& file) {
    const cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) refuse(scene, field, "cannot read the texture '" + file.string() + "' as an image");
    TraceTexture& texture = world.textures.emplace_back();
    texture.width = static_cast<uint32_t>(bgr.cols);
    texture.height = static_cast<uint32_t>(bgr.rows);
    for (int y = 0; y < bgr.rows; ++y) {
        for (int x = 0; x < bgr.cols; ++x) {
            const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
            texture.texels.emplace_back(linearFromSrgb(p[2] / 255.0), linearFromSrgb(p[1] / 255.0), linearFromSrgb(p[0] / 255.0));
        }
    }
    return texture;
}

// The tag's pattern (white margin included) over its frame's xy: u right, v down from the top edge.
PlanarTexture tagTexture(TruthWorld& world, const scene::MarkerDesc& marker) {
    const cv::Mat pattern = track::tag36h11Pattern(marker.id);
    TraceTexture& texture = world.textures.emplace_back();
    texture.width = static_cast<uint32_t>(pattern.cols);
    texture.height = static_cast<uint32_t>(pattern.rows);
    texture.nearest = true;
    for (int y = 0; y < pattern.rows; ++y) {
        for (int x = 0; x < pattern.cols; ++x) {
            texture.texels.emplace_back(pattern.at<uint8_t>(y, x) ? kTagPaperAlbedo : kTagInkAlbedo);
        }
    }
    // The black square is the pattern's all but its outer ring of texels.
    const double extent = marker.size * pattern.cols / (pattern.cols - 2);
    glm::dmat4 textureFromTag(1.0);
    textureFromTag[0][0] = 1.0 / extent;
    textureFromTag[1][1] = -1.0 / extent;
    textureFromTag[3] = glm::dvec4(0.5, 0.5, 0.0, 1.0);
    return {&texture, textureFromTag * glm::inverse(marker.pose.parentFromLocal()), false, 1e-3};
}

track::Calibration calibrationFor(const scene::SceneDesc& scene, std::optional<cv::Size> size) {
    if (scene.camera.source == scene::CameraDesc::Source::Demo) return track::demoCalibration(size.value_or(cv::Size(640, 480)));
    track::Calibration c = scene.camera.calibration;
    // OpenCV's calibration files always carry the coefficients, zero for a perfect lens.
    if (c.distortion.empty()) c.distortion.assign(5, 0.0);
    if (size && (size->width != c.width || size->height != c.height)) {
        // Pixel centres at integers: the image's edges, at -0.5 and size - 0.5, scale together.
        const double sx = double(size->width) / c.width, sy = double(size->height) / c.height;
        c.cameraMatrix(0, 0) *= sx;
        c.cameraMatrix(1, 1) *= sy;
        c.cameraMatrix(0, 2) = (c.cx() + 0.5) * sx - 0.5;
        c.cameraMatrix(1, 2) = (c.cy() + 0.5) * sy - 0.5;
        c.width = size->width;
        c.height = size->height;
    }
    return c;
}

// The light as the renderer places it (phantom-hmd's scene assets): spot and directional lights
// shine along their placement's +z.
lighting::GpuLight placedLight(const scene::SceneDesc& scene, const scene::LightDesc& light) {
    lighting::GpuLight g{};
    const glm::dmat4 worldFromLight = scene.worldFromLocal(light.pose);
    g.position = glm::vec4(glm::vec3(worldFromLight * glm::dvec4(0, 0, 0, 1)), 0.0f);
    g.direction = glm::vec4(glm::vec3(glm::normalize(glm::dvec3(worldFromLight * glm::dvec4(0, 0, 1, 0)))), 0.0f);
    g.color = glm::vec4(glm::vec3(light.color * light.intensity), static_cast<float>(light.range));
    lighting::LightType type = lighting::LightType::Point;
    if (light.type == scene::LightDesc::Type::Spot) type = lighting::LightType::Spot;
    if (light.type == scene::LightDesc::Type::Directional) type = lighting::LightType::Directional;
    g.cone = {static_cast<float>(std::cos(glm::radians(light.innerDegrees))), static_cast<float>(std::cos(glm::radians(light.outerDegrees))),
              static_cast<float>(type), 0.0f};
    return g;
}

void loadEnvironment(TruthWorld& world, const scene::SceneDesc& scene) {
    if (!scene.probes.empty()) refuse(scene, "probes", "the truth is lit by one probe: give `probe`, not `probes`");
    if (!scene.probe) return;
    const scene::ProbeDesc& desc = *scene.probe;
    sh::ProbeLoadOptions options;
    options.clampNonFinite = desc.clampNonFinite;
    try {
        if (!desc.layout.empty()) options.layout = sh::parseProbeLayout(desc.layout);
        if (!desc.convention.empty()) options.latLongPixels = sh::parseLatLongPixels(desc.convention);
        world.probe = std::make_unique<sh::Probe>(sh::loadProbe(desc.file, options));
    } catch (const sh::ProbeError& e) {
        refuse(scene, "probe", e.what());
    }
    if (world.probe->layout != sh::ProbeLayout::LatLong) {
        refuse(scene, "probe", "the truth samples lat-long probes only; '" + desc.file.string() + "' is " +
                                   sh::probeLayoutName(world.probe->layout));
    }
    TraceEnvironment& environment = world.captured.environment;
    environment.probe = world.probe.get();
    environment.probeFromWorld = glm::inverse(glm::dmat3(scene.worldFromLocal(desc.pose)));
    environment.intensity = desc.intensity;
}

}  // namespace

double srgbFromLinear(double linear) {
    const double c = std::clamp(linear, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double linearFromSrgb(double encoded) {
    return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

std::unique_ptr<TruthWorld> buildTruthWorld(const scene::SceneDesc& scene, std::optional<cv::Size> size) {
    auto world = std::make_unique<TruthWorld>();
    world->calibration = calibrationFor(scene, size);
    world->path = scene.truth.value_or(scene::TruthDesc{});
    if (!scene.fires.empty()) refuse(scene, "fire", "the truth renders no fire (its particles are not a surface or a light yet)");
    loadEnvironment(*world, scene);

    std::vector<PlanarTexture> tags;
    for (const scene::MarkerDesc& marker : scene.markers) {
        try {
            tags.push_back(tagTexture(*world, marker));
        } catch (const std::invalid_argument& e) {
            refuse(scene, "markers.tags", e.what());
        }
    }
    for (size_t i = 0; i < scene.phantoms.size(); ++i) {
        const scene::PhantomDesc& phantom = scene.phantoms[i];
        const std::string field = "phantoms[" + std::to_string(i) + "]";
        if (phantom.traced) refuse(scene, field + ".traced", "the truth needs the real object's mesh, not a traced polygon");
        TraceSurface surface;
        try {
            surface.mesh = &placedMesh(*world, phantom.mesh, scene.worldFromLocal(phantom.pose));
        } catch (const scene::MeshError& e) {
            refuse(scene, field + ".mesh", e.what());
        }
        surface.albedo = phantom.look.albedo;
        if (!phantom.look.texture.empty()) {
            glm::dmat4 textureFromWorld(1.0);
            textureFromWorld[0][0] = 1.0 / phantom.look.textureSize.x;
            textureFromWorld[1][1] = -1.0 / phantom.look.textureSize.y;
            surface.textures.push_back({&imageTexture(*world, scene, field + ".texture.file", phantom.look.texture), textureFromWorld, true, 0.0});
        }
        surface.textures.insert(surface.textures.end(), tags.begin(), tags.end());
        world->captured.surfaces.push_back(surface);
    }
    if (world->captured.surfaces.empty()) refuse(scene, "phantoms", "the truth's real world is its phantoms: give at least one");

    world->truth = world->captured;
    world->realSurfaces = world->captured.surfaces.size();
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::ObjectDesc& object = scene.objects[i];
        TraceSurface surface;
        try {
            surface.mesh = &placedMesh(*world, object.mesh, scene.worldFromLocal(object.pose));
        } catch (const scene::MeshError& e) {
            refuse(scene, "objects[" + std::to_string(i) + "].mesh", e.what());
        }
        surface.albedo = object.albedo;
        world->truth.surfaces.push_back(surface);
    }
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        if (scene.lights[i].trackedMarker) {
            refuse(scene, "lights[" + std::to_string(i) + "].tracked_marker", "the truth's world has no flashlight marker to follow");
        }
        world->truth.lights.push_back(placedLight(scene, scene.lights[i]));
    }
    return world;
}

glm::dmat4 truthCameraFromWorld(const scene::TruthDesc& path, int frame) {
    const double angle = glm::radians(path.startDegrees + path.degreesPerFrame * frame);
    const glm::dvec3 eye = path.center + glm::dvec3(path.radius * std::cos(angle), path.radius * std::sin(angle), path.height);
    return cameraLookingAt(eye, path.center, glm::dvec3(0, 0, 1));
}

cv::Mat captureFrame(const TraceImage& image, const scene::TruthDesc& path, uint64_t noiseSeed) {
    cv::Mat linear(int(image.height), int(image.width), CV_32FC3);
    for (uint32_t y = 0; y < image.height; ++y) {
        for (uint32_t x = 0; x < image.width; ++x) {
            const glm::vec3 r = image.radiance[size_t{y} * image.width + x];
            linear.at<cv::Vec3f>(int(y), int(x)) = {r.b, r.g, r.r};
        }
    }
    if (path.blur > 0) cv::GaussianBlur(linear, linear, cv::Size(0, 0), path.blur, path.blur, cv::BORDER_REFLECT);
    cv::Mat noise(linear.size(), CV_32FC3, cv::Scalar::all(0));
    if (path.noise > 0) {
        cv::RNG rng(noiseSeed);
        rng.fill(noise, cv::RNG::NORMAL, 0.0, path.noise);
    }
    cv::Mat out(linear.size(), CV_8UC3);
    for (int y = 0; y < out.rows; ++y) {
        for (int x = 0; x < out.cols; ++x) {
            for (int c = 0; c < 3; ++c) {
                const double level = 255.0 * srgbFromLinear(linear.at<cv::Vec3f>(y, x)[c]) + noise.at<cv::Vec3f>(y, x)[c];
                out.at<cv::Vec3b>(y, x)[c] = static_cast<uint8_t>(std::clamp(std::lround(level), 0L, 255L));
            }
        }
    }
    return out;
}

}  // namespace phantom::reference
