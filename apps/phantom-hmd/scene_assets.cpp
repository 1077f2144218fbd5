#include "apps/phantom-hmd/scene_assets.h"

#include "engine/sh/lighting_order.h"
#include "engine/sh/probe_blend.h"
#include "engine/sh/probe_io.h"
#include "engine/sh/rotation.h"
#include "engine/track/demo_camera.h"
#include "engine/track/phantom_trace.h"
#include "engine/track/tag_pose.h"
#include "passes/sh_projection.h"

#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace phantom::apps {

namespace {

using scene::SceneError;

// Runs `load`, turning its failure into an error that names the scene field.
template <typename F>
auto atField(const scene::SceneDesc& scene, const std::string& field, F&& load) {
    try {
        return load();
    } catch (const SceneError&) {
        throw;
    } catch (const std::exception& e) {
        throw SceneError(scene.file, field, e.what());
    }
}

// The first `bands` bands of `sh`.
sh::ShRgb truncated(const sh::ShRgb& sh, int bands) {
    sh::ShRgb out = sh;
    out.bands = bands;
    out.coefficients.resize(sh::coefficientCount(bands));
    return out;
}

// The rotation part of a rigid transform with uniform scale.
glm::dmat3 rotationOf(const glm::dmat4& m) {
    glm::dmat3 r(m);
    for (int c = 0; c < 3; ++c) r[c] = glm::normalize(r[c]);
    return r;
}

track::Pose poseFromMatrix(const glm::dmat4& m) {
    track::Pose pose;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) pose.rotation(r, c) = m[c][r];
        pose.translation[r] = m[3][r];
    }
    return pose;
}

track::Calibration calibrationFor(const scene::SceneDesc& scene, cv::Size frameSize) {
    const scene::CameraDesc& camera = scene.camera;
    if (camera.source == scene::CameraDesc::Source::Demo) return track::demoCalibration(frameSize);
    return atField(scene, camera.source == scene::CameraDesc::Source::File ? "camera.calibration" : "camera.intrinsics", [&] {
        track::checkFrameSize(camera.calibration, "input '" + scene.input + "'", frameSize.width, frameSize.height);
        return camera.calibration;
    });
}

std::vector<track::MappedTag> markerMapFor(const scene::SceneDesc& scene) {
    if (scene.markers.empty()) throw SceneError(scene.file, "markers.tags", "tracking needs at least one marker");
    std::vector<track::MappedTag> tags;
    for (const scene::MarkerDesc& m : scene.markers) tags.push_back({m.id, m.size, poseFromMatrix(m.pose.parentFromLocal())});
    atField(scene, "markers.tags", [&] { return track::MarkerMap(tags); });
    return tags;
}

scene::Mesh tracedMesh(const scene::SceneDesc& scene, const scene::PhantomDesc& phantom, const std::string& field,
                       const track::Calibration& calibration) {
    const scene::TracedPolygon& traced = *phantom.traced;
    std::vector<cv::Point2d> points;
    for (const glm::dvec2& p : traced.points) points.emplace_back(p.x, p.y);
    if (!traced.image.empty()) {
        const cv::Mat gray = cv::imread(traced.image.string(), cv::IMREAD_GRAYSCALE);
        if (gray.empty()) throw SceneError(scene.file, field + ".image", "cannot read image '" + traced.image.string() + "'");
        track::checkFrameSize(calibration, traced.image.string(), gray.cols, gray.rows);
        const int id = *phantom.pose.marker;
        const std::vector<track::TagDetection> found = track::TagDetector(scene.tracking.detector).detect(gray);
        const auto tag = std::find_if(found.begin(), found.end(), [&](const track::TagDetection& d) { return d.id == id; });
        if (tag == found.end()) {
            throw SceneError(scene.file, field + ".image",
                             "marker " + std::to_string(id) + " is not in view in '" + traced.image.string() + "'");
        }
        const track::TagPose pose = track::estimateTagPose(*tag, calibration, {scene.marker(id)->size, 1.0});
        points = track::backProjectPixels(points, calibration, pose.chosen);
    }
    return track::planarMesh(points, traced.subdivide);
}

