// Scene files: a full scene over the real files in tests/data reads into what it says, placements
// compose as rigid transforms (checked against OpenCV's Rodrigues), and every kind of mistake is
// an error that names the file and the field.
#include "engine/scene/scene_file.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <glm/vec4.hpp>

#include <fstream>
#include <numbers>

namespace phantom::scene {
namespace {

const std::filesystem::path kData = PHANTOM_TEST_DATA;

std::string fullScene() {
    const std::string data = kData.string();
    return R"({
  "version": 1,
  "input": "demo",
  "camera": {"calibration": ")" + data + R"(/calib/left_intrinsics.yml", "undistort": true, "near": 0.02},
  "tracking": {"decimate": 1.5, "sigma": 0.4, "refine_edges": false, "sharpening": 0.3, "threads": 2,
               "hold_frames": 7, "smoothing": {"min_cutoff": 2.0, "beta": 0.1}},
  "markers": {"family": "tag36h11", "tags": [
    {"id": 0, "size": 0.16},
    {"id": 3, "size": 0.08, "position": [0.5, 0, 0], "rotation": {"axis": [0, 0, 1], "degrees": 90}}]},
  "phantoms": [
    {"name": "table", "traced": {"points": [[-0.3, -0.3], [0.3, -0.3], [0.3, 0.3], [-0.3, 0.3]], "subdivide": 0.05},
     "marker": 0},
    {"name": "teapot", "mesh": ")" + data + R"(/meshes/utah_teapot.obj", "marker": 3, "scale": 0.02}],
  "probe": {"file": ")" + data + R"(/hdr/probulator_uffizi.hdr", "rotation": {"axis": [1, 0, 0], "degrees": -90},
            "clamp_non_finite": true, "intensity": 0.5},
  "lighting": {"error_target": 0.01},
  "objects": [{"name": "bunny", "mesh": ")" + data + R"(/meshes/probulator_bunny.obj",
               "bake": ")" + data + R"(/meshes/probulator_bunny.obj", "albedo": [0.7, 0.6, 0.5],
               "marker": 3, "position": [0, 0, 0.1], "rotation": {"axis": [0, 1, 1], "degrees": 30}, "scale": 2}],
  "receivers": [{"phantom": "table", "bake": ")" + data + R"(/meshes/probulator_bunny.obj"}]
})";
}

TEST(SceneFile, FullSceneReadsWhatItSays) {
    const SceneDesc scene = parseScene(fullScene(), "/tmp/full.json");
    EXPECT_EQ(scene.input, "demo");
    EXPECT_EQ(scene.camera.source, CameraDesc::Source::File);
    EXPECT_NEAR(scene.camera.calibration.fx(), 535.9, 0.1);  // left_intrinsics.yml
    EXPECT_TRUE(scene.camera.undistort);
    EXPECT_DOUBLE_EQ(scene.camera.nearPlane, 0.02);
    EXPECT_FLOAT_EQ(scene.tracking.detector.decimate, 1.5f);
    EXPECT_FALSE(scene.tracking.detector.refineEdges);
    EXPECT_EQ(scene.tracking.detector.threads, 2);
    EXPECT_EQ(scene.tracking.holdFrames, 7);
    EXPECT_TRUE(scene.tracking.smoothing);
    EXPECT_DOUBLE_EQ(scene.tracking.minCutoff, 2.0);
    ASSERT_EQ(scene.markers.size(), 2u);
    EXPECT_DOUBLE_EQ(scene.marker(3)->size, 0.08);
    ASSERT_EQ(scene.phantoms.size(), 2u);
    ASSERT_TRUE(scene.phantom("table")->traced);
    EXPECT_EQ(scene.phantom("table")->traced->points.size(), 4u);
    EXPECT_TRUE(scene.phantom("table")->traced->image.empty());
    EXPECT_EQ(scene.phantom("teapot")->mesh.filename(), "utah_teapot.obj");
    ASSERT_TRUE(scene.probe);
    EXPECT_TRUE(scene.probe->clampNonFinite);
    EXPECT_DOUBLE_EQ(scene.probe->intensity, 0.5);
    EXPECT_EQ(scene.lighting.errorTarget, 0.01);
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].albedo, glm::dvec3(0.7, 0.6, 0.5));
    ASSERT_EQ(scene.receivers.size(), 1u);
    EXPECT_EQ(scene.receivers[0].phantom, "table");
}

