// phantom-hmd --scene --stereo as a user runs it, on lavapipe under validation with synchronization
// validation, with the demo camera's stereo pair (the left eye is the mono demo camera, the right
// one 64 mm to its right): one graph of two views whose stats say so; the left eye is the mono run;
// each eye shows its own camera image and the virtual content where that eye's camera projects it;
// and each eye of a lit scene matches the Embree reference rendered from that eye's camera.
#include "engine/reference/light_reference.h"
#include "engine/scene/mesh.h"
#include "engine/track/demo_camera.h"
#include "engine/track/stereo_calibration.h"
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using phantom::testing::freshDirectory;
using phantom::testing::runProgram;
namespace track = phantom::track;

const fs::path kData = PHANTOM_TEST_DATA;
const fs::path kScenes = PHANTOM_SCENES_DIR;
const cv::Size kSize{640, 480};

const track::StereoCalibration& demoStereo() {
    static const track::StereoCalibration stereo = track::demoStereoCalibration(kSize);
    return stereo;
}

void copySceneFiles(const fs::path& dir) {
    for (const fs::path& file : {kScenes / "table.obj", kData / "meshes" / "probulator_bunny.obj", kData / "hdr" / "probulator_uffizi.hdr"}) {
        fs::copy_file(file, dir / file.filename(), fs::copy_options::overwrite_existing);
    }
}

json stats(const fs::path& file) {
    std::ifstream in(file);
    return json::parse(in);
}

cv::Mat readPng(const fs::path& png) {
    cv::Mat bgr = cv::imread(png.string(), cv::IMREAD_COLOR);
    EXPECT_FALSE(bgr.empty()) << png;
    return bgr;
}

// The demo scenes place their meshes on marker 0 rotated +90 degrees about x and lowered by
// 0.0333 m: model (x, y, z) is world (x, -z, y - 0.0333).
glm::dvec3 worldOf(const glm::vec3& model) { return {model.x, -model.z, model.y - 0.0333}; }

std::vector<cv::Point2f> projected(const fs::path& obj, const track::Pose& cameraFromWorld, const track::Calibration& k) {
    const phantom::scene::Mesh mesh = phantom::scene::loadMesh(obj);
    std::vector<cv::Point3d> world;
    for (const glm::vec3& p : mesh.positions) {
        const glm::dvec3 w = worldOf(p);
        world.emplace_back(w.x, w.y, w.z);
    }
    cv::Vec3d rvec;
    cv::Rodrigues(cameraFromWorld.rotation, rvec);
    std::vector<cv::Point2d> pixels;
    cv::projectPoints(world, rvec, cameraFromWorld.translation, cv::Mat(k.cameraMatrix), cv::noArray(), pixels);
    return {pixels.begin(), pixels.end()};
}

cv::Mat hullMask(const std::vector<cv::Point2f>& points, int grow) {
    std::vector<cv::Point> integer, hull;
    for (const cv::Point2f& p : points) integer.emplace_back(cvRound(p.x), cvRound(p.y));
    cv::convexHull(integer, hull);
    cv::Mat mask(kSize, CV_8UC1, cv::Scalar(0));
    cv::fillConvexPoly(mask, hull, cv::Scalar(255));
    if (grow > 0) cv::dilate(mask, mask, cv::Mat(), {-1, -1}, grow);
    if (grow < 0) cv::erode(mask, mask, cv::Mat(), {-1, -1}, -grow);
    return mask;
}

// The largest channel difference between two BGR images over the pixels of `where`.
int largestDifference(const cv::Mat& a, const cv::Mat& b, const cv::Mat& where) {
    cv::Mat difference;
    cv::absdiff(a, b, difference);
    std::vector<cv::Mat> channels;
    cv::split(difference, channels);
    const cv::Mat channelMax = cv::max(channels[0], cv::max(channels[1], channels[2]));
    double worst = 0;
    cv::minMaxLoc(channelMax, nullptr, &worst, nullptr, nullptr, where);
    return static_cast<int>(worst);
}

// Pixels of `where` whose colour differs from `camera` by more than a few levels.
int changedPixels(const cv::Mat& output, const cv::Mat& camera, const cv::Mat& where) {
    int changed = 0;
    for (int y = 0; y < kSize.height; ++y) {
        for (int x = 0; x < kSize.width; ++x) {
            if (!where.at<uint8_t>(y, x)) continue;
            const cv::Vec3b o = output.at<cv::Vec3b>(y, x), c = camera.at<cv::Vec3b>(y, x);
            changed += std::abs(o[0] - c[0]) + std::abs(o[1] - c[1]) + std::abs(o[2] - c[2]) > 6;
        }
    }
    return changed;
}