int chooseBands(const scene::SceneDesc& scene, SceneAssets& assets) {
    if (scene.lighting.bands) {
        if (*scene.lighting.bands > assets.bakedBands) {
            throw SceneError(scene.file, "lighting.bands",
                             std::to_string(*scene.lighting.bands) + " bands asked for, the bakes hold " +
                                 std::to_string(assets.bakedBands));
        }
        assets.orderChoice = "set by lighting.bands";
        return *scene.lighting.bands;
    }
    if (!scene.lighting.errorTarget) {
        assets.orderChoice = "the baked order";
        return assets.bakedBands;
    }
    // The lowest order within the target for every object under this probe.
    std::vector<std::vector<sh::OrderError>> errors;
    int bands = 1;
    for (const SceneObject& object : assets.objects) {
        if (!object.bake) continue;
        errors.push_back(sh::errorByOrder(object.bake->payload, object.bake->header.floatsPerVertex, assets.bakedBands,
                                          object.lighting, object.albedo));
        bands = std::max(bands, sh::lowestOrderMeeting(errors.back(), *scene.lighting.errorTarget));
    }
    double atChosen = 0, oneFewer = 0;
    for (const std::vector<sh::OrderError>& e : errors) {
        atChosen = std::max(atChosen, e[static_cast<size_t>(bands - 1)].maxError);
        if (bands > 1) oneFewer = std::max(oneFewer, e[static_cast<size_t>(bands - 2)].maxError);
    }
    std::ostringstream why;
    why << "the lowest within lighting.error_target " << *scene.lighting.errorTarget << " against the baked "
        << assets.bakedBands << " bands (error " << atChosen << " of the brightest radiance";
    if (bands > 1) why << "; " << bands - 1 << " bands: " << oneFewer;
    why << ")";
    assets.orderChoice = why.str();
    return errors.empty() ? assets.bakedBands : bands;
}

passes::GpuLight unplacedLight(const scene::LightDesc& light) {
    passes::GpuLight g{};
    g.color = glm::vec4(glm::vec3(light.color * light.intensity), static_cast<float>(light.range));
    g.cone = {static_cast<float>(std::cos(glm::radians(light.innerDegrees))),
              static_cast<float>(std::cos(glm::radians(light.outerDegrees))), 0.0f, 0.0f};
    switch (light.type) {
        case scene::LightDesc::Type::Point: g.cone.z = float(passes::LightType::Point); break;
        case scene::LightDesc::Type::Spot: g.cone.z = float(passes::LightType::Spot); break;
        case scene::LightDesc::Type::Directional: g.cone.z = float(passes::LightType::Directional); break;
    }
    return g;
}

// The casters' report goes out at load: what an open or non-manifold mesh does to its shadows.
std::optional<scene::ShadowCaster> casterFor(const scene::Mesh& mesh, const std::string& name) {
    scene::ShadowCasterReport report;
    std::optional<scene::ShadowCaster> caster = scene::buildShadowCaster(mesh, &report);
    std::printf("  %s\n", report.summary(name).c_str());
    return caster;
}

SceneLiveProbe liveProbeFor(const scene::SceneDesc& scene, const scene::ProbeDesc& desc, const std::string& field) {
    const glm::dmat4 worldFromProbe = scene.worldFromLocal(desc.pose);
    SceneLiveProbe live;
    live.position = glm::dvec3(worldFromProbe[3]);
    live.worldFromProbe = rotationOf(worldFromProbe);
    if (desc.mirrorBall) {
        const scene::MirrorBallDesc& m = *desc.mirrorBall;
        passes::MirrorBall ball;
        ball.centre = live.position;
        ball.radius = m.radius;
        ball.worldFromProbe = live.worldFromProbe;
        ball.exposure = m.exposure * desc.intensity;
        ball.maxRimAngleDegrees = m.rimDegrees;
        ball.width = static_cast<uint32_t>(m.width);
        ball.height = static_cast<uint32_t>(m.height);
        live.ball = ball;
        live.width = ball.width;
        live.height = ball.height;
        live.every = static_cast<uint32_t>(m.every);
        live.timeConstantFrames = m.timeConstantFrames;
        live.sunThreshold = m.sunThreshold;
        return live;
    }
    const scene::ProbeInputDesc& input = *desc.input;
    live.inputPattern = input.pattern;
    live.inputOptions.clampNonFinite = desc.clampNonFinite;
    live.inputOptions.layout = sh::ProbeLayout::LatLong;
    if (!desc.convention.empty()) live.inputOptions.latLongPixels = sh::parseLatLongPixels(desc.convention);
    live.inputIntensity = desc.intensity;
    live.every = static_cast<uint32_t>(input.every);
    live.timeConstantFrames = input.timeConstantFrames;
    // Frame 0 must be there: it fixes the sequence's size and convention.
    const sh::Probe first = atField(scene, field + ".input.pattern", [&] {
        const std::filesystem::path path = sequenceFrame(live.inputPattern, 0);
        if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("frame 0, '" + path.string() + "', does not exist");
        return sh::loadProbe(path, live.inputOptions);
    });
    live.width = first.width;
    live.height = first.height;
    live.pixels = first.latLongPixels;
    return live;
}

