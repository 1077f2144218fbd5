// Progress lines (issue 10, point 6): phantom-hmd shows frames done and fps, phantom-bake vertices
// done, rays per second and the time left, on stderr, only when stderr is a terminal and without
// --quiet. The terminal is a pseudo-terminal from util-linux's `script`, so the tests see both
// sides: the line where it belongs, and none in a file.
#include "tests/apps/run_program.h"

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using phantom::testing::freshDirectory;
using phantom::testing::runProgram;
using phantom::testing::runProgramSplit;

// A carriage return that rewrites a line (a terminal shows each newline as \r\n).
bool rewritesALine(const std::string& text) {
    for (size_t i = text.find('\r'); i != std::string::npos; i = text.find('\r', i + 1)) {
        if (i + 1 < text.size() && text[i + 1] != '\n') return true;
    }
    return false;
}

// `program arguments` on a pseudo-terminal; what the terminal showed (stdout and stderr).
phantom::testing::ProgramRun runOnTerminal(const std::string& program, const std::string& arguments, const fs::path& dir) {
    return runProgram("script", "-qec \"'" + program + "' " + arguments + "\" /dev/null", dir);
}

const std::string kHmd = std::string("--device llvmpipe --size 64x48 --frames 40 --out out");

TEST(Progress, HmdShowsFramesAndFpsOnATerminal) {
    const fs::path dir = freshDirectory("progress-hmd-terminal");
    const auto run = runOnTerminal(PHANTOM_HMD_PATH, kHmd, dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("/40"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(" fps"), std::string::npos) << run.output;
    EXPECT_TRUE(rewritesALine(run.output));
}

TEST(Progress, HmdShowsNothingWhenStderrIsAFileOrQuiet) {
    const fs::path dir = freshDirectory("progress-hmd-file");
    const auto run = runProgramSplit(PHANTOM_HMD_PATH, kHmd, dir);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err.find(" fps"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find('\r'), std::string::npos);
    EXPECT_EQ(run.out.find(" fps"), std::string::npos) << run.out;

    const auto quiet = runOnTerminal(PHANTOM_HMD_PATH, kHmd + " --quiet", dir);
    ASSERT_EQ(quiet.exitCode, 0) << quiet.output;
    EXPECT_EQ(quiet.output.find(" fps"), std::string::npos) << quiet.output;
    EXPECT_FALSE(rewritesALine(quiet.output));
}

const std::string kBake = "'" PHANTOM_BUNNY "' --out bunny.bake --order 2 --samples 64 --threads 2";

TEST(Progress, BakeShowsVerticesRaysAndTimeLeftOnATerminal) {
    const fs::path dir = freshDirectory("progress-bake-terminal");
    const auto run = runOnTerminal(PHANTOM_BAKE_PATH, kBake, dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("/2503"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("Mrays/s"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(" left"), std::string::npos) << run.output;
    EXPECT_TRUE(rewritesALine(run.output));
}

TEST(Progress, BakeShowsNothingWhenStderrIsAFileOrQuiet) {
    const fs::path dir = freshDirectory("progress-bake-file");
    const auto run = runProgramSplit(PHANTOM_BAKE_PATH, kBake, dir);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(run.err.empty()) << run.err;

    const auto quiet = runOnTerminal(PHANTOM_BAKE_PATH, kBake + " --quiet", dir);
    ASSERT_EQ(quiet.exitCode, 0) << quiet.output;
    EXPECT_EQ(quiet.output.find("/2503"), std::string::npos) << quiet.output;
    EXPECT_FALSE(rewritesALine(quiet.output));
}

}  // namespace
