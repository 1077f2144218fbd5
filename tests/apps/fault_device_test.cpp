// A lost device and exhausted device memory in the middle of a run, through the documented test
// hook PHANTOM_INJECT_VK_ERROR (engine/vk/fault_injection.h): lavapipe neither loses its device nor
// runs out of memory below its heap size, and an allocation past the heap is a validation error,
// not a fault. The run must exit 1 naming the pass that was recorded or submitted, write its stats
// with the fault and the frames it completed, write the last frame unless the device is lost, and
// leave no temporary behind.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using phantom::testing::freshDirectory;
using phantom::testing::runProgramSplit;
using phantom::testing::SplitRun;

SplitRun runInjected(const fs::path& dir, const std::string& injection, const std::string& arguments = "") {
    return runProgramSplit("env", "PHANTOM_INJECT_VK_ERROR='" + injection + "' '" PHANTOM_HMD_PATH "' --device llvmpipe "
                                  "--size 64x48 --frames 8 --stats stats.json --out out " + arguments, dir);
}

json readJson(const fs::path& path) {
    std::ifstream in(path);
    return json::parse(in, nullptr, false);
}

void expectNoTemporary(const fs::path& dir) {
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
    }
}

// The demo's passes, from a clean run's stats: the names a fault must be reported with.
std::vector<std::string> demoPasses(const fs::path& dir) {
    const SplitRun run = runProgramSplit(PHANTOM_HMD_PATH, "--device llvmpipe --size 64x48 --frames 1 --stats clean.json --out clean", dir);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    const json stats = readJson(dir / "clean.json");
    std::vector<std::string> names;
    for (const json& pass : stats["passes"]) names.push_back(pass["name"]);
    return names;
}

TEST(PhantomHmdDeviceFaults, ALostDeviceAtSubmitNamesTheBatchAndWritesTheStats) {
    const fs::path dir = freshDirectory("fault-device-lost-submit");
    const std::vector<std::string> passes = demoPasses(dir);
    ASSERT_FALSE(passes.empty());
    const SplitRun run = runInjected(dir, "device_lost@submit:frame=3");
    EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
    EXPECT_NE(run.err.find("phantom-hmd: submitting the "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("lane's batch of pass"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("'" + passes.front() + "'"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("of frame 3: the Vulkan device was lost: vkQueueSubmit2 failed: VK_ERROR_DEVICE_LOST"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("stopped after 3 frame(s)"), std::string::npos) << run.err;
    const json stats = readJson(dir / "stats.json");
    ASSERT_FALSE(stats.is_discarded());
    EXPECT_EQ(stats["frames"], 3);
    EXPECT_EQ(stats["fault"]["result"], "VK_ERROR_DEVICE_LOST");
    EXPECT_EQ(stats["fault"]["device_lost"], true);
    EXPECT_EQ(stats["fault"]["frames_submitted"], 3);
    EXPECT_FALSE(fs::exists(dir / "out" / "frame.png")) << "a lost device's frame cannot be read back whole";
    expectNoTemporary(dir);
}

TEST(PhantomHmdDeviceFaults, OutOfDeviceMemoryWhileRecordingNamesThePass) {
    const fs::path dir = freshDirectory("fault-oom-record");
    const std::vector<std::string> passes = demoPasses(dir);
    ASSERT_FALSE(passes.empty());
    const std::string pass = passes.back();
    const SplitRun run = runInjected(dir, "out_of_device_memory@record:frame=2:pass=" + pass);
    EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
    EXPECT_NE(run.err.find("recording pass '" + pass + "' of frame 2"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("device was lost"), std::string::npos) << run.err;
    const json stats = readJson(dir / "stats.json");
    ASSERT_FALSE(stats.is_discarded());
    EXPECT_EQ(stats["frames"], 2);
    EXPECT_EQ(stats["fault"]["result"], "VK_ERROR_OUT_OF_DEVICE_MEMORY");
    EXPECT_EQ(stats["fault"]["device_lost"], false);
    // The device still answers, so the last frame that completed (frame 1) is written whole.
    const cv::Mat frame = cv::imread((dir / "out" / "frame.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(frame.cols, 64);
    EXPECT_EQ(frame.rows, 48);
    expectNoTemporary(dir);
}

TEST(PhantomHmdDeviceFaults, ALostDeviceWhileWaitingForAFrame) {
    const fs::path dir = freshDirectory("fault-device-lost-wait");
    const SplitRun run = runInjected(dir, "device_lost@wait:frame=1");
    EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
    EXPECT_NE(run.err.find("phantom-hmd: waiting for frame 1 to complete"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("the frame's last is '"), std::string::npos) << run.err;
    const json stats = readJson(dir / "stats.json");
    ASSERT_FALSE(stats.is_discarded());
    EXPECT_EQ(stats["fault"]["device_lost"], true);
    EXPECT_FALSE(fs::exists(dir / "out" / "frame.png"));
    expectNoTemporary(dir);
}

TEST(PhantomHmdDeviceFaults, AMalformedInjectionIsRefusedByName) {
    const fs::path dir = freshDirectory("fault-inject-malformed");
    const SplitRun run = runInjected(dir, "device_lost@present");
    EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
    EXPECT_NE(run.err.find("PHANTOM_INJECT_VK_ERROR='device_lost@present': unknown site 'present'"), std::string::npos) << run.err;
}

}  // namespace