// Each SH-lit object's and receiver's share of the live probe at its position; what the file
// probes give it is the rest (docs/live-probe.md).
void addLiveShares(const scene::SceneDesc& scene, const std::vector<sh::PlacedSh>& fileProbes, SceneAssets& assets) {
    if (assets.bands > static_cast<int>(passes::ShProjectionPass::kMaxBands)) {
        throw SceneError(scene.file, "lighting.bands",
                         std::to_string(assets.bands) + " bands: a live probe is projected on the GPU with at most " +
                             std::to_string(passes::ShProjectionPass::kMaxBands) + " (set lighting.bands)");
    }
    std::vector<sh::PlacedSh> files = fileProbes;
    for (sh::PlacedSh& p : files) p.sh = truncated(p.sh, assets.bands);
    const SceneLiveProbe& live = *assets.liveProbe;
    auto shareAt = [&](const glm::dmat4& worldFromModel) {
        return sh::liveShare(files, live.position, live.worldFromProbe, worldFromModel, assets.bands);
    };
    for (SceneObject& object : assets.objects) {
        if (!object.bake) continue;
        object.live = shareAt(object.worldFromModel);
        object.lighting = object.live->fixedShare;
    }
    for (SceneReceiver& receiver : assets.receivers) {
        receiver.live = shareAt(assets.phantoms[receiver.phantom].worldFromModel);
        receiver.lighting = receiver.live->fixedShare;
    }
}

// Virtual lights, fires, compositing and shadows (docs/scene-format.md, docs/lights.md).
void loadLighting(const scene::SceneDesc& scene, SceneAssets& assets) {
    for (const scene::LightDesc& l : scene.lights) {
        SceneLight light;
        light.name = l.name;
        light.unplaced = unplacedLight(l);
        light.parentFromLight = l.trackedMarker ? l.pose.parentFromLocal() : scene.worldFromLocal(l.pose);
        light.trackedMarker = l.trackedMarker;
        light.trackedMarkerSize = l.trackedMarkerSize;
        light.castsShadows = l.castsShadows;
        assets.lights.push_back(light);
    }
    if (assets.liveProbe && assets.liveProbe->sunThreshold > 0) {
        // The live probe's sun (docs/live-probe.md): dark until a measurement finds one.
        SceneLight sun;
        sun.name = "live_sun";
        sun.unplaced = passes::GpuLight{};
        sun.unplaced.cone.z = float(passes::LightType::Directional);
        assets.liveProbe->sunLight = assets.lights.size();
        assets.lights.push_back(sun);
    }
    for (const scene::FireDesc& f : scene.fires) {
        SceneFire fire;
        fire.name = f.name;
        fire.params.emitterRadius = static_cast<float>(f.radius);
        fire.params.particleCount = static_cast<uint32_t>(f.particles);
        fire.params.seed = static_cast<uint32_t>(f.seed);
        fire.params.power = static_cast<float>(f.power);
        fire.groups = static_cast<uint32_t>(f.groups);
        // The fire's frame has its flames along +y; the placement's +z is up in the scene.
        fire.worldFromFire = scene.worldFromLocal(f.pose) * glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(1, 0, 0));
        assets.fires.push_back(fire);
    }
    const scene::CompositingDesc& c = scene.compositing;
    assets.compositing.kind = c.mode == scene::CompositingDesc::Mode::Brighten ? passes::RealCompositeMode::Kind::Brighten
                                                                               : passes::RealCompositeMode::Kind::DarkenRestore;
    assets.compositing.ambient = static_cast<float>(c.darken);
    assets.objectAmbient = glm::vec3(c.ambient);
    if (scene.shadows.budget) assets.shadowBudget = static_cast<size_t>(*scene.shadows.budget);
    if (scene.shadows.volumes == scene::ShadowsDesc::Volumes::ZPass) assets.forcedVolumes = passes::StencilMode::ZPass;
    if (scene.shadows.volumes == scene::ShadowsDesc::Volumes::ZFail) assets.forcedVolumes = passes::StencilMode::ZFail;
    if (!assets.lit()) return;
    for (SceneObject& object : assets.objects) object.caster = casterFor(object.mesh, "object " + object.name);
    if (scene.shadows.phantomsCast) {
        for (ScenePhantom& phantom : assets.phantoms) phantom.caster = casterFor(phantom.mesh, "phantom " + phantom.name);
    }
}

}  // namespace