// world-from-object = world-from-marker x marker-from-object, each translate x rotate x scale,
// against the same composition built from OpenCV's Rodrigues formula.
TEST(SceneFile, PlacementsComposeThroughTheirMarker) {
    const SceneDesc scene = parseScene(fullScene(), "/tmp/full.json");
    const glm::dmat4 m = scene.worldFromLocal(scene.objects[0].pose);
    auto rodrigues = [](cv::Vec3d axis, double degrees) {
        cv::Matx33d r;
        cv::Rodrigues(cv::normalize(axis) * (degrees * std::numbers::pi / 180), r);
        return r;
    };
    const cv::Matx33d markerRotation = rodrigues({0, 0, 1}, 90), objectRotation = rodrigues({0, 1, 1}, 30);
    const cv::Vec3d local(0.01, -0.02, 0.03);
    const cv::Vec3d expected = markerRotation * (objectRotation * (2.0 * local) + cv::Vec3d(0, 0, 0.1)) + cv::Vec3d(0.5, 0, 0);
    const glm::dvec4 got = m * glm::dvec4(local[0], local[1], local[2], 1.0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], expected[i], 1e-12);
}

TEST(SceneFile, DefaultsForAMinimalScene) {
    const SceneDesc scene = parseScene(R"({"version": 1})", "/tmp/min.json");
    EXPECT_EQ(scene.input, "demo");
    EXPECT_EQ(scene.camera.source, CameraDesc::Source::Demo);
    EXPECT_FALSE(scene.probe);
    EXPECT_EQ(scene.tracking.detector.family, "tag36h11");
}

