// Everything a scene file names, loaded and checked on the CPU before any GPU work: the
// calibration for the input's frame size, the marker map, the phantom meshes (loaded or traced),
// the probe's SH lighting turned into each object's and receiver's own frame, the bake files
// checked against their meshes, and the lighting order the scene asks for.
#pragma once

#include "engine/bake/transfer_file.h"
#include "engine/scene/mesh.h"
#include "engine/scene/shadow_caster.h"
#include "engine/scene/scene_file.h"
#include "engine/sh/live_placement.h"
#include "engine/sh/probe.h"
#include "engine/sh/probe_io.h"
#include "engine/track/marker_map.h"
#include "engine/track/tracker.h"
#include "passes/fire_params.h"
#include "passes/light_types.h"
#include "passes/mirror_ball_unwrap.h"
#include "passes/real_composite.h"
#include "passes/shadow_volume_choice.h"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <string>
#include <vector>

namespace phantom::apps {

struct ScenePhantom {
    std::string name;
    scene::Mesh mesh;
    glm::dmat4 worldFromModel{1.0};
    std::optional<scene::ShadowCaster> caster;  // when the scene's lights need it; none: casts nothing
};

struct SceneObject {
    std::string name;
    scene::Mesh mesh;
    std::optional<bake::BakeFile> bake;  // lit by the probe through its transfer
    glm::dmat4 worldFromModel{1.0};
    glm::dvec3 albedo{0.8};
    sh::ShRgb lighting;  // the probe in the object's model frame, the frame its transfer was baked in
    std::optional<sh::LiveShare> live;  // with a live probe: its share (lighting is then the file probes')
    std::optional<scene::ShadowCaster> caster;
};

struct SceneLight {
    std::string name;
    passes::GpuLight unplaced;  // colour, range, cone and type; placeLight gives it a pose
    glm::dmat4 parentFromLight{1.0};  // the parent: the world, or the tracked marker's tag
    std::optional<int> trackedMarker;
    double trackedMarkerSize = 0;
    bool castsShadows = true;
};

struct SceneFire {
    std::string name;
    passes::FireParams params;  // in the fire's own frame: emitter at the origin, flames up +y
    uint32_t groups = 16;
    glm::dmat4 worldFromFire{1.0};
};

struct SceneReceiver {
    size_t phantom = 0;  // index into SceneAssets::phantoms
    bake::BakeFile bake;
    sh::ShRgb lighting;  // the probe in the phantom's model frame
    std::optional<sh::LiveShare> live;
};

// A probe measured live (docs/live-probe.md): a mirror ball in the camera image, or a lat-long
// sequence read frame by frame.
struct SceneLiveProbe {
    std::optional<passes::MirrorBall> ball;
    std::filesystem::path inputPattern;  // printf pattern of the sequence's files (no ball)
    sh::ProbeLoadOptions inputOptions;   // how its files are read
    double inputIntensity = 1.0;         // radiance scale of its files
    sh::LatLongPixels pixels = sh::LatLongPixels::Centred;  // of the lat-long the projection reads
    uint32_t width = 0, height = 0;      // of that lat-long
    glm::dvec3 position{0.0};            // where it is taken (the ball's centre), world
    glm::dmat3 worldFromProbe{1.0};
    uint32_t every = 1;               // frames between measurements
    double timeConstantFrames = 4.0;  // of the smoothing
    double sunThreshold = 0.0;        // > 1: the probe's sun is extracted (sh::extractSun)
    std::optional<size_t> sunLight;   // then: the directional light it becomes, in SceneAssets::lights
};

struct SceneAssets {
    track::Calibration calibration;
    std::vector<track::MappedTag> markers;  // a valid track::MarkerMap
    track::TrackerSettings tracker;
    bool undistort = false;
    double nearPlane = 0.05;
    std::vector<ScenePhantom> phantoms;
    std::vector<SceneObject> objects;
    std::vector<SceneReceiver> receivers;
    std::optional<SceneLiveProbe> liveProbe;
    std::vector<SceneLight> lights;
    std::vector<SceneFire> fires;
    passes::RealCompositeMode compositing;
    glm::vec3 objectAmbient{0.0f};
    std::optional<size_t> shadowBudget;
    std::optional<passes::StencilMode> forcedVolumes;
    bool lit() const { return !lights.empty() || !fires.empty(); }
    int bands = 0;       // the SH order drawn (0 without a probe)
    int bakedBands = 0;  // the lowest baked order over objects and receivers
    std::string orderChoice;  // how `bands` was chosen, for the start-up report
};

// Throws SceneError naming the field whose file failed to load or did not match.
SceneAssets loadSceneAssets(const scene::SceneDesc& scene, cv::Size frameSize);

// File `frame` of a probe sequence: the printf pattern with the frame number.
std::filesystem::path sequenceFrame(const std::filesystem::path& pattern, uint64_t frame);

// A light record placed by parent-from-light: position at its origin, shining along its +z.
passes::GpuLight placeLight(const passes::GpuLight& unplaced, const glm::dmat4& parentFromLight);

// SH lighting as the GPU reads it: rgb in a vec4 per coefficient.
std::vector<glm::vec4> lightingForGpu(const sh::ShRgb& lighting);

}  // namespace phantom::apps