passes::GpuLight placeLight(const passes::GpuLight& unplaced, const glm::dmat4& parentFromLight) {
    passes::GpuLight g = unplaced;
    g.position = glm::vec4(glm::vec3(parentFromLight * glm::dvec4(0, 0, 0, 1)), 0.0f);
    g.direction = glm::vec4(glm::vec3(glm::normalize(glm::dvec3(parentFromLight * glm::dvec4(0, 0, 1, 0)))), 0.0f);
    return g;
}

std::vector<glm::vec4> lightingForGpu(const sh::ShRgb& lighting) {
    std::vector<glm::vec4> out;
    for (const glm::dvec3& c : lighting.coefficients) out.emplace_back(glm::vec3(c), 0.0f);
    return out;
}

std::filesystem::path sequenceFrame(const std::filesystem::path& pattern, uint64_t frame) {
    const std::string text = pattern.string();
    const size_t percent = text.find('%');
    const size_t d = percent == std::string::npos ? std::string::npos : text.find('d', percent);
    const std::string flags = d == std::string::npos ? "" : text.substr(percent + 1, d - percent - 1);
    const bool digits = std::all_of(flags.begin(), flags.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (d == std::string::npos || !digits || flags.size() > 2 || (!flags.empty() && flags[0] != '0') ||
        text.find('%', percent + 1) != std::string::npos) {
        throw std::invalid_argument("'" + text + "' needs exactly one frame-number field, %d or %0Nd (e.g. probe_%04d.hdr)");
    }
    std::string number = std::to_string(frame);
    const size_t width = flags.empty() ? 0 : static_cast<size_t>(std::stoi(flags));
    if (number.size() < width) number.insert(0, width - number.size(), '0');
    return text.substr(0, percent) + number + text.substr(d + 1);
}

SceneAssets loadSceneAssets(const scene::SceneDesc& scene, cv::Size frameSize) {
    SceneAssets assets;
    assets.calibration = calibrationFor(scene, frameSize);
    assets.markers = markerMapFor(scene);
    assets.undistort = scene.camera.undistort;
    assets.nearPlane = scene.camera.nearPlane;
    assets.tracker.detector = scene.tracking.detector;
    assets.tracker.holdFrames = scene.tracking.holdFrames;
    assets.tracker.smoothing = {scene.tracking.smoothing, scene.tracking.minCutoff, scene.tracking.beta,
                                scene.tracking.derivativeCutoff};
    try {
        track::TagDetector check(assets.tracker.detector);
    } catch (const std::exception& e) {
        throw SceneError(scene.file, "tracking.family", e.what());
    }

    for (size_t i = 0; i < scene.phantoms.size(); ++i) {
        const scene::PhantomDesc& p = scene.phantoms[i];
        const std::string field = "phantoms[" + std::to_string(i) + "]";
        ScenePhantom phantom;
        phantom.name = p.name;
        phantom.mesh = p.traced ? atField(scene, field + ".traced", [&] { return tracedMesh(scene, p, field + ".traced", assets.calibration); })
                                : atField(scene, field + ".mesh", [&] { return scene::loadMesh(p.mesh); });
        phantom.worldFromModel = scene.worldFromLocal(p.pose);
        assets.phantoms.push_back(std::move(phantom));
    }

    int bakedBands = static_cast<int>(sh::kMaxBands);
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const scene::ObjectDesc& o = scene.objects[i];
        const std::string field = "objects[" + std::to_string(i) + "]";
        SceneObject object;
        object.name = o.name;
        object.mesh = atField(scene, field + ".mesh", [&] { return scene::loadMesh(o.mesh); });
        if (!o.bake.empty()) {
            object.bake = atField(scene, field + ".bake", [&] {
            bake::BakeFile file = bake::readBakeFile(o.bake);
            if (file.header.kind != 0) throw bake::BakeFileError("'" + o.bake.string() + "' is a receiver bake, not an object's");
            bake::checkMatchesMesh(file, o.bake.string(), object.mesh.positions.size(), scene::geometryHash(object.mesh),
                                   o.mesh.string());
            return file;
        });
            bakedBands = std::min(bakedBands, static_cast<int>(object.bake->header.order));
        }
        object.worldFromModel = scene.worldFromLocal(o.pose);
        object.albedo = o.albedo;
        assets.objects.push_back(std::move(object));
    }
    for (size_t i = 0; i < scene.receivers.size(); ++i) {
        const scene::ReceiverDesc& r = scene.receivers[i];
        const std::string field = "receivers[" + std::to_string(i) + "]";
        SceneReceiver receiver;
        const auto phantom = std::find_if(assets.phantoms.begin(), assets.phantoms.end(),
                                          [&](const ScenePhantom& p) { return p.name == r.phantom; });
        receiver.phantom = static_cast<size_t>(phantom - assets.phantoms.begin());
        receiver.bake = atField(scene, field + ".bake", [&] {
            bake::BakeFile file = bake::readBakeFile(r.bake);
            if (file.header.kind != 1) throw bake::BakeFileError("'" + r.bake.string() + "' is an object bake, not a receiver's");
            bake::checkMatchesMesh(file, r.bake.string(), phantom->mesh.positions.size(), scene::geometryHash(phantom->mesh),
                                   "phantom '" + r.phantom + "'");
            std::vector<uint64_t> occluders;
            std::string names;
            for (const SceneObject& object : assets.objects) {
                occluders.push_back(scene::geometryHash(object.mesh));
                names += (names.empty() ? "" : ", ") + object.name;
            }
            bake::checkOccluder(file, r.bake.string(), occluders, names);
            return file;
        });
        bakedBands = std::min(bakedBands, static_cast<int>(receiver.bake.header.order));
        assets.receivers.push_back(std::move(receiver));
    }
    // Each probe's SH in the world frame, at the place it was taken; a scene's single probe is
    // everywhere. L_model(d) = L_world(R d) for world-from-model R: the blend at the model's origin
    // turned by R^T.
    std::vector<sh::PlacedSh> probes;
    const std::vector<scene::ProbeDesc> probeDescs = scene.probe ? std::vector{*scene.probe} : scene.probes;
    for (size_t i = 0; i < probeDescs.size(); ++i) {
        const scene::ProbeDesc& desc = probeDescs[i];
        const std::string field = scene.probe ? std::string("probe") : "probes[" + std::to_string(i) + "]";
        if (desc.live()) {
            assets.liveProbe = liveProbeFor(scene, desc, field);
            continue;
        }
        const sh::Probe probe = atField(scene, field + ".file", [&] {
            sh::ProbeLoadOptions options;
            options.clampNonFinite = desc.clampNonFinite;
            if (!desc.layout.empty()) options.layout = sh::parseProbeLayout(desc.layout);
            if (!desc.convention.empty()) options.latLongPixels = sh::parseLatLongPixels(desc.convention);
            return sh::loadProbe(desc.file, options);
        });
        sh::ShRgb lighting = sh::project(probe, bakedBands);
        for (glm::dvec3& c : lighting.coefficients) c *= desc.intensity;
        const glm::dmat4 worldFromProbe = scene.worldFromLocal(desc.pose);
        probes.push_back({glm::dvec3(worldFromProbe[3]), sh::rotate(lighting, rotationOf(worldFromProbe))});
    }
    const bool probeLighting = !probes.empty() || assets.liveProbe;
    assets.bakedBands = probeLighting ? bakedBands : 0;
    auto lightingAt = [&](const glm::dmat4& worldFromModel) {
        return sh::rotate(sh::blendProbes(probes, glm::dvec3(worldFromModel[3])), glm::transpose(rotationOf(worldFromModel)));
    };
    if (!probes.empty()) {
        for (SceneObject& object : assets.objects) {
            if (object.bake) object.lighting = lightingAt(object.worldFromModel);
        }
        for (SceneReceiver& receiver : assets.receivers) receiver.lighting = lightingAt(assets.phantoms[receiver.phantom].worldFromModel);
    }
    assets.bands = probeLighting ? chooseBands(scene, assets) : 0;
    if (assets.liveProbe) addLiveShares(scene, probes, assets);
    loadLighting(scene, assets);
    return assets;
}

}  // namespace phantom::apps