void expectError(const std::string& text, const std::string& field, const std::string& words) {
    try {
        parseScene(text, "/tmp/bad.json");
        ADD_FAILURE() << "no error for field " << field;
    } catch (const SceneError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        const std::string message = e.what();
        EXPECT_NE(message.find("/tmp/bad.json"), std::string::npos) << message;
        EXPECT_NE(message.find(words), std::string::npos) << message;
    }
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

TEST(SceneFile, ErrorsNameTheFileAndTheField) {
    const std::string full = fullScene();
    expectError("{\"version\": 1,\n \"input\": }", "input", "line 2");
    expectError("{\"version\": 1, \"camera\": {\"near\": 1e999}}", "camera.near", "too large for a double");
    expectError("{\"version\": 1, \"markers\": {\"tags\": [{\"id\": 0}, {\"id\": 1, \"id\": 2}]}}", "markers.tags[1].id",
                "given twice");
    expectError(replaced(full, "{\"id\": 0, \"size\": 0.16}", "{\"id\": 0, \"size\": 1e308}"), "markers.tags[0].size",
                "at most 10");
    expectError(R"({"input": "demo"})", "version", "missing");
    expectError(R"({"version": 2})", "version", "version 2");
    expectError(R"({"version": 1, "imput": "demo"})", "imput", "unknown field");
    expectError(replaced(full, "\"decimate\": 1.5", "\"decimate\": \"fast\""), "tracking.decimate", "expected a number");
    expectError(replaced(full, "\"decimate\": 1.5", "\"decimate\": 0.5"), "tracking.decimate", "[1, 16]");
    expectError(replaced(full, "\"threads\": 2", "\"threads\": 2.5"), "tracking.threads", "integer");
    expectError(replaced(full, "\"min_cutoff\": 2.0", "\"min_cutof\": 2.0"), "tracking.smoothing.min_cutof", "unknown");
    expectError(replaced(full, "{\"id\": 3, \"size\": 0.08", "{\"id\": 0, \"size\": 0.08"), "markers.tags[1].id", "twice");
    expectError(replaced(full, "{\"id\": 0, \"size\": 0.16}", "{\"id\": 0, \"size\": -1}"), "markers.tags[0].size",
                "greater than 0");
    expectError(replaced(full, "\"marker\": 3, \"scale\": 0.02", "\"marker\": 9"), "phantoms[1].marker", "no marker with id 9");
    expectError(replaced(full, "utah_teapot.obj", "missing.obj"), "phantoms[1].mesh", "does not exist");
    expectError(replaced(full, "\"name\": \"teapot\", \"mesh\"", "\"name\": \"table\", \"mesh\""), "phantoms[1].name",
                "used twice");
    expectError(replaced(full, "[[-0.3, -0.3], [0.3, -0.3], [0.3, 0.3],", "[[-0.3, -0.3],"), "phantoms[0].traced.points",
                "at least 3");
    expectError(replaced(full, "[0.3, 0.3], [-0.3, 0.3]]", "[0.3, 0.3], [-0.3]]"), "phantoms[0].traced.points[3]", "[x, y]");
    expectError(replaced(full, "\"albedo\": [0.7, 0.6, 0.5]", "\"albedo\": [0.7, 0.6]"), "objects[0].albedo", "3 numbers");
    expectError(replaced(full, "\"albedo\": [0.7, 0.6, 0.5]", "\"albedo\": [0.7, 1.6, 0.5]"), "objects[0].albedo", "[0, 1]");
    expectError(replaced(full, "\"phantom\": \"table\"", "\"phantom\": \"chair\""), "receivers[0].phantom", "chair");
    expectError(replaced(full, "\"axis\": [0, 1, 1]", "\"axis\": [0, 0, 0]"), "objects[0].rotation.axis", "zero vector");
    expectError(replaced(full, "\"error_target\": 0.01", "\"error_target\": 0.01, \"bands\": 3"), "lighting.error_target",
                "not both");
}

// `probes`: each at its position, with a layout or lat-long convention instead of the file's.
std::string withProbes(const std::string& probes) {
    std::string text = fullScene();
    const size_t begin = text.find("\"probe\":"), end = text.find("\"lighting\"");
    return text.replace(begin, end - begin, "\"probes\": [" + probes + "],\n  ");
}

TEST(SceneFile, SeveralProbesArePlacedAndTheirConventionsChecked) {
    const std::string uffizi = "\"file\": \"" + kData.string() + "/hdr/probulator_uffizi.hdr\"";
    const SceneDesc scene = parseScene(withProbes("{" + uffizi + ", \"position\": [0, 1, 0], \"convention\": \"openexr\"}, {" +
                                                  uffizi + ", \"position\": [2, 1, 0], \"layout\": \"latlong\"}"),
                                       "/tmp/probes.json");
    EXPECT_FALSE(scene.probe);
    EXPECT_TRUE(scene.hasProbe());
    ASSERT_EQ(scene.probes.size(), 2u);
    EXPECT_EQ(scene.probes[0].pose.position, glm::dvec3(0, 1, 0));
    EXPECT_EQ(scene.probes[0].convention, "openexr");
    EXPECT_EQ(scene.probes[1].pose.position, glm::dvec3(2, 1, 0));
    EXPECT_EQ(scene.probes[1].layout, "latlong");
    EXPECT_TRUE(scene.probes[1].convention.empty());
    expectError(withProbes("{" + uffizi + "}"), "probes[0].position", "position it was taken at");
    expectError(withProbes("{" + uffizi + ", \"position\": [0, 0, 0], \"convention\": \"center\"}"), "probes[0].convention",
                "openexr or centred");
    expectError(withProbes("{" + uffizi + ", \"position\": [0, 0, 0], \"layout\": \"cube\"}"), "probes[0].layout",
                "cube-strip");
    expectError(withProbes(""), "probes", "at least one");
    std::string both = fullScene();
    both.insert(both.find("\"lighting\""), "\"probes\": [{" + uffizi + ", \"position\": [0, 0, 0]}],\n  ");
    expectError(both, "probes", "not both");
}

TEST(SceneFile, ObjectsNeedAProbeAndCalibrationsAreChecked) {
    const std::string full = fullScene();
    const size_t probeStart = full.find("\"probe\"");
    const size_t probeEnd = full.find("\"lighting\"");
    expectError(full.substr(0, probeStart) + full.substr(probeEnd), "objects[0].bake", "lit by a probe");

    const std::filesystem::path broken = std::filesystem::temp_directory_path() / "phantom_scene_broken_calib.yml";
    std::ofstream(broken) << "%YAML:1.0\n---\nimage_width: 640\n";
    expectError(replaced(full, (kData / "calib" / "left_intrinsics.yml").string(), broken.string()), "camera.calibration",
                "camera_matrix");
    std::filesystem::remove(broken);
    expectError(replaced(full, "\"calibration\": \"" + (kData / "calib" / "left_intrinsics.yml").string() + "\"",
                         "\"intrinsics\": {\"fx\": 500, \"fy\": 500, \"cx\": 320, \"cy\": 240, \"width\": 640, "
                         "\"height\": 480, \"distortion\": [0.1, 0.2, 0.3]}"),
                "camera.intrinsics.distortion", "3");
}

std::string lightsScene(const std::string& lights, const std::string& rest = "") {
    return R"({"version": 1, "markers": {"tags": [{"id": 0, "size": 0.16}]}, "lights": [)" + lights + "]" + rest + "}";
}

TEST(SceneFile, LightsCompositingShadowsAndFire) {
    const SceneDesc scene = parseScene(lightsScene(R"(
        {"name": "lamp", "type": "point", "color": [1, 0.9, 0.8], "intensity": 2, "range": 3, "position": [0, 0, 1]},
        {"name": "flashlight", "type": "spot", "inner_degrees": 10, "outer_degrees": 20, "tracked_marker": {"id": 7, "size": 0.05}},
        {"name": "sun", "type": "directional", "rotation": {"axis": [1, 0, 0], "degrees": 180}, "casts_shadows": false})",
                                                   R"(, "compositing": {"mode": "darken_restore", "darken": 0.05, "ambient": [0.1, 0.1, 0.1]},
      "shadows": {"budget": 1, "volumes": "z-fail", "phantoms_cast": false},
      "fire": [{"name": "campfire", "marker": 0, "radius": 0.04, "particles": 2048, "groups": 8, "seed": 3}])"),
                                       "/tmp/lights.json");
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].type, LightDesc::Type::Point);
    EXPECT_DOUBLE_EQ(scene.lights[0].range, 3.0);
    EXPECT_EQ(scene.lights[1].type, LightDesc::Type::Spot);
    EXPECT_EQ(scene.lights[1].trackedMarker, 7);
    EXPECT_DOUBLE_EQ(scene.lights[1].trackedMarkerSize, 0.05);
    EXPECT_FALSE(scene.lights[2].castsShadows);
    EXPECT_EQ(scene.compositing.mode, CompositingDesc::Mode::DarkenRestore);
    EXPECT_DOUBLE_EQ(scene.compositing.darken, 0.05);
    EXPECT_EQ(scene.shadows.budget, 1);
    EXPECT_EQ(scene.shadows.volumes, ShadowsDesc::Volumes::ZFail);
    EXPECT_FALSE(scene.shadows.phantomsCast);
    ASSERT_EQ(scene.fires.size(), 1u);
    EXPECT_EQ(scene.fires[0].groups, 8);
    EXPECT_EQ(scene.fires[0].seed, 3);

    expectError(lightsScene(R"({"name": "a", "type": "torch"})"), "lights[0].type", "torch");
    expectError(lightsScene(R"({"name": "a", "type": "spot", "inner_degrees": 30, "outer_degrees": 20})"), "lights[0].outer_degrees",
                "inner_degrees < outer_degrees");
    expectError(lightsScene(R"({"name": "a", "type": "point", "range": -1})"), "lights[0].range", "negative");
    expectError(lightsScene(R"({"name": "a", "type": "directional", "range": 2})"), "lights[0].range", "no range");
    expectError(lightsScene(R"({"name": "a", "type": "spot", "tracked_marker": {"id": 0, "size": 0.1}})"),
                "lights[0].tracked_marker.id", "world's markers");
    expectError(lightsScene(R"({"name": "a", "type": "point"}, {"name": "a", "type": "point"})"), "lights[1].name", "twice");
    expectError(lightsScene("", R"(, "compositing": {"mode": "darken_restore", "darken": 1.5})"), "compositing.darken", "[0, 1]");
    expectError(lightsScene("", R"(, "compositing": {"mode": "multiply"})"), "compositing.mode", "multiply");
    expectError(lightsScene("", R"(, "shadows": {"volumes": "zpass"})"), "shadows.volumes", "zpass");
    expectError(lightsScene("", R"(, "fire": [{"name": "f", "particles": 8, "groups": 9}])"), "fire[0].groups", "more groups");
}

