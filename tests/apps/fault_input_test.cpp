// The camera going away mid-run, given to the real phantom-hmd as files: an image sequence with
// frames missing and a video cut short. The tracking holds for the scene's hold_frames, then is
// lost; then --on-input-loss end stops the run (exit 1, the input, the frame and why on stderr),
// and --on-input-loss wait goes on until the input is back (exit 0) or --input-wait passes (exit
// 1). The stats' "input" says what happened; the frame and the stats are written whole.
// (A V4L2 camera unplugged takes the same path in engine/track/capture.cpp, untested here: this
// machine has no camera.)
#include "engine/track/demo_camera.h"
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <fstream>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using phantom::testing::freshDirectory;
using phantom::testing::runProgram;
using phantom::testing::runProgramSplit;
using phantom::testing::SplitRun;

const fs::path kData = PHANTOM_TEST_DATA;
const fs::path kScenes = PHANTOM_SCENES_DIR;
constexpr int kHoldFrames = 2;

// The demo scene (holding a lost pose for kHoldFrames frames) and its bakes, made once.
class InputLoss : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // One per process: ctest runs each test in its own, side by side.
        sceneDir_ = freshDirectory("fault-input-scene-" + std::to_string(::getpid()));
        for (const fs::path& file : {kScenes / "table.obj", kData / "meshes" / "probulator_bunny.obj", kData / "hdr" / "probulator_uffizi.hdr"}) {
            fs::copy_file(file, sceneDir_ / file.filename());
        }
        std::ifstream in(kScenes / "demo.json");
        json scene = json::parse(in);
        scene["lighting"] = {{"bands", 3}};
        scene["tracking"]["hold_frames"] = kHoldFrames;
        std::ofstream(sceneDir_ / "scene.json") << scene.dump(2);
        const std::string common = " --order 3 --samples 64 --seed 1";
        ASSERT_EQ(runProgram(PHANTOM_BAKE_PATH, "probulator_bunny.obj --out bunny.bake" + common, sceneDir_).exitCode, 0);
        ASSERT_EQ(runProgram(PHANTOM_BAKE_PATH, "probulator_bunny.obj --receiver table.obj --out table.bake" + common, sceneDir_).exitCode, 0);
    }

    // Demo camera frames 0..count-1 as frames/f_NN.png, without those in `missing`.
    static void writeSequence(const fs::path& dir, int count, const std::vector<int>& missing) {
        fs::create_directories(dir / "frames");
        auto camera = phantom::track::openDemoCamera({640, 480});
        for (int i = 0; i < count; ++i) {
            const cv::Mat image = camera->read()->image;
            if (std::find(missing.begin(), missing.end(), i) == missing.end()) {
                ASSERT_TRUE(cv::imwrite((dir / "frames" / cv::format("f_%02d.png", i)).string(), image));
            }
        }
    }

    SplitRun run(const fs::path& dir, const std::string& input, const std::string& arguments) const {
        return runProgramSplit(PHANTOM_HMD_PATH, "--device llvmpipe --scene '" + (sceneDir_ / "scene.json").string() + "' --input " +
                                                     input + " --frames 40 --stats stats.json --out out " + arguments, dir);
    }

    static json readStats(const fs::path& dir) {
        std::ifstream in(dir / "stats.json");
        return json::parse(in, nullptr, false);
    }

    static fs::path sceneDir_;
};

fs::path InputLoss::sceneDir_;

// Frames 3 to 7 of 10 missing: 0-2 tracked, 3-4 held, then lost.
const std::vector<int> kGap{3, 4, 5, 6, 7};

