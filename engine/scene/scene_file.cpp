#include "engine/scene/scene_file.h"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace phantom::scene {

using nlohmann::json;

SceneError::SceneError(const std::filesystem::path& file, const std::string& field, const std::string& problem)
    : std::runtime_error(file.string() + ": " + (field.empty() ? "" : field + ": ") + problem), field_(field) {}

glm::dmat4 Placement::parentFromLocal() const {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), position);
    if (rotationDegrees != 0.0) m = glm::rotate(m, glm::radians(rotationDegrees), glm::normalize(rotationAxis));
    return glm::scale(m, glm::dvec3(scale));
}

const MarkerDesc* SceneDesc::marker(int id) const {
    for (const MarkerDesc& m : markers) {
        if (m.id == id) return &m;
    }
    return nullptr;
}

const PhantomDesc* SceneDesc::phantom(const std::string& name) const {
    for (const PhantomDesc& p : phantoms) {
        if (p.name == name) return &p;
    }
    return nullptr;
}

glm::dmat4 SceneDesc::worldFromLocal(const Placement& placement) const {
    const glm::dmat4 local = placement.parentFromLocal();
    if (!placement.marker) return local;
    return marker(*placement.marker)->pose.parentFromLocal() * local;
}

namespace {

// Bounds on what a scene may say, in the units of docs/scene-format.md: far beyond any real room,
// and far inside what float arithmetic on the GPU keeps finite.
constexpr double kMaxCoordinate = 1e4;        // metres, any position's component
constexpr double kMaxSceneValue = 1e6;        // colours, albedos' and axes' components, and the like
constexpr double kMaxMarkerSize = 10.0;       // metres
constexpr double kMaxNearPlane = 10.0;        // metres
constexpr double kMaxScale = 1e4;
constexpr double kMaxIntensity = 1e6;
constexpr double kMaxLiveBallRadius = 10.0;  // metres         // probe scale, light irradiance, fire power
constexpr double kMaxFocalOrCentre = 1e6;     // pixels
constexpr double kMaxFilterValue = 1e6;       // One-Euro cutoffs (Hz) and beta
constexpr double kMaxDegrees = 1e6;

std::string readable(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

const char* typeName(const json& value) {
    switch (value.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "a boolean";
        case json::value_t::string: return "a string";
        case json::value_t::array: return "an array";
        case json::value_t::object: return "an object";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned: return "an integer";
        case json::value_t::number_float: return "a number";
        default: return "an unsupported value";
    }
}

// One JSON object being read: every key it reads is remembered, so that `finish` can reject the
// ones nobody asked for (typos would otherwise silently fall back to defaults).
class Fields {
public:
    Fields(const std::filesystem::path& file, const json& value, std::string path)
        : file_(file), value_(value), path_(std::move(path)) {
        if (!value.is_object()) fail("", std::string("expected an object, found ") + typeName(value));
    }

    [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
        throw SceneError(file_, join(key), problem);
    }
    std::string join(const std::string& key) const {
        if (key.empty()) return path_;
        return path_.empty() ? key : path_ + "." + key;
    }
    bool has(const std::string& key) {
        seen_.insert(key);
        return value_.contains(key);
    }
    const json& at(const std::string& key) {
        if (!has(key)) fail(key, "required field is missing");
        return value_.at(key);
    }
    const std::filesystem::path& file() const { return file_; }

    double number(const std::string& key, std::optional<double> fallback = std::nullopt) {
        if (!has(key)) {
            if (fallback) return *fallback;
            fail(key, "required field is missing");
        }
        const json& v = value_.at(key);
        if (!v.is_number()) fail(key, std::string("expected a number, found ") + typeName(v));
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail(key, "must be finite");
        return d;
    }
    double positive(const std::string& key, std::optional<double> fallback = std::nullopt) {
        const double d = number(key, fallback);
        if (!(d > 0)) fail(key, "must be greater than 0, is " + readable(d));
        return d;
    }
    // In (0, high]: the upper bound keeps a value the renderer squares or inverts finite.
    double positiveAtMost(const std::string& key, double high, std::optional<double> fallback = std::nullopt) {
        const double d = positive(key, fallback);
        if (d > high) fail(key, "must be at most " + readable(high) + ", is " + readable(d));
        return d;
    }
    double within(const std::string& key, double low, double high, std::optional<double> fallback = std::nullopt) {
        const double d = number(key, fallback);
        if (d < low || d > high) fail(key, "must be in [" + readable(low) + ", " + readable(high) + "], is " + readable(d));
        return d;
    }
    int integer(const std::string& key, int low, int high, std::optional<int> fallback = std::nullopt) {
        if (!has(key)) {
            if (fallback) return *fallback;
            fail(key, "required field is missing");
        }
        const json& v = value_.at(key);
        if (!v.is_number_integer()) fail(key, std::string("expected an integer, found ") + typeName(v));
        const auto i = v.get<int64_t>();
        if (i < low || i > high) {
            fail(key, "must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], is " + std::to_string(i));
        }
        return static_cast<int>(i);
    }
    bool boolean(const std::string& key, bool fallback) {
        if (!has(key)) return fallback;
        const json& v = value_.at(key);
        if (!v.is_boolean()) fail(key, std::string("expected true or false, found ") + typeName(v));
        return v.get<bool>();
    }
    std::string string(const std::string& key, std::optional<std::string> fallback = std::nullopt) {
        if (!has(key)) {
            if (fallback) return *fallback;
            fail(key, "required field is missing");
        }
        const json& v = value_.at(key);
        if (!v.is_string()) fail(key, std::string("expected a string, found ") + typeName(v));
        if (v.get<std::string>().empty()) fail(key, "must not be empty");
        return v.get<std::string>();
    }
    // A file that must exist; relative to the scene file's directory.
    std::filesystem::path existingFile(const std::string& key) {
        const std::filesystem::path path = resolve(string(key));
        std::error_code error;
        if (std::filesystem::is_directory(path, error)) fail(key, "'" + path.string() + "' is a directory, not a file");
        if (!std::filesystem::is_regular_file(path, error)) fail(key, "file '" + path.string() + "' does not exist");
        return path;
    }
    std::filesystem::path resolve(const std::filesystem::path& path) const {
        return path.is_absolute() ? path : file_.parent_path() / path;
    }
    std::vector<double> numbers(const std::string& key, size_t count) {
        const json& v = at(key);
        if (!v.is_array() || (count != 0 && v.size() != count)) {
            fail(key, count ? "expected an array of " + std::to_string(count) + " numbers" : "expected an array of numbers");
        }
        std::vector<double> out;
        for (size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
                fail(key + "[" + std::to_string(i) + "]", std::string("expected a finite number, found ") + typeName(v[i]));
            }
            out.push_back(v[i].get<double>());
        }
        return out;
    }
    glm::dvec3 vec3(const std::string& key, glm::dvec3 fallback, double bound = kMaxSceneValue) {
        if (!has(key)) return fallback;
        const std::vector<double> v = numbers(key, 3);
        for (size_t i = 0; i < 3; ++i) {
            if (std::abs(v[i]) > bound) {
                fail(key + "[" + std::to_string(i) + "]", "must be within +-" + readable(bound) + ", is " + readable(v[i]));
            }
        }
        return {v[0], v[1], v[2]};
    }
    void eachObject(const std::string& key, const std::function<void(Fields&)>& read) {
        if (!has(key)) return;
        const json& v = value_.at(key);
        if (!v.is_array()) fail(key, std::string("expected an array, found ") + typeName(v));
        for (size_t i = 0; i < v.size(); ++i) {
            Fields element(file_, v[i], join(key) + "[" + std::to_string(i) + "]");
            read(element);
            element.finish();
        }
    }
    void object(const std::string& key, const std::function<void(Fields&)>& read) {
        if (!has(key)) return;
        Fields child(file_, value_.at(key), join(key));
        read(child);
        child.finish();
    }
    void finish() const {
        for (const auto& [key, unused] : value_.items()) {
            if (!seen_.count(key)) {
                std::string known;
                for (const std::string& k : seen_) known += (known.empty() ? "" : ", ") + k;
                fail(key, "unknown field (known here: " + known + ")");
            }
        }
    }

private:
    const std::filesystem::path& file_;
    const json& value_;
    std::string path_;
    std::set<std::string> seen_;
};

Placement readPlacement(Fields& f, bool allowMarker) {
    Placement p;
    if (f.has("marker")) {
        if (!allowMarker) f.fail("marker", "a marker's pose is relative to the world, not to another marker");
        p.marker = f.integer("marker", 0, 1 << 20);
    }
    p.position = f.vec3("position", p.position, kMaxCoordinate);
    f.object("rotation", [&](Fields& r) {
        p.rotationAxis = r.vec3("axis", p.rotationAxis);
        if (glm::length(p.rotationAxis) < 1e-9) r.fail("axis", "must not be the zero vector");
        p.rotationDegrees = r.within("degrees", -kMaxDegrees, kMaxDegrees);
    });
    p.scale = f.positiveAtMost("scale", kMaxScale, 1.0);
    return p;
}

void readCamera(Fields& f, CameraDesc& camera) {
    const bool hasFile = f.has("calibration");
    const bool hasInline = f.has("intrinsics");
    if (hasFile && hasInline) f.fail("intrinsics", "give either calibration or intrinsics, not both");
    if (hasFile) {
        if (f.string("calibration") == "demo") {
            camera.source = CameraDesc::Source::Demo;
        } else {
            camera.source = CameraDesc::Source::File;
            camera.calibrationFile = f.existingFile("calibration");
            try {
                camera.calibration = track::readCalibration(camera.calibrationFile);
            } catch (const track::CalibrationError& e) {
                f.fail("calibration", e.what());
            }
        }
    }
    f.object("intrinsics", [&](Fields& k) {
        camera.source = CameraDesc::Source::Inline;
        const double fx = k.positiveAtMost("fx", kMaxFocalOrCentre), fy = k.positiveAtMost("fy", kMaxFocalOrCentre);
        const double cx = k.within("cx", -kMaxFocalOrCentre, kMaxFocalOrCentre);
        const double cy = k.within("cy", -kMaxFocalOrCentre, kMaxFocalOrCentre);
        camera.calibration.cameraMatrix = cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1);
        camera.calibration.width = k.integer("width", 1, 1 << 15);
        camera.calibration.height = k.integer("height", 1, 1 << 15);
        if (k.has("distortion")) {
            camera.calibration.distortion = k.numbers("distortion", 0);
            const size_t n = camera.calibration.distortion.size();
            if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
                k.fail("distortion", "OpenCV's models have 4, 5, 8, 12 or 14 coefficients, not " + std::to_string(n));
            }
        }
    });
    camera.undistort = f.boolean("undistort", camera.undistort);
    camera.nearPlane = f.positiveAtMost("near", kMaxNearPlane, camera.nearPlane);
}