// The SH-lit demo scene (the bunny on the traced table, the receiver's shadow) in both eyes: view 0
// is a mono run's frame; each eye shows its own camera's image off the table and the bunny inside
// the outline that eye's true camera (the left's through the calibrated extrinsics) projects.
TEST(PhantomHmdStereoScene, EachEyeSeesTheDemoSceneFromItsOwnCamera) {
    const fs::path dir = freshDirectory("stereo-scene-demo");
    copySceneFiles(dir);
    std::ifstream in(kScenes / "demo.json");
    json scene = json::parse(in);
    scene["lighting"] = {{"bands", 3}};
    std::ofstream(dir / "scene.json") << scene.dump(2);
    const std::string bake = " --order 3 --samples 64 --seed 1";
    ASSERT_EQ(runProgram(PHANTOM_BAKE_PATH, "probulator_bunny.obj --out bunny.bake" + bake, dir).exitCode, 0);
    ASSERT_EQ(runProgram(PHANTOM_BAKE_PATH, "probulator_bunny.obj --receiver table.obj --out table.bake" + bake, dir).exitCode, 0);

    const std::string common = "--device llvmpipe --validate --scene scene.json --frames 3";
    const auto mono = runProgram(PHANTOM_HMD_PATH, common + " --out mono --stats mono.json", dir);
    ASSERT_EQ(mono.exitCode, 0) << mono.output;
    const auto run = runProgram(PHANTOM_HMD_PATH, common + " --stereo --out stereo --stats stereo.json --dump-graph graph.txt", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("tracked 3"), std::string::npos) << run.output;

    const json s = stats(dir / "stereo.json"), m = stats(dir / "mono.json");
    EXPECT_EQ(s["views"], 2);
    EXPECT_EQ(s["graph"]["compiles"], 1);
    EXPECT_EQ(m["views"], 1);
    std::vector<std::string> stereoPasses, monoPasses;
    for (const auto& pass : s["passes"]) stereoPasses.push_back(pass["name"]);
    for (const auto& pass : m["passes"]) monoPasses.push_back(pass["name"]);
    EXPECT_EQ(stereoPasses, monoPasses);  // both eyes in the same passes, none per eye
    std::ifstream graphFile(dir / "graph.txt");
    const std::string graph((std::istreambuf_iterator<char>(graphFile)), std::istreambuf_iterator<char>());
    EXPECT_NE(graph.find("views 2"), std::string::npos) << graph;

    // The left eye is the mono run: the same camera, pose and passes.
    const cv::Mat left = readPng(dir / "stereo" / "frame_view0.png");
    const cv::Mat right = readPng(dir / "stereo" / "frame_view1.png");
    const cv::Mat everywhere(kSize, CV_8UC1, cv::Scalar(255));
    EXPECT_LE(largestDifference(left, readPng(dir / "mono" / "frame.png"), everywhere), 1);

    const uint64_t last = 2;
    const track::StereoImages cameras = track::renderDemoStereoFrame(last, demoStereo());
    const track::Pose leftPose = track::demoTruePose(last);
    const track::Pose rightPose = track::rightCameraFromWorld(demoStereo(), leftPose);
    struct Eye {
        const cv::Mat& output;
        const cv::Mat& camera;
        track::Pose pose;
        const track::Calibration& calibration;
    };
    for (const Eye& eye : {Eye{left, cameras.left, leftPose, demoStereo().left}, Eye{right, cameras.right, rightPose, demoStereo().right}}) {
        SCOPED_TRACE(&eye.output == &left ? "left eye" : "right eye");
        const cv::Mat table = hullMask(projected(dir / "table.obj", eye.pose, eye.calibration), 3);
        // Off the table the eye's own camera image, through sRGB decode, half float and encode.
        EXPECT_LE(largestDifference(eye.output, eye.camera, ~table), 1);
        const cv::Mat bunny = hullMask(projected(dir / "probulator_bunny.obj", eye.pose, eye.calibration), -3);
        const int inside = cv::countNonZero(bunny);
        ASSERT_GT(inside, 1000);
        EXPECT_GT(changedPixels(eye.output, eye.camera, bunny), inside / 2);
    }
    // The eyes differ where the bunny's parallax moves it: the right eye is not a copy of the left.
    const cv::Mat rightBunny = hullMask(projected(dir / "probulator_bunny.obj", rightPose, demoStereo().right), -3);
    const cv::Mat leftBunny = hullMask(projected(dir / "probulator_bunny.obj", leftPose, demoStereo().left), 3);
    EXPECT_GT(changedPixels(right, cameras.right, rightBunny & ~leftBunny), 100);
}

