// phantom-hmd as a user runs it: the documented flags, the --stats schema (ARCHITECTURE §7), the
// graph dump, the output image, and the exit codes for bad usage and a device that is not there.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using phantom::testing::freshDirectory;

phantom::testing::ProgramRun runHmd(const std::string& arguments, const fs::path& directory) {
    return phantom::testing::runProgram(PHANTOM_HMD_PATH, arguments, directory);
}

TEST(PhantomHmd, HundredValidatedFramesWriteStatsImageAndGraph) {
    const fs::path dir = freshDirectory("stats");
    phantom::testing::ProgramRun run = runHmd("--device llvmpipe --validate --frames 100 --size 320x240 --stats s.json --dump-graph g.dot", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_EQ(run.output.find("validation"), run.output.find("validation on")) << run.output;

    std::ifstream statsFile(dir / "s.json");
    nlohmann::json stats = nlohmann::json::parse(statsFile);
    EXPECT_TRUE(stats["device"].is_string());
    EXPECT_EQ(stats["width"], 320);
    EXPECT_EQ(stats["height"], 240);
    EXPECT_EQ(stats["views"], 1);
    EXPECT_EQ(stats["frames"], 100);
    EXPECT_GT(stats["frame_ms"]["median"].get<double>(), 0.0);
    EXPECT_GE(stats["frame_ms"]["p95"].get<double>(), stats["frame_ms"]["median"].get<double>());
    EXPECT_GT(stats["latency_ms"]["median"].get<double>(), 0.0);
    EXPECT_TRUE(stats["culled_passes"].is_array());
    const auto& memory = stats["memory"];
    EXPECT_GT(memory["transient_bytes_per_slot"].get<uint64_t>(), 0u);
    EXPECT_LE(memory["transient_bytes_per_slot"].get<uint64_t>(), memory["transient_bytes_unaliased"].get<uint64_t>());
    EXPECT_EQ(memory["frames_in_flight"], 2);
    std::vector<std::string> names;
    for (const auto& pass : stats["passes"]) {
        names.push_back(pass["name"]);
        EXPECT_TRUE(pass["queue"].is_string());
        EXPECT_GT(pass["gpu_ms_median"].get<double>(), 0.0) << pass.dump();
    }
    EXPECT_EQ(names, (std::vector<std::string>{"camera_upload", "spin_triangle", "composite", "readback"}));

    EXPECT_GT(fs::file_size(dir / "phantom-out" / "frame.png"), 1000u);
    std::ifstream dot(dir / "g.dot");
    std::string graph((std::istreambuf_iterator<char>(dot)), std::istreambuf_iterator<char>());
    EXPECT_EQ(graph.rfind("digraph frame_graph {", 0), 0u);
    if (std::system("command -v dot > /dev/null") == 0) {
        const std::string render = "dot -Tsvg '" + (dir / "g.dot").string() + "' -o '" + (dir / "g.svg").string() + "'";
        EXPECT_EQ(std::system(render.c_str()), 0);
    }
}

TEST(PhantomHmd, NoArgumentsRunsTheDemoIntoPhantomOut) {
    const fs::path dir = freshDirectory("demo");
    phantom::testing::ProgramRun run = runHmd("", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(fs::exists(dir / "phantom-out" / "frame.png"));
}

TEST(PhantomHmd, StereoWritesOneImagePerView) {
    const fs::path dir = freshDirectory("stereo");
    phantom::testing::ProgramRun run = runHmd("--device llvmpipe --validate --stereo --frames 3 --size 160x120", dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(fs::exists(dir / "phantom-out" / "frame_view0.png"));
    EXPECT_TRUE(fs::exists(dir / "phantom-out" / "frame_view1.png"));
}

TEST(PhantomHmd, ListsTheDevices) {
    const fs::path dir = freshDirectory("list");
    phantom::testing::ProgramRun run = runHmd("--list-devices", dir);
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_NE(run.output.find("llvmpipe"), std::string::npos) << run.output;
}

TEST(PhantomHmd, UsageErrorsExitWithTwo) {
    const fs::path dir = freshDirectory("usage");
    EXPECT_EQ(runHmd("--size 640by480", dir).exitCode, 2);
    EXPECT_EQ(runHmd("--frames-in-flight 1", dir).exitCode, 2);
    EXPECT_EQ(runHmd("--no-such-flag", dir).exitCode, 2);
    phantom::testing::ProgramRun help = runHmd("--help", dir);
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.output.find("--dump-graph"), std::string::npos);
}

TEST(PhantomHmd, AMissingDeviceIsARuntimeErrorThatNamesIt) {
    const fs::path dir = freshDirectory("device");
    phantom::testing::ProgramRun run = runHmd("--device no-such-gpu --frames 1 --stats s.json", dir);
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.output.find("'no-such-gpu' matches no Vulkan device"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir / "s.json"));
}

}  // namespace
