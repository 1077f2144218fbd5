// The scene file (JSON, reference in docs/scene-format.md): the camera and its calibration, the
// input, the markers that define the world, the phantoms (real objects' stand-ins), the light
// probe, the virtual objects with their bake files, and the receivers of their phantom shadows.
//
// Reading checks everything that can be checked without loading a mesh: every field's type and
// range, unknown fields (a misspelt key is an error, not a silent default), references between
// sections, and that every named file exists. Relative paths are relative to the scene file.
// Errors name the file, the field (a JSON path such as `objects[1].bake`) and what is wrong.
#pragma once

#include "engine/track/calibration.h"
#include "engine/track/tag_detector.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace phantom::scene {

class SceneError : public std::runtime_error {
public:
    SceneError(const std::filesystem::path& file, const std::string& field, const std::string& problem);
    const std::string& field() const { return field_; }

private:
    std::string field_;
};

constexpr int kSceneFormatVersion = 1;

// Every light, and every fire group, is drawn in passes of its own each frame, and each shadowed
// one adds its shadow volumes. At these bounds one 640x480 frame on lavapipe took 5.4 s (p95 5.8 s)
// on a loaded 2-core machine, inside the executor's 20 s watchdog; 2,000 lights went past it
// (docs/scene-format.md).
constexpr size_t kMaxSceneLights = 128;
constexpr size_t kMaxShadowedLights = 32;

// A placement: relative to a marker (the marker's tag frame) or to the world.
struct Placement {
    std::optional<int> marker;
    glm::dvec3 position{0.0};
    glm::dvec3 rotationAxis{0.0, 0.0, 1.0};
    double rotationDegrees = 0.0;
    double scale = 1.0;

    // parent-from-local: translate x rotate x uniform scale.
    glm::dmat4 parentFromLocal() const;
};

struct CameraDesc {
    enum class Source { File, Inline, Demo };
    Source source = Source::Demo;
    track::Calibration calibration;  // File and Inline; Demo's depends on the demo frame size
    std::filesystem::path calibrationFile;
    bool undistort = false;
    double nearPlane = 0.05;  // metres
};

struct TrackingDesc {
    track::DetectorSettings detector;
    int holdFrames = 10;  // frames the last pose is held after the markers are lost
    bool smoothing = false;
    double minCutoff = 1.0;  // One-Euro filter, Hz
    double beta = 0.05;
    double derivativeCutoff = 1.0;
};

struct MarkerDesc {
    int id = 0;
    double size = 0.0;   // edge of the black square, metres
    Placement pose;      // world-from-tag (never relative to a marker)
};

struct TracedPolygon {
    std::filesystem::path image;     // empty: `points` are already in the marker plane, metres
    std::vector<glm::dvec2> points;  // pixels in `image`, or marker-plane metres
    double subdivide = 0.0;          // longest edge after subdivision, metres (0: none)
};

// How a real object looks, for the ground truth (phantom-trace truth) alone: the renderer knows a
// real surface only through the camera's image of it.
struct SurfaceLook {
    glm::dvec3 albedo{0.6};
    std::filesystem::path texture;      // an 8-bit sRGB image laid along the world's z axis, repeated;
    glm::dvec2 textureSize{1.0, 1.0};   // the metres one copy covers along world x and y
};

struct PhantomDesc {
    std::string name;
    std::filesystem::path mesh;          // or
    std::optional<TracedPolygon> traced; // a polygon on its marker's plane
    Placement pose;
    SurfaceLook look;
};

// A probe from the live camera (docs/live-probe.md): a mirror ball whose centre is the probe's
// position, unwrapped from the camera image every `every` frames and smoothed in time.
struct MirrorBallDesc {
    double radius = 0.0;              // metres
    double exposure = 1.0;            // radiance = decoded camera value x exposure
    double rimDegrees = 80.0;         // the rim beyond this angle from the view is not read
    int every = 1;                    // frames between measurements
    double timeConstantFrames = 4.0;  // of the exponential smoothing (0: none)
    int width = 128, height = 64;     // the unwrapped lat-long probe
    double sunThreshold = 0.0;        // > 1: texels this many times the median luminance are a sun,
                                      // a directional light that casts shadows; 0: no sun
};

// A probe from a lat-long sequence (a 360 camera's frames written to files): frame n of the run
// reads the file the printf pattern gives for n, while there is one, every `every` frames.
struct ProbeInputDesc {
    std::filesystem::path pattern;    // resolved against the scene file's directory
    int every = 1;
    double timeConstantFrames = 4.0;
};