void readTracking(Fields& f, TrackingDesc& tracking) {
    track::DetectorSettings& d = tracking.detector;
    d.family = f.string("family", d.family);
    d.decimate = static_cast<float>(f.number("decimate", d.decimate));
    if (d.decimate < 1.0f || d.decimate > 16.0f) f.fail("decimate", "must be in [1, 16]");
    d.sigma = static_cast<float>(f.within("sigma", 0.0, 100.0, d.sigma));
    d.refineEdges = f.boolean("refine_edges", d.refineEdges);
    d.sharpening = f.within("sharpening", 0.0, 1.0, d.sharpening);
    d.threads = f.integer("threads", 1, 64, d.threads);
    tracking.holdFrames = f.integer("hold_frames", 0, 100000, tracking.holdFrames);
    f.object("smoothing", [&](Fields& s) {
        tracking.smoothing = s.boolean("enabled", true);
        tracking.minCutoff = s.positiveAtMost("min_cutoff", kMaxFilterValue, tracking.minCutoff);
        tracking.beta = s.within("beta", 0.0, kMaxFilterValue, tracking.beta);
        tracking.derivativeCutoff = s.positiveAtMost("derivative_cutoff", kMaxFilterValue, tracking.derivativeCutoff);
    });
}

std::string uniqueName(Fields& f, std::set<std::string>& names) {
    const std::string name = f.string("name");
    if (!names.insert(name).second) f.fail("name", "'" + name + "' is used twice");
    return name;
}

