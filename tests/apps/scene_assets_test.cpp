// Loading a scene's assets: a phantom traced in a real photo lands on its marker's square, the
// probe's lighting reaches each object in the object's own frame, and bad bakes or orders are
// errors naming the field.
#include "apps/phantom-hmd/scene_assets.h"
#include "engine/bake/transfer_bake.h"
#include "engine/sh/probe_io.h"
#include "engine/track/tag_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <fstream>

namespace phantom::apps {
namespace {

namespace fs = std::filesystem;
const fs::path kData = PHANTOM_TEST_DATA;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("phantom-assets-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Duckietown's photo (MANIFEST: K, no distortion, 0.065 m tags): tracing exactly the detected
// corners of a tag must give the tag's own square, +-0.0325 m in its frame.
TEST(SceneAssets, APolygonTracedInARealPhotoLandsOnTheMarkersSquare) {
    const fs::path photo = kData / "apriltag" / "duckietown" / "test_image_multiple_01.png";
    const cv::Mat gray = cv::imread(photo.string(), cv::IMREAD_GRAYSCALE);
    const std::vector<track::TagDetection> found = track::TagDetector({}).detect(gray);
    ASSERT_FALSE(found.empty());
    const track::TagDetection& tag = found.front();
    std::string points;
    for (const cv::Point2d& c : tag.corners) points += (points.empty() ? "[" : ", [") + std::to_string(c.x) + ", " + std::to_string(c.y) + "]";
    const std::string text = R"({"version": 1,
      "camera": {"intrinsics": {"fx": 338.5633, "fy": 338.9393, "cx": 336.4550, "cy": 230.4870, "width": 640, "height": 480}},
      "markers": {"tags": [{"id": )" + std::to_string(tag.id) + R"(, "size": 0.065}]},
      "phantoms": [{"name": "sign", "marker": )" + std::to_string(tag.id) + R"(,
                    "traced": {"image": ")" + photo.string() + R"(", "points": [)" + points + R"(]}}]})";
    const SceneAssets assets = loadSceneAssets(scene::parseScene(text, "/tmp/traced.json"), {640, 480});
    ASSERT_EQ(assets.phantoms.size(), 1u);
    const scene::Mesh& mesh = assets.phantoms[0].mesh;
    ASSERT_EQ(mesh.positions.size(), 4u);
    const std::array<cv::Point3d, 4> expected = track::tagCorners(0.065);
    double worst = 0;
    for (size_t i = 0; i < 4; ++i) {
        worst = std::max({worst, std::abs(mesh.positions[i].x - expected[i].x), std::abs(mesh.positions[i].y - expected[i].y),
                          std::abs(double(mesh.positions[i].z))});
    }
    EXPECT_LT(worst, 0.002) << "metres off the printed square";
}

struct BakedBunny {
    fs::path dir;
    std::string sceneText;
};

// A scene with the res-4 bunny as object (baked here at 3 bands) over a probe.
BakedBunny bakedBunny(const std::string& name, const std::string& objectPlacement, const std::string& probePlacement) {
    BakedBunny b{scratch(name), {}};
    const fs::path mesh = kData / "meshes" / "stanford_bun_zipper_res4.ply";
    const scene::Mesh bunny = scene::loadMesh(mesh);
    bake::BakeOptions options;
    options.order = 3;
    options.samples = 16;
    bake::BakeFile file;
    file.header.order = 3;
    file.header.meshVertices = file.header.vertexCount = bunny.positions.size();
    file.header.meshHash = scene::geometryHash(bunny);
    file.header.floatsPerVertex = 9;
    file.payload = bake::bakeTransfer(bunny, {&bunny}, options, 0, bunny.positions.size());
    bake::writeBakeFile(b.dir / "bunny.bake", file);
    b.sceneText = R"({"version": 1, "camera": {"calibration": "demo"}, "markers": {"tags": [{"id": 0, "size": 0.16}]},
      "probe": {"file": ")" + (kData / "hdr" / "probulator_uffizi.hdr").string() + R"(")" + probePlacement + R"(},
      "objects": [{"name": "bunny", "mesh": ")" + mesh.string() + R"(", "bake": "bunny.bake")" + objectPlacement + R"(}]})";
    return b;
}

std::string replacedName(std::string object, const std::string& name) {
    return object.replace(object.find("\"bunny\""), 7, "\"" + name + "\"");
}

