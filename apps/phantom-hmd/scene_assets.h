// Everything a scene file names, loaded and checked on the CPU before any GPU work: the
// calibration for the input's frame size, the marker map, the phantom meshes (loaded or traced),
// the probe's SH lighting turned into each object's and receiver's own frame, the bake files
// checked against their meshes, and the lighting order the scene asks for.
#pragma once

#include "engine/bake/transfer_file.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_file.h"
#include "engine/sh/probe.h"
#include "engine/track/marker_map.h"
#include "engine/track/tracker.h"

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <string>
#include <vector>

namespace phantom::apps {

struct ScenePhantom {
    std::string name;
    scene::Mesh mesh;
    glm::dmat4 worldFromModel{1.0};
};

struct SceneObject {
    std::string name;
    scene::Mesh mesh;
    bake::BakeFile bake;
    glm::dmat4 worldFromModel{1.0};
    glm::dvec3 albedo{0.8};
    sh::ShRgb lighting;  // the probe in the object's model frame, the frame its transfer was baked in
};

struct SceneReceiver {
    size_t phantom = 0;  // index into SceneAssets::phantoms
    bake::BakeFile bake;
    sh::ShRgb lighting;  // the probe in the phantom's model frame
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
    int bands = 0;       // the SH order drawn (0 without a probe)
    int bakedBands = 0;  // the lowest baked order over objects and receivers
    std::string orderChoice;  // how `bands` was chosen, for the start-up report
};

// Throws SceneError naming the field whose file failed to load or did not match.
SceneAssets loadSceneAssets(const scene::SceneDesc& scene, cv::Size frameSize);

// SH lighting as the GPU reads it: rgb in a vec4 per coefficient.
std::vector<glm::vec4> lightingForGpu(const sh::ShRgb& lighting);

}  // namespace phantom::apps