void checkMarkerReference(Fields& f, const SceneDesc& scene, const Placement& placement) {
    if (placement.marker && !scene.marker(*placement.marker)) {
        f.fail("marker", "no marker with id " + std::to_string(*placement.marker) + " in markers.tags");
    }
}

PhantomDesc readPhantom(Fields& f, const SceneDesc& scene, std::set<std::string>& names) {
    PhantomDesc p;
    p.name = uniqueName(f, names);
    const bool hasMesh = f.has("mesh"), hasTraced = f.has("traced");
    if (hasMesh == hasTraced) f.fail("mesh", "give exactly one of mesh or traced");
    if (hasMesh) p.mesh = f.existingFile("mesh");
    p.pose = readPlacement(f, true);
    checkMarkerReference(f, scene, p.pose);
    f.object("traced", [&](Fields& t) {
        TracedPolygon traced;
        if (t.has("image")) {
            traced.image = t.existingFile("image");
            if (!p.pose.marker) t.fail("image", "a polygon traced in an image lies on a marker's plane: give the phantom a marker");
        }
        const json& points = t.at("points");
        if (!points.is_array() || points.size() < 3) t.fail("points", "expected an array of at least 3 [x, y] points");
        for (size_t i = 0; i < points.size(); ++i) {
            const json& q = points[i];
            if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number()) {
                t.fail("points[" + std::to_string(i) + "]", "expected [x, y]");
            }
            const double x = q[0].get<double>(), y = q[1].get<double>();
            if (!(std::abs(x) <= kMaxFocalOrCentre && std::abs(y) <= kMaxFocalOrCentre)) {
                t.fail("points[" + std::to_string(i) + "]", "each coordinate must be within +-" + readable(kMaxFocalOrCentre));
            }
            traced.points.emplace_back(x, y);
        }
        traced.subdivide = t.within("subdivide", 0.0, kMaxCoordinate, 0.0);
        p.traced = std::move(traced);
    });
    p.look.albedo = f.vec3("albedo", p.look.albedo);
    for (int c = 0; c < 3; ++c) {
        if (p.look.albedo[c] < 0 || p.look.albedo[c] > 1) f.fail("albedo", "each channel must be in [0, 1]");
    }
    f.object("texture", [&](Fields& t) {
        p.look.texture = t.existingFile("file");
        const std::vector<double> size = t.numbers("size", 2);
        for (size_t i = 0; i < 2; ++i) {
            if (!(size[i] > 0 && size[i] <= kMaxCoordinate)) {
                t.fail("size[" + std::to_string(i) + "]", "must be in (0, " + readable(kMaxCoordinate) + "] metres");
            }
        }
        p.look.textureSize = {size[0], size[1]};
    });
    return p;
}

