// SIGINT and SIGTERM stop phantom-hmd at a frame boundary: it exits with 128 + the signal, and the
// frame and the stats it had rendered are written whole.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <thread>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

constexpr uint32_t kAskedFrames = 10'000'000;  // far more than it renders before the signal

// Starts phantom-hmd in `dir`, waits until it renders, sends `signal`, and returns the exit status
// (-1 when it did not end within a minute).
int runAndSignal(const fs::path& dir, int signal) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int out = ::open((dir / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(out, STDOUT_FILENO);
        dup2(out, STDERR_FILENO);
        if (chdir(dir.c_str()) != 0) _exit(127);
        const std::string frames = std::to_string(kAskedFrames);
        execl(PHANTOM_HMD_PATH, PHANTOM_HMD_PATH, "--device", "llvmpipe", "--size", "64x48", "--frames", frames.c_str(),
              "--stats", "stats.json", "--out", "out", static_cast<char*>(nullptr));
        _exit(127);
    }
    // "device:" is printed once the context is up, just before the frame loop.
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::steady_clock::now() - start; };
    while (elapsed() < std::chrono::seconds(60)) {
        std::ifstream in(dir / "stdout.txt");
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.find("device:") != std::string::npos) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    kill(pid, signal);
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (elapsed() > std::chrono::seconds(90)) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void expectStoppedWhole(int signal, const std::string& name) {
    const auto dir = phantom::testing::freshDirectory("hmd-signal-" + name);
    EXPECT_EQ(runAndSignal(dir, signal), 128 + signal);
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
    EXPECT_EQ(frame.cols, 64);
    EXPECT_EQ(frame.rows, 48);
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << entry.path();
    }
}

TEST(PhantomHmdSignals, SigintStopsAtAFrameBoundaryAndWritesTheOutputs) { expectStoppedWhole(SIGINT, "SIGINT"); }

TEST(PhantomHmdSignals, SigtermStopsAtAFrameBoundaryAndWritesTheOutputs) { expectStoppedWhole(SIGTERM, "SIGTERM"); }

}  // namespace