TEST_F(InputLoss, EndStopsTheRunOnceTheTrackIsLost) {
    const fs::path dir = freshDirectory("fault-input-end");
    writeSequence(dir, 10, kGap);
    const SplitRun result = run(dir, "frames/f_%02d.png", "--on-input-loss end");
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_NE(result.err.find("input 'frames/f_%02d.png' lost at frame 3: 'frames/f_03.png' is missing"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("tracking held 2 frame(s), then was lost; the run ended (--on-input-loss end"), std::string::npos) << result.err;
    const json stats = readStats(dir);
    ASSERT_FALSE(stats.is_discarded());
    EXPECT_EQ(stats["tracking"]["frame_pose_of"].size(), 6u);  // frames drawn
    EXPECT_EQ(stats["tracking"]["tracked"], 3);
    EXPECT_EQ(stats["tracking"]["held"], kHoldFrames);
    EXPECT_EQ(stats["tracking"]["lost"], 1);
    const json& loss = stats["input"]["losses"][0];
    EXPECT_EQ(loss["frame"], 3);
    EXPECT_EQ(loss["frames"], 3);
    EXPECT_EQ(loss["held"], kHoldFrames);
    EXPECT_EQ(loss["lost"], 1);
    EXPECT_EQ(loss["outcome"], "ended");
    // The last frame drawn: the black of a camera that is gone, with virtual content hidden.
    const cv::Mat frame = cv::imread((dir / "out" / "frame.png").string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(frame.empty());
    double brightest = 0;
    cv::minMaxLoc(frame.reshape(1), nullptr, &brightest);
    EXPECT_LE(brightest, 1.0);
}

TEST_F(InputLoss, WaitGoesOnWhenTheInputComesBack) {
    const fs::path dir = freshDirectory("fault-input-wait");
    writeSequence(dir, 10, kGap);
    const SplitRun result = run(dir, "frames/f_%02d.png", "--on-input-loss wait --input-wait 1");
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("input back at frame 8 after 5 missing frame(s)"), std::string::npos) << result.out;
    const json stats = readStats(dir);
    ASSERT_FALSE(stats.is_discarded());
    EXPECT_EQ(stats["tracking"]["frame_pose_of"].size(), 10u);
    EXPECT_EQ(stats["tracking"]["tracked"], 5);
    EXPECT_EQ(stats["tracking"]["held"], kHoldFrames);
    EXPECT_EQ(stats["tracking"]["lost"], 3);
    EXPECT_EQ(stats["input"]["missing_frames"], 5);
    EXPECT_EQ(stats["input"]["losses"][0]["outcome"], "resumed");
}

TEST_F(InputLoss, WaitEndsWhenTheInputStaysAway) {
    const fs::path dir = freshDirectory("fault-input-timeout");
    writeSequence(dir, 10, kGap);
    // Files play at 30 frames a second: the loss begins at 0.1 s, and 0.09 s later is frame 6.
    const SplitRun result = run(dir, "frames/f_%02d.png", "--on-input-loss wait --input-wait 0.09");
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_NE(result.err.find("it did not come back within --input-wait 0.09 s"), std::string::npos) << result.err;
    const json stats = readStats(dir);
    ASSERT_FALSE(stats.is_discarded());
    EXPECT_EQ(stats["tracking"]["frame_pose_of"].size(), 7u);
    EXPECT_EQ(stats["input"]["losses"][0]["outcome"], "timed out");
}

TEST_F(InputLoss, AVideoCutShortIsALostInput) {
    const fs::path dir = freshDirectory("fault-input-video");
    const fs::path video = dir / "clip.avi";
    {
        cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {640, 480});
        if (!writer.isOpened()) GTEST_SKIP() << "this OpenCV cannot write MJPG .avi files";
        auto camera = phantom::track::openDemoCamera({640, 480});
        for (int i = 0; i < 20; ++i) writer.write(camera->read()->image);
    }
    fs::resize_file(video, fs::file_size(video) / 2);
    const SplitRun result = run(dir, "clip.avi", "");
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_NE(result.err.find("of the 20 its header counts (the file is cut short)"), std::string::npos) << result.err;
    const json stats = readStats(dir);
    ASSERT_FALSE(stats.is_discarded());
    const json& loss = stats["input"]["losses"][0];
    EXPECT_GT(loss["frame"].get<int>(), 0);
    EXPECT_LT(loss["frame"].get<int>(), 20);
    EXPECT_EQ(loss["held"], kHoldFrames);
    EXPECT_EQ(loss["outcome"], "ended");
    EXPECT_EQ(stats["input"]["on_loss"], "end");
}

}  // namespace