LightDesc readLight(Fields& f, const SceneDesc& scene, std::set<std::string>& names) {
    LightDesc light;
    light.name = uniqueName(f, names);
    const std::string type = f.string("type");
    if (type == "point") {
        light.type = LightDesc::Type::Point;
    } else if (type == "spot") {
        light.type = LightDesc::Type::Spot;
    } else if (type == "directional") {
        light.type = LightDesc::Type::Directional;
    } else {
        f.fail("type", "'" + type + "' is not point, spot or directional");
    }
    light.color = f.vec3("color", light.color);
    for (int c = 0; c < 3; ++c) {
        if (light.color[c] < 0) f.fail("color", "channels must not be negative");
    }
    light.intensity = f.positiveAtMost("intensity", kMaxIntensity, light.intensity);
    light.range = f.number("range", light.range);
    if (light.range < 0) f.fail("range", "must not be negative (0: unbounded)");
    if (light.range > kMaxCoordinate) f.fail("range", "must be at most " + readable(kMaxCoordinate) + " metres");
    if (light.type == LightDesc::Type::Directional && light.range > 0) f.fail("range", "a directional light has no range");
    if (light.type == LightDesc::Type::Spot) {
        light.innerDegrees = f.number("inner_degrees", light.innerDegrees);
        light.outerDegrees = f.number("outer_degrees", light.outerDegrees);
        if (!(light.innerDegrees >= 0 && light.innerDegrees < light.outerDegrees && light.outerDegrees < 90)) {
            f.fail("outer_degrees", "spot cone needs 0 <= inner_degrees < outer_degrees < 90");
        }
    }
    light.pose = readPlacement(f, true);
    if (light.pose.scale != 1.0) f.fail("scale", "a light has no scale");
    checkMarkerReference(f, scene, light.pose);
    f.object("tracked_marker", [&](Fields& t) {
        light.trackedMarker = t.integer("id", 0, 1 << 20);
        light.trackedMarkerSize = t.positiveAtMost("size", kMaxMarkerSize);
        if (scene.marker(*light.trackedMarker)) {
            t.fail("id", "marker " + std::to_string(*light.trackedMarker) +
                             " is one of the world's markers; a tracked light's marker moves on its own");
        }
    });
    if (light.trackedMarker && light.pose.marker) f.fail("marker", "give either marker or tracked_marker, not both");
    light.castsShadows = f.boolean("casts_shadows", light.castsShadows);
    return light;
}