TEST(SceneFile, RelativePathsAreRelativeToTheSceneFile) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "phantom_scene_relative";
    std::filesystem::create_directories(dir / "meshes");
    std::filesystem::copy_file(kData / "meshes" / "stanford_bun_zipper_res4.ply", dir / "meshes" / "bun.ply",
                               std::filesystem::copy_options::overwrite_existing);
    std::ofstream(dir / "scene.json") << R"({"version": 1, "markers": {"tags": [{"id": 1, "size": 0.1}]},
        "phantoms": [{"name": "bun", "mesh": "meshes/bun.ply", "marker": 1}]})";
    const SceneDesc scene = readScene(dir / "scene.json");
    EXPECT_EQ(scene.phantoms[0].mesh, dir / "meshes" / "bun.ply");
    std::filesystem::remove_all(dir);
    EXPECT_THROW(readScene(dir / "scene.json"), SceneError);
}

// The synthetic real world's additions (phantom-trace truth): a real object's look and the camera path.
TEST(SceneFile, TheTruthsLookAndCameraPathAreReadAndChecked) {
    const std::string data = kData.string();
    const std::string scene = R"({"version": 1,
  "phantoms": [{"name": "teapot", "mesh": ")" + data + R"(/meshes/utah_teapot.obj", "albedo": [0.5, 0.4, 0.3],
                "texture": {"file": ")" + data + R"(/calib/left01.jpg", "size": [0.2, 0.1]}}],
  "truth": {"camera_path": {"center": [0, 0, 0.1], "radius": 0.4, "height": 0.3, "start_degrees": 10,
                            "degrees_per_frame": 2}, "bounces": 5, "noise": 1.5, "blur": 0.5}})";
    const SceneDesc read = parseScene(scene, "/tmp/truth.json");
    EXPECT_EQ(read.phantoms[0].look.albedo, glm::dvec3(0.5, 0.4, 0.3));
    EXPECT_EQ(read.phantoms[0].look.texture, kData / "calib" / "left01.jpg");
    EXPECT_EQ(read.phantoms[0].look.textureSize, glm::dvec2(0.2, 0.1));
    ASSERT_TRUE(read.truth);
    EXPECT_EQ(read.truth->center, glm::dvec3(0, 0, 0.1));
    EXPECT_EQ(read.truth->radius, 0.4);
    EXPECT_EQ(read.truth->height, 0.3);
    EXPECT_EQ(read.truth->startDegrees, 10);
    EXPECT_EQ(read.truth->degreesPerFrame, 2);
    EXPECT_EQ(read.truth->bounces, 5);
    EXPECT_EQ(read.truth->noise, 1.5);
    EXPECT_EQ(read.truth->blur, 0.5);
    EXPECT_FALSE(parseScene(R"({"version": 1})", "/tmp/min.json").truth);

    expectError(replaced(scene, "\"albedo\": [0.5, 0.4, 0.3]", "\"albedo\": [0.5, 1.4, 0.3]"), "phantoms[0].albedo", "[0, 1]");
    expectError(replaced(scene, "\"size\": [0.2, 0.1]", "\"size\": [0.2, 0]"), "phantoms[0].texture.size[1]", "(0, ");
    expectError(replaced(scene, "left01.jpg", "none.jpg"), "phantoms[0].texture.file", "does not exist");
    expectError(replaced(scene, "\"radius\": 0.4", "\"radius\": 0"), "truth.camera_path.radius", "greater than 0");
    expectError(replaced(scene, "\"bounces\": 5", "\"bounces\": 65"), "truth.bounces", "[0, 64]");
    expectError(replaced(scene, "\"noise\": 1.5", "\"noise\": -1"), "truth.noise", "[0, 255]");
    expectError(replaced(scene, "\"blur\": 0.5", "\"blurr\": 0.5"), "truth.blurr", "unknown field");
}

}  // namespace
}  // namespace phantom::scene
