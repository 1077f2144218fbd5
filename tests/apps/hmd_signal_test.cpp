// SIGINT and SIGTERM stop phantom-hmd at a frame boundary: it exits with 128 + the signal, and the
// frame and the stats it had rendered are written whole.
#include "tests/apps/run_program.h"
#include "tests/apps/signalled_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <csignal>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

constexpr uint32_t kAskedFrames = 10'000'000;  // far more than it renders before the signal

// Starts phantom-hmd in `dir` with `extra` arguments, waits until it renders, sends `signal`, and
// returns the exit status (-1 when it did not end within a minute).
int runAndSignal(const fs::path& dir, int signal, const std::vector<std::string>& extra) {
    std::vector<std::string> arguments{PHANTOM_HMD_PATH, "--device", "llvmpipe", "--frames", std::to_string(kAskedFrames),
                                       "--stats", "stats.json", "--out", "out"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const pid_t pid = phantom::testing::startInBackground(arguments, dir, dir / "stdout.txt");
    const auto start = std::chrono::steady_clock::now();
    // "device:" is printed once the context is up, just before the frame loop.
    phantom::testing::waitForText(dir / "stdout.txt", "device:", start, std::chrono::seconds(60));
    // Time for a first frame after the context is up, even on a loaded 2-core machine (a scene's
    // first frame builds its pipelines); a signal before any frame leaves nothing to write.
    std::this_thread::sleep_for(std::chrono::seconds(4));
    const int status = phantom::testing::signalAndWait(pid, signal, start, std::chrono::seconds(90));
    return status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A run of the built-in demo at 64x48, or of `scene` (written into the run's directory) at the
// demo camera's 640x480.
void expectStoppedWhole(int signal, const std::string& name, const nlohmann::json& scene = nullptr) {
    const auto dir = phantom::testing::freshDirectory("hmd-signal-" + name + (scene.is_null() ? "" : "-scene"));
    std::vector<std::string> extra{"--size", "64x48"};
    int width = 64, height = 48;
    if (!scene.is_null()) {
        std::ofstream(dir / "scene.json") << scene.dump(1);
        extra = {"--scene", (dir / "scene.json").string()};
        width = 640;
        height = 480;
    }
    EXPECT_EQ(runAndSignal(dir, signal, extra), 128 + signal);
    std::ifstream log(dir / "stdout.txt");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("phantom-hmd: stopped by " + name), std::string::npos) << text;
    std::ifstream statsFile(dir / "stats.json");
    const nlohmann::json stats = nlohmann::json::parse(statsFile, nullptr, false);
    ASSERT_FALSE(stats.is_discarded()) << "stats.json is missing or not whole JSON";
    EXPECT_GE(stats["frames"].get<uint64_t>(), 1u);
    EXPECT_LT(stats["frames"].get<uint64_t>(), kAskedFrames);
    const cv::Mat frame = cv::imread((dir / "out" / "frame.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(frame.empty()) << "out/frame.png is missing or unreadable";
    EXPECT_EQ(frame.cols, width);
    EXPECT_EQ(frame.rows, height);
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << entry.path();
    }
}

TEST(PhantomHmdSignals, SigintStopsAtAFrameBoundaryAndWritesTheOutputs) { expectStoppedWhole(SIGINT, "SIGINT"); }

TEST(PhantomHmdSignals, SigtermStopsAtAFrameBoundaryAndWritesTheOutputs) { expectStoppedWhole(SIGTERM, "SIGTERM"); }

TEST(PhantomHmdSignals, SigtermStopsASceneRunAtAFrameBoundary) {
    // demo.json's tracked world with nothing virtual in it, so that it needs no bake.
    std::ifstream in(std::string(PHANTOM_SCENES_DIR) + "/demo.json");
    nlohmann::json scene = nlohmann::json::parse(in);
    for (const char* key : {"phantoms", "objects", "receivers", "probe", "lighting"}) scene.erase(key);
    expectStoppedWhole(SIGTERM, "SIGTERM", scene);
}

}  // namespace