// `placed`: one of `probes`, which needs the position it was taken at.
ProbeDesc readProbe(Fields& f, bool placed) {
    ProbeDesc probe;
    f.object("mirror_ball", [&](Fields& m) {
        MirrorBallDesc ball;
        ball.radius = m.positiveAtMost("radius", kMaxLiveBallRadius);
        ball.exposure = m.positiveAtMost("exposure", kMaxIntensity, 1.0);
        ball.rimDegrees = m.within("rim_degrees", 30.0, 89.0, 80.0);
        ball.every = m.integer("every", 1, 1000, 1);
        ball.timeConstantFrames = m.within("time_constant_frames", 0.0, 10000.0, 4.0);
        ball.width = m.integer("width", 8, 1024, 128);
        ball.height = m.integer("height", 4, 512, 64);
        ball.sunThreshold = m.within("sun_threshold", 0.0, kMaxIntensity, 0.0);
        if (ball.sunThreshold > 0 && ball.sunThreshold <= 1) {
            m.fail("sun_threshold", "must be 0 (no sun) or above 1 (times the median luminance), is " + readable(ball.sunThreshold));
        }
        probe.mirrorBall = ball;
    });
    f.object("input", [&](Fields& in) {
        ProbeInputDesc input;
        const std::string pattern = in.string("pattern");
        if (pattern.find('%') == std::string::npos) in.fail("pattern", "'" + pattern + "' has no frame number (printf, as %04d)");
        input.pattern = in.resolve(pattern);
        input.every = in.integer("every", 1, 1000, 1);
        input.timeConstantFrames = in.within("time_constant_frames", 0.0, 10000.0, 4.0);
        probe.input = input;
    });
    if (probe.mirrorBall && probe.input) f.fail("input", "give mirror_ball or input, not both");
    if (probe.mirrorBall) {
        if (f.has("file")) f.fail("file", "a mirror-ball probe is measured live: give mirror_ball or file, not both");
        if (!f.has("position")) f.fail("position", "a mirror-ball probe needs the ball's centre");
    } else if (probe.input) {
        if (f.has("file")) f.fail("file", "a probe sequence is read frame by frame: give input or file, not both");
    } else {
        probe.file = f.existingFile("file");
    }
    if (placed && !f.has("position")) f.fail("position", "a probe in probes needs the position it was taken at");
    probe.pose = readPlacement(f, false);
    probe.clampNonFinite = f.boolean("clamp_non_finite", false);
    probe.intensity = f.positiveAtMost("intensity", kMaxIntensity, 1.0);
    probe.layout = f.string("layout", "");
    if (!probe.layout.empty() && probe.layout != "latlong" && probe.layout != "angular" && probe.layout != "cube-strip" &&
        probe.layout != "cube-cross") {
        f.fail("layout", "'" + probe.layout + "' is not latlong, angular, cube-strip or cube-cross");
    }
    probe.convention = f.string("convention", "");
    if (!probe.convention.empty() && probe.convention != "openexr" && probe.convention != "centred") {
        f.fail("convention", "'" + probe.convention + "' is not openexr or centred");
    }
    return probe;
}