// The object's lighting in its own frame at d equals the probe's at P^T R d (R: world-from-model,
// P: world-from-probe), checked by evaluating both SH expansions.
TEST(SceneAssets, LightingReachesEachObjectInItsOwnFrame) {
    const BakedBunny b = bakedBunny("rotation", R"(, "marker": 0, "rotation": {"axis": [0, 0, 1], "degrees": 70})",
                                    R"(, "rotation": {"axis": [1, 0, 0], "degrees": 90})");
    const SceneAssets assets = loadSceneAssets(scene::parseScene(b.sceneText, b.dir / "scene.json"), {640, 480});
    const sh::ShRgb probe = sh::project(sh::loadProbe(kData / "hdr" / "probulator_uffizi.hdr"), 3);
    const glm::dmat3 r(glm::rotate(glm::dmat4(1.0), glm::radians(70.0), glm::dvec3(0, 0, 1)));
    const glm::dmat3 p(glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(1, 0, 0)));
    for (const glm::dvec3& d : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::normalize(glm::dvec3(0.3, -0.8, 0.5))}) {
        const glm::dvec3 got = sh::evaluate(assets.objects[0].lighting, d);
        const glm::dvec3 want = sh::evaluate(probe, glm::transpose(p) * (r * d));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-6 * (1 + std::abs(want[c])));
    }
    EXPECT_EQ(assets.bands, 3);
}

// Two probes, Uffizi at the origin and Kerner 2 m along +x: a bunny at each probe gets that probe's
// light, one halfway the mean of both (inverse-distance weights, probe_blend.h); coincident probes
// light a bunny between them with their mean. The probes are projected here, independently.
TEST(SceneAssets, EachObjectIsLitByTheProbesBlendedAtItsPosition) {
    BakedBunny b = bakedBunny("two-probes", "", "");
    const fs::path uffizi = kData / "hdr" / "probulator_uffizi.hdr", kerner = kData / "hdr" / "openexr_KernerEnvLatLong.exr";
    const sh::ShRgb u = sh::project(sh::loadProbe(uffizi), 3), k = sh::project(sh::loadProbe(kerner), 3);
    auto sceneWith = [&](double kernerX) {
        std::string text = b.sceneText;
        const size_t begin = text.find("\"probe\":"), end = text.find("\"objects\"");
        text.replace(begin, end - begin,
                     "\"probes\": [{\"file\": \"" + uffizi.string() + "\", \"position\": [0, 0, 0]}, {\"file\": \"" +
                         kerner.string() + "\", \"position\": [" + std::to_string(kernerX) + ", 0, 0]}],\n      ");
        const size_t object = text.find("{\"name\": \"bunny\"");
        const std::string bunny = text.substr(object, text.find('}', object) - object);
        text.replace(object, bunny.size() + 1,
                     bunny + ", \"position\": [0, 0, 0]}, " + replacedName(bunny, "atKerner") + ", \"position\": [" +
                         std::to_string(kernerX) + ", 0, 0]}, " + replacedName(bunny, "halfway") + ", \"position\": [" +
                         std::to_string(kernerX / 2) + ", 0, 0]}");
        return loadSceneAssets(scene::parseScene(text, b.dir / "scene.json"), {640, 480});
    };
    const SceneAssets apart = sceneWith(2.0);
    ASSERT_EQ(apart.objects.size(), 3u);
    const double l00 = u.coefficients[0].y;
    for (size_t c = 0; c < u.coefficients.size(); ++c) {
        for (int ch = 0; ch < 3; ++ch) {
            EXPECT_NEAR(apart.objects[0].lighting.coefficients[c][ch], u.coefficients[c][ch], 1e-9 * l00);
            EXPECT_NEAR(apart.objects[1].lighting.coefficients[c][ch], k.coefficients[c][ch], 1e-9 * l00);
            const double mean = 0.5 * (u.coefficients[c][ch] + k.coefficients[c][ch]);
            EXPECT_NEAR(apart.objects[2].lighting.coefficients[c][ch], mean, 1e-9 * l00);
        }
    }
    const SceneAssets together = sceneWith(0.0);
    for (const SceneObject& object : together.objects) {
        for (size_t c = 0; c < u.coefficients.size(); ++c) {
            for (int ch = 0; ch < 3; ++ch) {
                EXPECT_NEAR(object.lighting.coefficients[c][ch], 0.5 * (u.coefficients[c][ch] + k.coefficients[c][ch]), 1e-9 * l00);
            }
        }
    }
}

TEST(SceneAssets, BadOrdersAndBakesNameTheField) {
    BakedBunny b = bakedBunny("errors", "", "");
    std::string text = b.sceneText;
    text.insert(text.rfind('}'), R"(, "lighting": {"bands": 5})");
    try {
        loadSceneAssets(scene::parseScene(text, b.dir / "scene.json"), {640, 480});
        ADD_FAILURE() << "5 bands from a 3-band bake";
    } catch (const scene::SceneError& e) {
        EXPECT_EQ(e.field(), "lighting.bands") << e.what();
    }
    std::ofstream(b.dir / "bunny.bake", std::ios::binary | std::ios::trunc) << "PHNTBAKE";
    try {
        loadSceneAssets(scene::parseScene(b.sceneText, b.dir / "scene.json"), {640, 480});
        ADD_FAILURE() << "a truncated bake";
    } catch (const scene::SceneError& e) {
        EXPECT_EQ(e.field(), "objects[0].bake") << e.what();
    }
}

}  // namespace
}  // namespace phantom::apps