struct ProbeDesc {
    std::filesystem::path file;  // empty for a live probe
    std::optional<MirrorBallDesc> mirrorBall;
    std::optional<ProbeInputDesc> input;
    bool live() const { return mirrorBall || input; }
    Placement pose;  // world-from-probe rotation; the position is where it was taken (`probes` only)
    bool clampNonFinite = false;
    double intensity = 1.0;  // radiance scale (exposure of the probe against the camera)
    std::string layout;      // instead of the file's (latlong, angular, cube-strip, cube-cross); empty: the file's
    std::string convention;  // lat-long pixels instead of the file's (openexr, centred); empty: the file's
};

struct LightingDesc {
    std::optional<int> bands;           // force this order (at most the baked one)
    std::optional<double> errorTarget;  // else the lowest order within this error (fraction of the brightest)
};

struct ObjectDesc {
    std::string name;
    std::filesystem::path mesh;
    std::filesystem::path bake;  // phantom-bake MESH --out FILE; empty: lit by the virtual lights only
    glm::dvec3 albedo{0.8};      // the base colour, for the probe and the lights alike
    Placement pose;
};

// A virtual light. Spot and directional lights shine along their placement's +z axis.
struct LightDesc {
    enum class Type { Point, Spot, Directional };
    std::string name;
    Type type = Type::Point;
    glm::dvec3 color{1.0};
    double intensity = 1.0;  // irradiance at 1 m facing the light (point, spot); irradiance (directional)
    double range = 0.0;      // metres beyond which the light gives nothing (0: unbounded)
    double innerDegrees = 20.0, outerDegrees = 30.0;  // spot cone half-angles, inner < outer < 90
    Placement pose;
    // The virtual flashlight: the light's pose follows this tag, tracked every frame (it is not one
    // of the world's markers); `pose` is then relative to the tag.
    std::optional<int> trackedMarker;
    double trackedMarkerSize = 0.0;
    bool castsShadows = true;
};

struct CompositingDesc {
    enum class Mode { Brighten, DarkenRestore };
    Mode mode = Mode::Brighten;
    double darken = 0.5;  // F of darken/restore, in [0, 1]
    glm::dvec3 ambient{0.0};  // irradiance / pi added to virtual objects without a probe
};

struct ShadowsDesc {
    enum class Volumes { Auto, ZPass, ZFail };
    std::optional<int> budget;  // at most this many shadow-casting lights (the largest contributions)
    Volumes volumes = Volumes::Auto;
    bool phantomsCast = true;   // phantoms' volumes too: real shadows on virtual objects
};

struct FireDesc {
    std::string name;
    Placement pose;  // the emitter's centre; flames rise along the placement's +z
    double radius = 0.05;
    int particles = 4096;
    int groups = 16;  // point lights the particles are grouped into (speed against accuracy)
    int seed = 1;
    double power = 1.0;
};

struct ReceiverDesc {
    std::string phantom;         // a phantom's name
    std::filesystem::path bake;  // phantom-bake OBJECT --receiver PHANTOM_MESH --out FILE
};

// The synthetic real world's camera and sensor (phantom-trace truth). The camera orbits `center`
// at `radius` from it and `height` above it (world z is up), starting `startDegrees` from world +x
// and turning `degreesPerFrame` each frame, always looking at `center`.
struct TruthDesc {
    glm::dvec3 center{0.0};
    double radius = 0.6, height = 0.5;
    double startDegrees = 0.0, degreesPerFrame = 1.0;
    int bounces = 3;     // diffuse bounces of the path tracer
    double noise = 0.0;  // the captured frames' sensor noise: standard deviation in 8-bit levels
    double blur = 0.0;   // the captured frames' Gaussian blur: standard deviation in pixels
};

struct SceneDesc {
    std::filesystem::path file;
    std::string input = "demo";  // capture source; phantom-hmd --input overrides it
    CameraDesc camera;
    TrackingDesc tracking;
    std::vector<MarkerDesc> markers;
    std::vector<PhantomDesc> phantoms;
    std::optional<ProbeDesc> probe;  // one probe for the whole scene, or
    std::vector<ProbeDesc> probes;   // several, each at its position, blended per object (scene-format.md)
    LightingDesc lighting;
    std::vector<ObjectDesc> objects;
    std::vector<ReceiverDesc> receivers;
    std::vector<LightDesc> lights;
    CompositingDesc compositing;
    ShadowsDesc shadows;
    std::vector<FireDesc> fires;
    std::optional<TruthDesc> truth;

    bool hasProbe() const { return probe || !probes.empty(); }
    const MarkerDesc* marker(int id) const;
    const PhantomDesc* phantom(const std::string& name) const;
    // world-from-local of a placement, through its marker's world pose when it has one.
    glm::dmat4 worldFromLocal(const Placement& placement) const;
};

// Throws SceneError.
SceneDesc readScene(const std::filesystem::path& file);
SceneDesc parseScene(const std::string& text, const std::filesystem::path& file);

}  // namespace phantom::scene