void readCompositing(Fields& f, CompositingDesc& compositing) {
    const std::string mode = f.string("mode", "brighten");
    if (mode == "brighten") {
        compositing.mode = CompositingDesc::Mode::Brighten;
    } else if (mode == "darken_restore") {
        compositing.mode = CompositingDesc::Mode::DarkenRestore;
    } else {
        f.fail("mode", "'" + mode + "' is not brighten or darken_restore");
    }
    compositing.darken = f.number("darken", compositing.darken);
    if (compositing.darken < 0 || compositing.darken > 1) f.fail("darken", "F must be in [0, 1]");
    compositing.ambient = f.vec3("ambient", compositing.ambient);
    for (int c = 0; c < 3; ++c) {
        if (compositing.ambient[c] < 0) f.fail("ambient", "channels must not be negative");
    }
}

void readShadows(Fields& f, ShadowsDesc& shadows) {
    if (f.has("budget")) shadows.budget = f.integer("budget", 0, static_cast<int>(kMaxShadowedLights));
    const std::string volumes = f.string("volumes", "auto");
    if (volumes == "auto") {
        shadows.volumes = ShadowsDesc::Volumes::Auto;
    } else if (volumes == "z-pass") {
        shadows.volumes = ShadowsDesc::Volumes::ZPass;
    } else if (volumes == "z-fail") {
        shadows.volumes = ShadowsDesc::Volumes::ZFail;
    } else {
        f.fail("volumes", "'" + volumes + "' is not auto, z-pass or z-fail");
    }
    shadows.phantomsCast = f.boolean("phantoms_cast", shadows.phantomsCast);
}

FireDesc readFire(Fields& f, const SceneDesc& scene, std::set<std::string>& names) {
    FireDesc fire;
    fire.name = uniqueName(f, names);
    fire.pose = readPlacement(f, true);
    checkMarkerReference(f, scene, fire.pose);
    fire.radius = f.positiveAtMost("radius", kMaxCoordinate, fire.radius);
    fire.particles = f.integer("particles", 1, 1 << 22, fire.particles);
    fire.groups = f.integer("groups", 1, static_cast<int>(kMaxSceneLights), fire.groups);
    if (fire.groups > fire.particles) f.fail("groups", "more groups than particles");
    fire.seed = f.integer("seed", 0, 1 << 30, fire.seed);
    fire.power = f.positiveAtMost("power", kMaxIntensity, fire.power);
    return fire;
}

void readTruth(Fields& f, TruthDesc& truth) {
    f.object("camera_path", [&](Fields& c) {
        truth.center = c.vec3("center", truth.center, kMaxCoordinate);
        // A camera straight above the centre would have no direction for the image's up.
        truth.radius = c.positiveAtMost("radius", kMaxCoordinate, truth.radius);
        truth.height = c.within("height", -kMaxCoordinate, kMaxCoordinate, truth.height);
        truth.startDegrees = c.within("start_degrees", -kMaxDegrees, kMaxDegrees, truth.startDegrees);
        truth.degreesPerFrame = c.within("degrees_per_frame", -360.0, 360.0, truth.degreesPerFrame);
    });
    truth.bounces = f.integer("bounces", 0, 64, truth.bounces);
    truth.noise = f.within("noise", 0.0, 255.0, truth.noise);
    truth.blur = f.within("blur", 0.0, 100.0, truth.blur);
}