double srgbDecode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double srgbEncode(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

phantom::scene::Mesh worldMesh(const fs::path& obj) {
    phantom::scene::Mesh mesh = phantom::scene::loadMesh(obj);
    for (glm::vec3& p : mesh.positions) p = glm::vec3(worldOf(p));
    phantom::scene::computeNormals(mesh);
    return mesh;
}

phantom::lighting::GpuLight pointLight(const glm::vec3& position, const glm::vec3& color, float range) {
    phantom::lighting::GpuLight light{};
    light.position = glm::vec4(position, 0.0f);
    light.direction = glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
    light.color = glm::vec4(color, range);
    light.cone = glm::vec4(0.0f, 0.0f, static_cast<float>(phantom::lighting::LightType::Point), 0.0f);
    return light;
}

// A lit scene (the table as the phantom, the bunny lit by two shadow-casting point lights,
// darken/restore) in stereo: each eye against the Embree reference (engine/reference) of the same
// lights and meshes, rendered from that eye's camera: the left camera at the pose the GPU read
// for the last frame (--stats' camera state), the right one through the calibrated extrinsics;
// at most 1 sRGB level off the edges where a rasteriser may disagree, but for a few pixels on the
// bunny (2 and 3 at this pose, the same spot in both eyes) that a mono run renders alike up to 4
// levels darker. The left eye equals the mono run.
TEST(PhantomHmdStereoScene, EachEyeOfALitSceneMatchesTheEmbreeReference) {
    const fs::path dir = freshDirectory("stereo-scene-lit");
    copySceneFiles(dir);
    const glm::vec3 lampAt(0.25f, 0.1f, 0.45f), lampColor(0.08f, 0.068f, 0.056f);
    const glm::vec3 otherAt(-0.2f, -0.2f, 0.5f), otherColor(0.06f);
    const auto placed = [](const glm::vec3& p) { return json::array({p.x, p.y, p.z}); };
    const json placement = {{"marker", 0}, {"position", {0, 0, -0.0333}}, {"rotation", {{"axis", {1, 0, 0}}, {"degrees", 90}}}};
    json scene = {
        {"version", 1},
        {"input", "demo"},
        {"camera", {{"calibration", "demo"}, {"near", 0.02}}},
        {"tracking", {{"decimate", 2}, {"refine_edges", true}, {"hold_frames", 10}}},
        {"markers", {{"family", "tag36h11"}, {"tags", {{{"id", 0}, {"size", 0.16}}}}}},
        {"probe", {{"file", "probulator_uffizi.hdr"}}},
        {"lights",
         {{{"name", "lamp"}, {"type", "point"}, {"color", {1.0, 0.85, 0.7}}, {"intensity", 0.08}, {"range", 2.0}, {"position", placed(lampAt)}},
          {{"name", "other"}, {"type", "point"}, {"intensity", 0.06}, {"range", 2.0}, {"position", placed(otherAt)}}}},
        {"compositing", {{"mode", "darken_restore"}, {"darken", 0.4}, {"ambient", {0.15, 0.15, 0.15}}}},
    };
    json table = placement, bunny = placement;
    table.update({{"name", "table"}, {"mesh", "table.obj"}});
    bunny.update({{"name", "bunny"}, {"mesh", "probulator_bunny.obj"}, {"albedo", {0.8, 0.75, 0.7}}});
    scene["phantoms"] = json::array({table});
    scene["objects"] = json::array({bunny});
    std::ofstream(dir / "scene.json") << scene.dump(2);

    const std::string common = "--device llvmpipe --validate --scene scene.json --frames 3";
    const auto run = runProgram(PHANTOM_HMD_PATH, common + " --stereo --stats s.json", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const auto mono = runProgram(PHANTOM_HMD_PATH, common + " --out mono", dir);
    ASSERT_EQ(mono.exitCode, 0) << mono.output;
    EXPECT_LE(largestDifference(readPng(dir / "phantom-out" / "frame_view0.png"), readPng(dir / "mono" / "frame.png"),
                                cv::Mat(kSize, CV_8UC1, cv::Scalar(255))),
              1);
    const json s = stats(dir / "s.json");
    EXPECT_EQ(s["views"], 2);
    EXPECT_EQ(s["graph"]["compiles"], 1);
    // The camera state of the frame written out: the last one drawn.
    const json& latched = *std::max_element(s["camera_state"].begin(), s["camera_state"].end(),
                                            [](const json& a, const json& b) { return a["image"] < b["image"]; });
    ASSERT_EQ(latched["image"], 2);
    ASSERT_TRUE(latched["read"]["visible"].get<bool>());
    glm::mat4 leftView;
    for (int i = 0; i < 16; ++i) glm::value_ptr(leftView)[i] = latched["read"]["view_from_world"][size_t(i)].get<float>();
    const glm::dmat4 rightView = track::rightViewFromLeftView(demoStereo(), glm::dmat4(leftView));

    const phantom::scene::Mesh tableMesh = worldMesh(dir / "table.obj");
    const phantom::scene::Mesh bunnyMesh = worldMesh(dir / "probulator_bunny.obj");
    phantom::reference::LightingScene reference;
    reference.surfaces = {{&tableMesh, true, glm::dvec3(1.0)}, {&bunnyMesh, false, glm::dvec3(0.8, 0.75, 0.7)}};
    reference.lights = {pointLight(lampAt, lampColor, 2.0f), pointLight(otherAt, otherColor, 2.0f)};
    reference.objectAmbient = glm::dvec3(0.15);

    const track::StereoImages cameras = track::renderDemoStereoFrame(latched["image"].get<uint64_t>(), demoStereo());
    struct Eye {
        std::string png;
        const cv::Mat& camera;
        const track::Calibration& calibration;
        glm::dmat4 viewFromWorld;
    };
    for (const Eye& eye : {Eye{"frame_view0.png", cameras.left, demoStereo().left, glm::dmat4(leftView)},
                           Eye{"frame_view1.png", cameras.right, demoStereo().right, rightView}}) {
        SCOPED_TRACE(eye.png);
        const cv::Matx33d& k = eye.calibration.cameraMatrix;
        const phantom::reference::PinholeView view{k(0, 0), k(1, 1), k(0, 2), k(1, 2), uint32_t(kSize.width), uint32_t(kSize.height),
                                                   eye.viewFromWorld};
        const phantom::reference::ReferenceLighting lit = phantom::reference::referenceLighting(reference, view);
        std::vector<glm::dvec3> camera;
        for (int y = 0; y < kSize.height; ++y) {
            for (int x = 0; x < kSize.width; ++x) {
                const cv::Vec3b bgr = eye.camera.at<cv::Vec3b>(y, x);
                camera.emplace_back(srgbDecode(bgr[2] / 255.0), srgbDecode(bgr[1] / 255.0), srgbDecode(bgr[0] / 255.0));
            }
        }
        const std::vector<glm::dvec3> expected =
            phantom::reference::referenceComposite(lit, camera, phantom::reference::CompositeKind::DarkenRestore, 0.4);
        const cv::Mat output = readPng(dir / "phantom-out" / eye.png);
        int worst = 0;
        size_t objectPixels = 0, shadowedPhantom = 0, offByMore = 0;
        for (size_t i = 0; i < expected.size(); ++i) {
            const cv::Vec3b got = output.at<cv::Vec3b>(int(i) / kSize.width, int(i) % kSize.width);
            int levels = 0;
            for (int c = 0; c < 3; ++c) {
                levels = std::max(levels, std::abs(int(std::lround(srgbEncode(expected[i][size_t(c)]) * 255.0)) - int(got[2 - c])));
            }
            if (lit.edge[i]) continue;
            worst = std::max(worst, levels);
            offByMore += levels > 1;
            objectPixels += lit.kind[i] == phantom::reference::SurfaceKind::Object;
            shadowedPhantom += lit.kind[i] == phantom::reference::SurfaceKind::Phantom && lit.anyShadow[i];
        }
        EXPECT_LE(worst, 4);
        EXPECT_LE(offByMore, 10u) << "of " << expected.size() << " pixels more than 1 level off the reference";
        EXPECT_GT(objectPixels, 1000u);
        EXPECT_GT(shadowedPhantom, 100u);  // the bunny's shadows on the table are in the comparison
    }
}

}  // namespace
