// A mirror-ball probe in a scene file (docs/scene-format.md#probe): its fields and defaults, and the
// errors that name the field: a ball with a file too, without its centre, with bad numbers, two
// live probes, and an error target that a live probe cannot meet at load.
#include "engine/scene/scene_file.h"

#include <gtest/gtest.h>

#include <string>

namespace phantom::scene {
namespace {

const std::filesystem::path kData = PHANTOM_TEST_DATA;

std::string sceneWith(const std::string& probe, const std::string& lighting = R"({"bands": 3})") {
    return R"({"version": 1, "input": "demo", "markers": {"tags": [{"id": 0, "size": 0.16}]},
  "objects": [{"name": "bunny", "mesh": ")" + (kData / "meshes" / "probulator_bunny.obj").string() + R"(",
               "bake": ")" + (kData / "meshes" / "probulator_bunny.obj").string() + R"("}],
  "lighting": )" + lighting + ",\n" + probe + "}";
}

void expectError(const std::string& text, const std::string& field, const std::string& words) {
    try {
        parseScene(text, "/tmp/live.json");
        ADD_FAILURE() << "no error for field " << field;
    } catch (const SceneError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}

TEST(LiveProbeScene, AMirrorBallIsReadWithItsDefaults) {
    const SceneDesc scene = parseScene(sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04}, "position": [0.1, 0.2, 0.3]})"),
                                       "/tmp/live.json");
    ASSERT_TRUE(scene.probe);
    ASSERT_TRUE(scene.probe->mirrorBall);
    EXPECT_TRUE(scene.probe->file.empty());
    EXPECT_EQ(scene.probe->pose.position, glm::dvec3(0.1, 0.2, 0.3));
    const MirrorBallDesc& ball = *scene.probe->mirrorBall;
    EXPECT_DOUBLE_EQ(ball.radius, 0.04);
    EXPECT_DOUBLE_EQ(ball.exposure, 1.0);
    EXPECT_DOUBLE_EQ(ball.rimDegrees, 80.0);
    EXPECT_EQ(ball.every, 1);
    EXPECT_DOUBLE_EQ(ball.timeConstantFrames, 4.0);
    EXPECT_EQ(ball.width, 128);
    EXPECT_EQ(ball.height, 64);
    const SceneDesc set = parseScene(
        sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04, "exposure": 3, "rim_degrees": 70, "every": 5,
                                               "time_constant_frames": 0, "width": 64, "height": 32}, "position": [0, 0, 0]})"),
        "/tmp/live.json");
    EXPECT_EQ(set.probe->mirrorBall->every, 5);
    EXPECT_DOUBLE_EQ(set.probe->mirrorBall->timeConstantFrames, 0.0);
    EXPECT_EQ(set.probe->mirrorBall->width, 64);
}

TEST(LiveProbeScene, BadMirrorBallsNameTheField) {
    const std::string uffizi = "\"file\": \"" + (kData / "hdr" / "probulator_uffizi.hdr").string() + "\"";
    expectError(sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04}})"), "probe.position", "ball's centre");
    expectError(sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04}, "position": [0, 0, 0], )" + uffizi + "}"), "probe.file",
                "not both");
    expectError(sceneWith(R"("probe": {"mirror_ball": {}, "position": [0, 0, 0]})"), "probe.mirror_ball.radius", "missing");
    expectError(sceneWith(R"("probe": {"mirror_ball": {"radius": -1}, "position": [0, 0, 0]})"), "probe.mirror_ball.radius",
                "greater than 0");
    expectError(sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04, "rim_degrees": 90}, "position": [0, 0, 0]})"),
                "probe.mirror_ball.rim_degrees", "[30, 89]");
    expectError(sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04, "every": 0}, "position": [0, 0, 0]})"),
                "probe.mirror_ball.every", "");
    expectError(sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04, "speed": 2}, "position": [0, 0, 0]})"),
                "probe.mirror_ball.speed", "unknown field");
    expectError(sceneWith(R"("probes": [{"mirror_ball": {"radius": 0.04}, "position": [0, 0, 0]},
                                         {"mirror_ball": {"radius": 0.04}, "position": [1, 0, 0]}])"),
                "probes", "at most one");
    expectError(sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04}, "position": [0, 0, 0]})", R"({"error_target": 0.01})"),
                "lighting.error_target", "lighting.bands");
    expectError(sceneWith(R"("probe": {"mirror_ball": {"radius": 0.04, "sun_threshold": 0.5}, "position": [0, 0, 0]})"),
                "probe.mirror_ball.sun_threshold", "above 1");
}

TEST(LiveProbeScene, AProbeSequenceIsAPatternBesideTheScene) {
    const SceneDesc scene = parseScene(sceneWith(R"("probe": {"input": {"pattern": "probes/p_%04d.hdr", "every": 2}})"),
                                       "/tmp/scenes/live.json");
    ASSERT_TRUE(scene.probe && scene.probe->input);
    EXPECT_TRUE(scene.probe->live());
    EXPECT_EQ(scene.probe->input->pattern, std::filesystem::path("/tmp/scenes/probes/p_%04d.hdr"));
    EXPECT_EQ(scene.probe->input->every, 2);
    EXPECT_DOUBLE_EQ(scene.probe->input->timeConstantFrames, 4.0);
    const std::string uffizi = "\"file\": \"" + (kData / "hdr" / "probulator_uffizi.hdr").string() + "\"";
    expectError(sceneWith(R"("probe": {"input": {"pattern": "p.hdr"}})"), "probe.input.pattern", "frame number");
    expectError(sceneWith(R"("probe": {"input": {"pattern": "p_%d.hdr"}, )" + uffizi + "}"), "probe.file", "not both");
    expectError(sceneWith(R"("probe": {"input": {"pattern": "p_%d.hdr"}, "mirror_ball": {"radius": 1}, "position": [0, 0, 0]})"),
                "probe.input", "not both");
}

}  // namespace
}  // namespace phantom::scene