SceneDesc parse(const json& root, const std::filesystem::path& file) {
    SceneDesc scene;
    scene.file = file;
    Fields f(file, root, "");
    const int version = f.integer("version", 1, 1 << 20);
    if (version != kSceneFormatVersion) {
        f.fail("version", "this build reads version " + std::to_string(kSceneFormatVersion) + ", the file is version " +
                              std::to_string(version));
    }
    scene.input = f.string("input", scene.input);
    f.object("camera", [&](Fields& c) { readCamera(c, scene.camera); });
    f.object("tracking", [&](Fields& t) { readTracking(t, scene.tracking); });
    f.object("markers", [&](Fields& m) {
        scene.tracking.detector.family = m.string("family", scene.tracking.detector.family);
        m.eachObject("tags", [&](Fields& t) {
            MarkerDesc marker;
            marker.id = t.integer("id", 0, 1 << 20);
            if (scene.marker(marker.id)) t.fail("id", "marker " + std::to_string(marker.id) + " is listed twice");
            marker.size = t.positiveAtMost("size", kMaxMarkerSize);
            marker.pose = readPlacement(t, false);
            if (marker.pose.scale != 1.0) t.fail("scale", "a marker's pose has no scale (its size is `size`)");
            scene.markers.push_back(marker);
        });
    });
    std::set<std::string> phantomNames, objectNames;
    f.eachObject("phantoms", [&](Fields& p) { scene.phantoms.push_back(readPhantom(p, scene, phantomNames)); });
    f.object("probe", [&](Fields& p) { scene.probe = readProbe(p, false); });
    f.eachObject("probes", [&](Fields& p) { scene.probes.push_back(readProbe(p, true)); });
    if (scene.probe && !scene.probes.empty()) f.fail("probes", "give either probe or probes, not both");
    if (f.has("probes") && scene.probes.empty()) f.fail("probes", "an empty list: give at least one probe");
    f.object("lighting", [&](Fields& l) {
        if (l.has("bands")) scene.lighting.bands = l.integer("bands", 1, 8);
        if (l.has("error_target")) {
            scene.lighting.errorTarget = l.positiveAtMost("error_target", 1.0);
            if (scene.lighting.bands) l.fail("error_target", "give either bands or error_target, not both");
        }
    });
    f.eachObject("objects", [&](Fields& o) {
        ObjectDesc object;
        object.name = uniqueName(o, objectNames);
        object.mesh = o.existingFile("mesh");
        if (o.has("bake")) object.bake = o.existingFile("bake");
        object.albedo = o.vec3("albedo", object.albedo);
        for (int c = 0; c < 3; ++c) {
            if (object.albedo[c] < 0 || object.albedo[c] > 1) o.fail("albedo", "each channel must be in [0, 1]");
        }
        object.pose = readPlacement(o, true);
        checkMarkerReference(o, scene, object.pose);
        scene.objects.push_back(object);
    });
    f.eachObject("receivers", [&](Fields& r) {
        ReceiverDesc receiver;
        receiver.phantom = r.string("phantom");
        if (!scene.phantom(receiver.phantom)) r.fail("phantom", "no phantom named '" + receiver.phantom + "'");
        receiver.bake = r.existingFile("bake");
        scene.receivers.push_back(receiver);
    });
    std::set<std::string> lightNames, fireNames;
    f.eachObject("lights", [&](Fields& l) { scene.lights.push_back(readLight(l, scene, lightNames)); });
    f.object("compositing", [&](Fields& c) { readCompositing(c, scene.compositing); });
    f.object("shadows", [&](Fields& s) { readShadows(s, scene.shadows); });
    f.eachObject("fire", [&](Fields& fire) { scene.fires.push_back(readFire(fire, scene, fireNames)); });
    f.object("truth", [&](Fields& t) { readTruth(t, scene.truth.emplace()); });
    f.finish();
    size_t groups = 0;
    for (const FireDesc& fire : scene.fires) groups += static_cast<size_t>(fire.groups);
    if (scene.lights.size() + groups > kMaxSceneLights) {
        throw SceneError(file, "lights", std::to_string(scene.lights.size()) + " lights and " + std::to_string(groups) +
                                             " fire groups: a scene may have at most " + std::to_string(kMaxSceneLights) +
                                             " lights, fire groups included (each one is drawn in passes of its own)");
    }
    const auto casting = static_cast<size_t>(
        std::count_if(scene.lights.begin(), scene.lights.end(), [](const LightDesc& l) { return l.castsShadows; }));
    if (!scene.shadows.budget && casting > kMaxShadowedLights) {
        throw SceneError(file, "shadows.budget", std::to_string(casting) + " lights cast shadows, at most " +
                                                     std::to_string(kMaxShadowedLights) +
                                                     " may: set a budget of at most that, or casts_shadows false");
    }

    for (size_t i = 0; i < scene.objects.size(); ++i) {
        if (!scene.objects[i].bake.empty() && !scene.hasProbe()) {
            throw SceneError(file, "objects[" + std::to_string(i) + "].bake", "a bake is lit by a probe: add one");
        }
    }
    if (!scene.receivers.empty() && !scene.hasProbe()) throw SceneError(file, "probe", "receivers need a probe: add one");
    const auto live = [](const ProbeDesc& p) { return p.live(); };
    const size_t liveProbes = static_cast<size_t>((scene.probe && live(*scene.probe) ? 1 : 0) +
                                                  std::count_if(scene.probes.begin(), scene.probes.end(), live));
    if (liveProbes > 1) throw SceneError(file, "probes", "at most one probe may be live (a mirror ball or an input)");
    if (liveProbes == 1 && scene.lighting.errorTarget) {
        throw SceneError(file, "lighting.error_target", "a live probe's light is not known at load: set lighting.bands instead");
    }
    return scene;
}

}  // namespace

namespace {

// Follows the parser through the document, so that an error it raises names the field it was in,
// and refuses a key given twice in one object (the JSON library would keep the last silently).
class FieldTracker {
public:
    explicit FieldTracker(const std::filesystem::path& file) : file_(file) {}

    bool operator()(int, json::parse_event_t event, json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start: frames_.push_back({false, {}, 0, {}}); break;
            case json::parse_event_t::array_start: frames_.push_back({true, {}, 0, {}}); break;
            case json::parse_event_t::key: {
                Frame& top = frames_.back();
                top.key = parsed.get<std::string>();
                if (!top.keys.insert(top.key).second) {
                    throw SceneError(file_, path(), "the key '" + top.key + "' is given twice in this object");
                }
                break;
            }
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end:
                frames_.pop_back();
                elementDone();
                break;
            case json::parse_event_t::value: elementDone(); break;
        }
        return true;
    }
    std::string path() const {
        std::string out;
        for (const Frame& f : frames_) {
            if (f.array) {
                out += "[" + std::to_string(f.index) + "]";
            } else if (!f.key.empty()) {
                out += (out.empty() ? "" : ".") + f.key;
            }
        }
        return out;
    }

private:
    struct Frame {
        bool array;
        std::string key;
        size_t index;
        std::set<std::string> keys;
    };
    void elementDone() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    }
    const std::filesystem::path& file_;
    std::vector<Frame> frames_;
};

}  // namespace

SceneDesc parseScene(const std::string& text, const std::filesystem::path& file) {
    json root;
    FieldTracker tracker(file);
    try {
        root = json::parse(text, std::ref(tracker));
    } catch (const json::parse_error& e) {
        const size_t offset = std::min<size_t>(e.byte, text.size());
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
        throw SceneError(file, tracker.path(), "not valid JSON (line " + std::to_string(line) + "): " + e.what());
    } catch (const json::out_of_range& e) {
        // A number past the largest double (1e999): the library's message names neither file nor field.
        throw SceneError(file, tracker.path(), std::string("a number too large for a double (") + e.what() + ")");
    }
    return parse(root, file);
}

SceneDesc readScene(const std::filesystem::path& file) {
    std::error_code error;
    if (std::filesystem::is_directory(file, error)) throw SceneError(file, "", "is a directory, not a scene file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw SceneError(file, "", "cannot open the scene file");
    std::stringstream text;
    text << in.rdbuf();
    return parseScene(text.str(), file);
}

}  // namespace phantom::scene
